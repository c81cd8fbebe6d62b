#include "ld_integ2.h"
#include "ld_error.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

struct ld_so {
    ld_so_system sys;
    ld_so_scheme s;
    size_t n;
    double t, dt_factored;
    int valid; /* effective matrix factored for dt_factored */
    double *u, *v, *a, *f0, *f1, *w1, *w2, *y;
};

ld_so_scheme ld_so_wilson(double theta)
{
    return (ld_so_scheme){LD_SO_WILSON, theta, 0, 0, 0, 0};
}

ld_so_scheme ld_so_newmark(double beta, double gamma)
{
    return (ld_so_scheme){LD_SO_NEWMARK, 0, beta, gamma, 0, 0};
}

ld_so_scheme ld_so_hht(double alpha)
{
    return (ld_so_scheme){LD_SO_HHT, 0, (1 + alpha) * (1 + alpha) / 4, 0.5 + alpha, 0, alpha};
}

ld_so_scheme ld_so_genalpha(double rho)
{
    double am = (2 * rho - 1) / (rho + 1), af = rho / (rho + 1), d = 1 - am + af;
    return (ld_so_scheme){LD_SO_GENALPHA, 0, d * d / 4, 0.5 - am + af, am, af};
}

int ld_so_scheme_from_params(const ld_params *p, ld_so_scheme *s)
{
    switch (ld_params_choice(p, "integrator.second_order")) {
    case 0:
        *s = ld_so_wilson(ld_params_num(p, "integrator.theta"));
        return LD_OK;
    case 1:
        *s = ld_so_newmark(ld_params_num(p, "integrator.newmark_beta"),
                           ld_params_num(p, "integrator.newmark_gamma"));
        return LD_OK;
    case 2:
        *s = ld_so_hht(ld_params_num(p, "integrator.hht_alpha"));
        return LD_OK;
    case 3:
        *s = ld_so_genalpha(ld_params_num(p, "integrator.rho_inf"));
        return LD_OK;
    default:
        return ld_error(LD_EINTERNAL, "integrator.second_order: no such method");
    }
}

ld_so *ld_so_alloc(const ld_so_system *sys, const ld_so_scheme *s)
{
    ld_so *w = calloc(1, sizeof *w);
    if (!w)
        return NULL;
    w->sys = *sys;
    w->s = *s;
    w->n = sys->n;
    double **bufs[] = {&w->u, &w->v, &w->a, &w->f0, &w->f1, &w->w1, &w->w2, &w->y};
    for (size_t i = 0; i < sizeof bufs / sizeof *bufs; i++) {
        *bufs[i] = calloc(w->n ? w->n : 1, sizeof(double));
        if (!*bufs[i]) {
            ld_so_free(w);
            return NULL;
        }
    }
    return w;
}

void ld_so_free(ld_so *w)
{
    if (!w)
        return;
    free(w->u);
    free(w->v);
    free(w->a);
    free(w->f0);
    free(w->f1);
    free(w->w1);
    free(w->w2);
    free(w->y);
    free(w);
}

void ld_so_invalidate(ld_so *w)
{
    w->valid = 0;
}

void ld_so_set(ld_so *w, size_t i, double u, double v, double a)
{
    w->u[i] = u;
    w->v[i] = v;
    w->a[i] = a;
}

void ld_so_remap(ld_so *w, const size_t *from)
{
    double *vec[] = {w->u, w->v, w->a, w->f0};
    for (size_t k = 0; k < sizeof vec / sizeof *vec; k++) {
        double *x = vec[k];
        for (size_t i = 0; i < w->n; i++)
            w->y[i] = from[i] == (size_t)-1 ? 0 : x[from[i]];
        memcpy(x, w->y, w->n * sizeof *x);
    }
}

double ld_so_time(const ld_so *w)
{
    return w->t;
}
const double *ld_so_u(const ld_so *w)
{
    return w->u;
}
const double *ld_so_v(const ld_so *w)
{
    return w->v;
}
const double *ld_so_a(const ld_so *w)
{
    return w->a;
}

int ld_so_init(ld_so *w, double t0, const double *u0, const double *v0)
{
    size_t n = w->n;
    const ld_so_system *S = &w->sys;
    int rc;
    w->t = t0;
    for (size_t i = 0; i < n; i++) {
        w->u[i] = u0 ? u0[i] : 0;
        w->v[i] = v0 ? v0[i] : 0;
    }
    if ((rc = S->load(S->ctx, t0, w->f0)))
        return rc;
    /* a = M^-1 (f - K u - C v) */
    if ((rc = S->apply(S->ctx, 0, 0, 1, w->u, w->y)))
        return rc;
    if ((rc = S->apply(S->ctx, 0, 1, 0, w->v, w->w1)))
        return rc;
    for (size_t i = 0; i < n; i++)
        w->a[i] = w->f0[i] - w->y[i] - w->w1[i];
    if ((rc = S->factor(S->ctx, 1, 0, 0)) || (rc = S->solve(S->ctx, w->a)))
        return rc;
    w->valid = 0;
    return LD_OK;
}

