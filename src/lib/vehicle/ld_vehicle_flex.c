/* The vehicle in the contact mode on a flexible track (model: ld_vehicle_flex.h;
 * the contact itself: ld_wrc.h). */
#include "ld_vehicle_flex.h"
#include "ld_error.h"
#include "ld_vehicle_flex_impl.h"
#include "ld_wrc.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct ld_vflex {
    const ld_vehicle *m;
    ld_vflex_rail_fn rail;
    void *user;
    ld_wrc *wrc;
    double Jr, hh;
    double a0[2];            /* static vertical approach of the left and right wheel */
    double ref[4][2][2];     /* V_ref and Z_ref (up) of each wheel */
    ld_vflex_wheel w[4][2];  /* the last evaluation */
    vctx c;
    const double *ext, *ext_rate; /* the body wrench and its rate from ext_t0 */
    double ext_t0, ext_now[6];
    gsl_odeiv2_system sys;
    gsl_odeiv2_step *st;
    gsl_odeiv2_evolve *ev;
    size_t n;
};

void vflex_geometry(const ld_vflex *f, int k, double yw, ld_wr_point pt[2], double yrel[2])
{
    (void)f;
    (void)k;
    memset(pt, 0, 2 * sizeof *pt);
    yrel[0] = yrel[1] = yw;
}

void vflex_pose(const ld_vflex *f, int k, const double *x, double *z, double *roll, double *zdot,
                double *rolldot)
{
    (void)f;
    const double *e = x + VN + VFLEX_WS * k;
    *z = e[0];
    *roll = e[1];
    *zdot = e[2];
    *rolldot = e[3];
}

int vflex_contact(ld_vflex *f, int k, double t, double s, const vc_input *in, const double *x,
                  double *dx, ld_wr_point pt[2], vc_result *r)
{
    const double *e = x + VN + VFLEX_WS * k;
    ld_wrc_in ci = {.V = in->V, .kappa = in->kappa, .y = in->yrel[0], .ydot = in->ydot,
                    .z = e[0], .roll = e[1], .psi = in->psi, .psidot = in->psidot};
    for (int i = 0; i < 2; i++) {
        double R[6];
        int rc = f->rail(f->user, k, i, s, t, R);
        if (rc)
            return rc;
        ci.rail_v[i] = R[0];
        ci.rail_w[i] = R[1];
        ci.rail_th[i] = R[2];
        ci.ref_v[i] = f->ref[k][i][0];
        ci.ref_z[i] = f->ref[k][i][1];
        ci.a0[i] = f->a0[i];
    }
    ld_wrc_out o;
    int rc = ld_wrc_eval(f->wrc, &ci, &o);
    if (rc)
        return rc;
    r->Fy = o.Fy;
    r->Mz = o.Mz;
    r->xiy = o.xiy;
    for (int i = 0; i < 2; i++) {
        pt[i] = o.pt[i];
        r->Y[i] = o.Y[i];
        r->Q[i] = o.Q[i];
        r->N[i] = o.N[i];
        r->F1[i] = o.F1[i];
        r->F2[i] = o.F2[i];
        r->xi[i] = o.xi[i];
        f->w[k][i] = (ld_vflex_wheel){.s = s, .Fy = -o.Fyw[i], .Fz = o.Fzw[i], .Mx = o.Mrail[i],
                                      .N = o.N[i], .approach = o.app[i], .head_y = o.head_y[i],
                                      .head_z = o.head_z[i]};
    }
    double *d = dx + VN + VFLEX_WS * k;
    d[0] = e[2];
    d[1] = e[3];
    d[2] = (o.Fz - in->Wz) / f->m->mw;
    d[3] = (in->Mx + o.Mx) / f->Jr;
    return 0;
}

/* ---- integration ----------------------------------------------------------- */
/* The body wrench at t (ld_vflex_set_body_wrench). */
static void wrench_at(ld_vflex *f, double t)
{
    if (!f->ext)
        return;
    for (int i = 0; i < 6; i++)
        f->ext_now[i] = f->ext[i] + (f->ext_rate ? (t - f->ext_t0) * f->ext_rate[i] : 0);
}

static int gsl_rhs(double t, const double y[], double dydt[], void *params)
{
    ld_vflex *f = params;
    wrench_at(f, t);
    int rc = ld_vehicle_rhs(&f->c, t, y, dydt, NULL);
    return rc == 0 ? GSL_SUCCESS : rc > 0 ? GSL_EDOM : GSL_EBADFUNC;
}

ld_vflex *ld_vflex_alloc(const ld_vehicle *m, const ld_params *p, ld_vflex_rail_fn rail,
                         void *user)
{
    ld_vflex *f = calloc(1, sizeof *f);
    if (!f) {
        ld_error(LD_ENOMEM, "contact mode: out of memory");
        return NULL;
    }
    f->m = m;
    f->rail = rail;
    f->user = user;
    f->Jr = ld_params_num(p, "wheelset.roll_inertia");
    if (f->Jr < 0)
        f->Jr = m->Jw;
    f->n = VN + VFLEX_N;
    f->c = (vctx){.m = m, .V = m->V, .s0 = 0, .flex = f};
    if (!(f->wrc = ld_wrc_alloc(p, m->wr)))
        goto fail;
    f->hh = ld_wrc_head_height(f->wrc);
    /* the static approach of the centred wheelset carrying Q0 on each wheel */
    for (int i = 0; i < 2; i++)
        if (!isfinite(f->a0[i] = ld_wrc_static_approach(f->wrc, i, m->Q0)))
            goto fail;
    f->sys = (gsl_odeiv2_system){gsl_rhs, NULL, f->n, f};
    f->st = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rkf45, f->n);
    f->ev = gsl_odeiv2_evolve_alloc(f->n);
    if (!f->st || !f->ev) {
        ld_error(LD_ENOMEM, "contact mode: out of memory");
        goto fail;
    }
    return f;