/* Effective-matrix coefficients of the scheme at step dt. */
static void coefficients(const ld_so_scheme *s, double dt, double c[3])
{
    if (s->method == LD_SO_WILSON) {
        double tau = s->theta * dt;
        c[0] = 6 / (tau * tau);
        c[1] = 3 / tau;
        c[2] = 1;
    } else {
        c[0] = 1 - s->alpha_m;
        c[1] = (1 - s->alpha_f) * s->gamma * dt;
        c[2] = (1 - s->alpha_f) * s->beta * dt * dt;
    }
}

static int step_wilson(ld_so *w, double dt)
{
    const ld_so_system *S = &w->sys;
    size_t n = w->n;
    double th = w->s.theta, tau = th * dt;
    double a0 = 6 / (tau * tau), a1 = 3 / tau, a2 = 2 * a1, a3 = tau / 2;
    double a4 = a0 / th, a5 = -a2 / th, a6 = 1 - 3 / th, a7 = dt / 2, a8 = dt * dt / 6;
    int rc;
    for (size_t i = 0; i < n; i++) {
        w->w1[i] = a0 * w->u[i] + a2 * w->v[i] + 2 * w->a[i];
        w->w2[i] = a1 * w->u[i] + 2 * w->v[i] + a3 * w->a[i];
    }
    if ((rc = S->apply(S->ctx, 1, 0, 0, w->w1, w->y)))
        return rc;
    /* the load projected to t + theta dt, then M and C terms */
    for (size_t i = 0; i < n; i++)
        w->w1[i] = w->f0[i] + th * (w->f1[i] - w->f0[i]) + w->y[i];
    if ((rc = S->apply(S->ctx, 0, 1, 0, w->w2, w->y)))
        return rc;
    for (size_t i = 0; i < n; i++)
        w->w1[i] += w->y[i];
    if ((rc = S->solve(S->ctx, w->w1))) /* u at t + theta dt */
        return rc;
    for (size_t i = 0; i < n; i++) {
        double an = a4 * (w->w1[i] - w->u[i]) + a5 * w->v[i] + a6 * w->a[i];
        w->u[i] += dt * w->v[i] + a8 * (an + 2 * w->a[i]);
        w->v[i] += a7 * (an + w->a[i]);
        w->a[i] = an;
    }
    return LD_OK;
}

static int step_alpha(ld_so *w, double dt)
{
    const ld_so_system *S = &w->sys;
    const ld_so_scheme *s = &w->s;
    size_t n = w->n;
    double am = s->alpha_m, af = s->alpha_f, b = s->beta, g = s->gamma;
    int rc;
    /* predictors: u = uh + beta dt^2 a1, v = vh + gamma dt a1 */
    for (size_t i = 0; i < n; i++) {
        double uh = w->u[i] + dt * w->v[i] + dt * dt * (0.5 - b) * w->a[i];
        double vh = w->v[i] + dt * (1 - g) * w->a[i];
        w->w1[i] = (1 - af) * uh + af * w->u[i]; /* K argument */
        w->w2[i] = (1 - af) * vh + af * w->v[i]; /* C argument */
    }
    if ((rc = S->apply(S->ctx, 0, 0, 1, w->w1, w->y)))
        return rc;
    for (size_t i = 0; i < n; i++)
        w->w1[i] = (1 - af) * w->f1[i] + af * w->f0[i] - w->y[i];
    if ((rc = S->apply(S->ctx, 0, 1, 0, w->w2, w->y)))
        return rc;
    for (size_t i = 0; i < n; i++)
        w->w1[i] -= w->y[i];
    if (am != 0) {
        if ((rc = S->apply(S->ctx, am, 0, 0, w->a, w->y)))
            return rc;
        for (size_t i = 0; i < n; i++)
            w->w1[i] -= w->y[i];
    }
    if ((rc = S->solve(S->ctx, w->w1))) /* the new acceleration */
        return rc;
    for (size_t i = 0; i < n; i++) {
        double an = w->w1[i];
        w->u[i] += dt * w->v[i] + dt * dt * ((0.5 - b) * w->a[i] + b * an);
        w->v[i] += dt * ((1 - g) * w->a[i] + g * an);
        w->a[i] = an;
    }
    return LD_OK;
}

int ld_so_step(ld_so *w, double dt)
{
    const ld_so_system *S = &w->sys;
    int rc;
    if (!(dt > 0))
        return ld_error(LD_EINPUT, "integrator: step %g s is not > 0", dt);
    if (!w->valid || dt != w->dt_factored) {
        double c[3];
        coefficients(&w->s, dt, c);
        if ((rc = S->factor(S->ctx, c[0], c[1], c[2])))
            return rc;
        w->valid = 1;
        w->dt_factored = dt;
    }
    if ((rc = S->load(S->ctx, w->t + dt, w->f1)))
        return rc;
    rc = w->s.method == LD_SO_WILSON ? step_wilson(w, dt) : step_alpha(w, dt);
    if (rc)
        return rc;
    w->t += dt;
    double *tmp = w->f0;
    w->f0 = w->f1;
    w->f1 = tmp;
    for (size_t i = 0; i < w->n; i++)
        if (!isfinite(w->u[i]))
            return ld_error(LD_ENUMERIC, "integrator: unknown %zu not finite at t = %g s", i, w->t);
    return LD_OK;
}