fail:
    ld_vflex_free(f);
    return NULL;
}

void ld_vflex_free(ld_vflex *f)
{
    if (!f)
        return;
    ld_wrc_free(f->wrc);
    if (f->st)
        gsl_odeiv2_step_free(f->st);
    if (f->ev)
        gsl_odeiv2_evolve_free(f->ev);
    free(f);
}

size_t ld_vflex_nstate(const ld_vflex *f)
{
    return f->n;
}

void ld_vflex_set_s0(ld_vflex *f, double s0)
{
    f->c.s0 = s0;
}

void ld_vflex_set_body_wrench(ld_vflex *f, const double *ext, const double *rate, double t0)
{
    f->ext = ext;
    f->ext_rate = rate;
    f->ext_t0 = t0;
    f->c.ext = ext ? f->ext_now : NULL;
}


void ld_vflex_set_roll_inertia(ld_vflex *f, double J)
{
    f->Jr = J;
}

unsigned long ld_vflex_nrhs(const ld_vflex *f)
{
    return f->c.nrhs;
}

int ld_vflex_set_reference(ld_vflex *f, double t)
{
    const ld_vehicle *m = f->m;
    for (int k = 0; k < 4; k++) {
        double s = f->c.s0 + m->V * t - m->xa[k];
        for (int i = 0; i < 2; i++) {
            double R[6];
            int rc = f->rail(f->user, k, i, s, t, R);
            if (rc)
                return rc;
            /* the centred wheel's contact point (ycp = 0) */
            f->ref[k][i][0] = R[0] - f->hh * R[2];
            f->ref[k][i][1] = -R[1];
        }
    }
    return LD_OK;
}

int ld_vflex_seat(ld_vflex *f, double t, double *x)
{
    const ld_vehicle *m = f->m;
    for (int k = 0; k < 4; k++) {
        double s = f->c.s0 + m->V * t - m->xa[k], h[2];
        for (int i = 0; i < 2; i++) {
            double R[6];
            int rc = f->rail(f->user, k, i, s, t, R);
            if (rc)
                return rc;
            /* the lateral irregularity is not subtracted: the seat is for a start on a
             * track whose irregularity begins at zero */
            double yr = x[VQ_WS + 2 * k] - (R[0] - f->hh * R[2] - f->ref[k][i][0]);
            if ((rc = ld_wrc_seat(f->wrc, i, yr, &h[i])))
                return rc;
            /* the rail head's upward displacement at the centred contact */
            h[i] += -R[1] - f->ref[k][i][1];
        }
        double *e = x + VN + VFLEX_WS * k;
        e[0] += 0.5 * (h[0] + h[1]);
        e[1] += (h[0] - h[1]) / (2 * m->e0);
    }
    return LD_OK;
}

int ld_vflex_advance(ld_vflex *f, double *t, double t1, double *x)
{
    double h = t1 - *t;
    if (!(h > 0))
        return ld_error(LD_EINPUT, "contact mode: step %g s is not > 0", h);
    gsl_error_handler_t *old = gsl_set_error_handler_off();
    f->c.code = 0;
    int st = gsl_odeiv2_evolve_apply_fixed_step(f->ev, NULL, f->st, &f->sys, t, h, x);
    gsl_set_error_handler(old);
    *t = t1;
    if (st == GSL_SUCCESS)
        return LD_OK;
    char why[256]; /* ld_error() must not format its own buffer into itself */
    snprintf(why, sizeof why, "%s", f->c.code ? ld_error_message() : "no finite derivative");
    return ld_error(f->c.code == LD_EDERAIL ? LD_EDERAIL : LD_ENUMERIC,
                    "contact mode: vehicle step to t = %.6f s failed: %s", t1, why);
}

int ld_vflex_eval(ld_vflex *f, double t, const double *x, ld_vehicle_sample *smp,
                  ld_vflex_wheel w[4][2])
{
    double dx[VN + VFLEX_N];
    vout o;
    wrench_at(f, t);
    int rc = ld_vehicle_rhs(&f->c, t, x, dx, &o);
    if (rc)
        return f->c.code ? f->c.code : LD_ENUMERIC;
    if (w)
        memcpy(w, f->w, sizeof f->w);
    if (!smp)
        return LD_OK;
    const ld_vehicle *m = f->m;
    smp->t = t;
    smp->s = f->c.s0 + m->V * t;
    smp->curvature = o.kappa1;
    smp->cant = o.cant1;
    smp->w1 = o.w1;
    for (int k = 0; k < 4; k++) {
        smp->ws_y[k] = x[VQ_WS + 2 * k];
        smp->ws_yaw[k] = x[VQ_WS + 2 * k + 1];
    }
    vout_fill(m, x, &o, smp);
    for (int k = 0; k < 4; k++)
        for (int i = 0; i < 2; i++)
            smp->rail_u[k][i] = i ? -f->w[k][i].head_y : f->w[k][i].head_y;
    for (int j = 0; j < 2; j++) {
        smp->bogie_ay[j] = o.bogie_ay[j];
        smp->body_ay[j] = o.body_ay[j];
    }
    smp->x = x;
    return LD_OK;
}
