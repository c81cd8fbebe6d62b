/* Co-simulation of the vehicle's contact mode with the track structure
 * (scheme: ld_tt_contact.h). */
#include "ld_tt_contact.h"
#include "ld_error.h"
#include "ld_integ2.h"
#include "ld_structure_twist.h"
#include "ld_tt_window.h"
#include "ld_train_impl.h"
#include "ld_virreg.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* One car of the co-simulation. */
typedef struct {
    struct ld_ttc *c;
    const ld_vehicle *m;
    ld_vflex *f;
    double off;              /* its leading axle behind car 0's, m */
    size_t x0;               /* its states from c->x + x0 */
    double fst[4][2][3];     /* each wheel's static forces on its rail: Fy, Fz, Mx */
    double gnd[2][4][2][5];  /* the ground beyond end e (0: x = 0, 1: x = L) under each
                                wheel (ground_at): rail lateral, vertical displacement,
                                roll, lateral and vertical slope at the end */
    double hold[4][2][5];    /* beyond x = L: the ground a wheel left onto */
    int held[4];             /* wheelset k is past x = L at the last exchange */
    double dyn0[4];          /* the mean static deflection of the end x = 0 with wheelset
                                k there (gnd) less end_static()'s there */
    ld_vflex_wheel w[4][2];  /* the forces on the rails at the track's next load time */
    double ext[6], rate[6];  /* the connections' wrench on its body at the last exchange,
                                and its rate from the one before (ld_vflex_set_body_wrench) */
} ttcar;

struct ld_ttc {
    ld_structure *s;
    ld_so *so;
    size_t ncars, nx;
    ttcar *car;
    double H, t, tn, s0, L;
    const double *u, *v, *a; /* the track state at tn the vehicles see */
    double *x, *zero, *ust;
    /* influence lines of the ends (0: x = 0, 1: x = L) under unit loads on
     * both rails there (vertical: down; lateral: outward), and their values
     * at the end */
    double *infl[2][2], infl0[2][2];
    /* the end x = 0's dynamic deflection (its mean vertical displacement less
     * end_static()) at the last two exchanges */
    double dyn[2];
    ld_ttw *win; /* moving window (ld_tt_window.h), NULL: a structure from s = 0 */
    ld_virreg *vir; /* the rail heads' vertical irregularity (virreg.*), */
    int irr;        /* left out of the rails' static reference and the ground */
    /* a train: its connections (tconn_eval) from the cars' states in the
     * train's layout (nv a car), the forces on the rear bodies */
    const ld_train *train;
    tctx tc;
    size_t nv;
    double *xt, *conn;
};

static int rail_of(int side)
{
    return side ? LD_RAIL_RIGHT : LD_RAIL_LEFT;
}

/* The structure's coordinate x of path position s (the structure starts at
 * s = its origin: 0, or where a moving window is now), and whether x is on
 * the structure. */
static int track_x(const struct ld_ttc *c, double s, double *x)
{
    *x = s - ld_structure_origin(c->s);
    return *x >= 0 && *x <= c->L;
}

/* The extrapolated track state at the point, u_n + tau v_n, and its rate.
 * Linear, not quadratic: the quadratic term with Wilson-theta's
 * accelerations (which overshoot for the stiff track's high modes) made the
 * rigid-limit check's lateral error 300 times larger (2.2 % against
 * 0.007 % of the response at 1e-4 s). */
static void point(const struct ld_ttc *c, const size_t *idx, const double *N, int n, double tau,
                  double *val, double *rate)
{
    double y = 0, yd = 0;
    for (int i = 0; i < n; i++) {
        size_t j = idx[i];
        y += N[i] * (c->u[j] + tau * c->v[j]);
        yd += N[i] * (c->v[j]);
    }
    *val = y;
    *rate = yd;
}

/* The rail (lateral, vertical displacement, roll) at the structure's x
 * from the track state extrapolated to t, and its rates; with slope, also
 * the lateral and vertical slopes into slope[0..1]. */
static void rail_point(const struct ld_ttc *c, int rail, double x, double t, double r[6],
                       double *slope)
{
    double tau = t - c->tn, N[4], rate;
    size_t idx[4];
    for (int dir = 0; dir < 2; dir++) {
        int j = dir == LD_DIR_LATERAL ? 0 : 1;
        ld_structure_shape(c->s, x, rail, dir, 0, idx, N);
        point(c, idx, N, 4, tau, &r[j], &r[3 + j]);
        if (slope) {
            ld_structure_shape(c->s, x, rail, dir, 1, idx, N);
            point(c, idx, N, 4, tau, &slope[j], &rate);
        }
    }
    ld_structure_twist_shape(c->s, x, rail, idx, N);
    point(c, idx, N, 2, tau, &r[2], &r[5]);
}

/* Rigid ground at distance d beyond an end (d < 0 before x = 0, > 0 after
 * x = L) from g (five values: level lateral, vertical, roll; slope lateral,
 * vertical): the level at the end continued with the slope, levelling off
 * over GROUND_LAMBDA; no rate.  Why level and slope (rail_at): a wheel is
 * on the Hertz spring, some 1e9 N/m, so a step of 10 um in its rail's level
 * is about 10 kN; and the end region is stiffer than the inside of the
 * structure, so a level ground makes a kink in the wheel's path (slope 1e-4,
 * at 160 km/h it rang at 9 % of Q0).  GROUND_LAMBDA: 0.3 or 3 m change the
 * ends check's largest load by 0.2 % of Q0. */
#define GROUND_LAMBDA 1.0
static void ground_at(const double g[5], double d, double r[6])
{
    double f = d < 0 ? -GROUND_LAMBDA * (1 - exp(d / GROUND_LAMBDA))
                     : GROUND_LAMBDA * (1 - exp(-d / GROUND_LAMBDA));
    r[0] = g[0] + f * g[3];
    r[1] = g[1] + f * g[4];
    r[2] = g[2];
    r[3] = r[4] = r[5] = 0;
}

/* The end x = L's rail at t (extrapolated from the last exchange) as the
 * ground values g[5] a wheel leaves onto at speed V: level with the rail,
 * and with the slope of what the wheel sees, the rail's slope plus its rate
 * over V. */
static void end_now(const struct ld_ttc *c, int rail, double t, double V, double g[5])
{
    double r[6], N[4], tau = t - c->tn;
    size_t idx[4];
    rail_point(c, rail, c->L, t, r, g + 3);
    memcpy(g, r, 3 * sizeof *g);
    for (int dir = 0; dir < 2; dir++) {
        double rate = 0;
        ld_structure_shape(c->s, c->L, rail, dir, 0, idx, N);
        for (int i = 0; i < 4; i++)
            rate += N[i] * (c->v[idx[i]] + tau * c->a[idx[i]]);
        g[3 + (dir == LD_DIR_VERTICAL)] += rate / V;
    }
}

/* The rail under a wheel.  Beyond the structure's ends it is rigid ground
 * (ground_at), continuous in level and slope with what the wheel sees as
 * it crosses the end:
 *   before x = 0: from the end's static deflection with that wheel at the
 *     end (ground(): the train at rest, its wheels' static forces, those
 *     beyond an end as preloads), the slope of the wheel's static path
 *     there, plus the end's present dynamic deflection (its displacement
 *     less its static one under the present static loads, end_static;
 *     about 5 um at 160 km/h, 10 % of Q0 as a step) weighted by
 *     exp(x / GROUND_LAMBDA);
 *   after x = L: the end's rail at the time the wheel crossed it, level and
 *     slope plus rate over V (end_now; extrapolated from the last exchange,
 *     held from the first exchange after the crossing).
 * Measured (tests/test_tt_contact.c, ends): a car rolling onto and off 24 m
 * at 160 km/h keeps its wheel loads within 2.2 % of Q0; with a level ground
 * at the end's static deflection 9.7 %. */
static int rail_at(void *user, int axle, int side, double s, double t, double r[6])
{
    const ttcar *car = user;
    const struct ld_ttc *c = car->c;
    double x;
    if (track_x(c, s, &x)) {
        rail_point(c, rail_of(side), x, t, r, NULL);
    } else if (x < 0) {
        ground_at(car->gnd[0][axle][side], x, r);
        double dyn = c->dyn[0] + (t - c->tn) * (c->dyn[0] - c->dyn[1]) / c->H;
        r[1] += exp(x / GROUND_LAMBDA) * (dyn - car->dyn0[axle]);
    } else if (car->held[axle]) {
        ground_at(car->hold[axle][side], x - c->L, r);
    } else {
        double g[5];
        double V = ld_vehicle_speed(car->m);
        end_now(c, rail_of(side), t - (x - c->L) / V, V, g);
        ground_at(g, x - c->L, r);
    }
    if (c->irr) { /* fixed in space: no rate at the material point */
        double z;
        ld_virreg_eval(c->vir, s, rail_of(side), &z, NULL);
        r[1] += z;
    }
    return LD_OK;
}

/* Wheels past x = L at the exchange t hold the ground they left onto
 * (rail_at; at the start, the end's static deflection). */
static void hold_left(struct ld_ttc *c, double t, int init)
{
    for (size_t q = 0; q < c->ncars; q++) {
        ttcar *car = &c->car[q];
        double V = ld_vehicle_speed(car->m);
        for (int k = 0; k < 4; k++) {
            double x;
            if (car->held[k] ||
                track_x(c, c->s0 - car->off - ld_vehicle_axle_offset(car->m, k) + V * t, &x) ||
                x < 0)
                continue;
            for (int i = 0; i < 2; i++)
                if (init)
                    memcpy(car->hold[k][i], car->gnd[1][k][i], sizeof car->hold[k][i]);
                else
                    end_now(c, rail_of(i), t - (x - c->L) / V, V, car->hold[k][i]);
            car->held[k] = 1;
        }
    }
}

/* Forces F (Fy, Fz, Mx) of a wheel on rail `rail` at structure x. */
static void put_force(const struct ld_ttc *c, double *f, double x, int rail, const double F[3])
{
    size_t idx[2];
    double N[2];
    ld_structure_add_force(c->s, f, x, rail, LD_DIR_LATERAL, F[0]);
    ld_structure_add_force(c->s, f, x, rail, LD_DIR_VERTICAL, F[1]);
    ld_structure_twist_shape(c->s, x, rail, idx, N);
    f[idx[0]] += N[0] * F[2];
    f[idx[1]] += N[1] * F[2];
}

/* A wheel at structure x beyond an end loads the end as it would load the
 * semi-infinite track there (as the seed mode does): its static forces
 * times the structure's own influence line from that end at its distance
 * (Maxwell: the end's deflection under a load at distance d is the line's
 * value at d), vertical for Fz and Mx, lateral for Fy; whole at the end, so
 * the end's load is continuous as the wheel crosses it. */
static void preload(const struct ld_ttc *c, double *f, double x, int rail, const double fst[3])
{
    int e = x > 0;
    double d = e ? x - c->L : -x, xe = e ? c->L : 0, xd = e ? c->L - d : d;
    if (!(d < c->L))
        return;
    double eta[2];
    for (int dir = 0; dir < 2; dir++)
        eta[dir] = c->infl0[e][dir] != 0
            ? ld_structure_rail(c->s, c->infl[e][dir], xd, LD_RAIL_LEFT, dir, 0) / c->infl0[e][dir]
            : 0;
    double F[3] = {eta[LD_DIR_LATERAL] * fst[0], eta[LD_DIR_VERTICAL] * fst[1],
                   eta[LD_DIR_VERTICAL] * fst[2]};
    put_force(c, f, xe, rail, F);
}

/* Where a wheel at structure x puts its static load (preload) and the share
 * of it: x itself (1) on the structure, an end (eta) beyond it. */
static double applied_at(const struct ld_ttc *c, double x, int on, double *xa)
{
    if (on) {
        *xa = x;
        return 1;
    }
    int e = x > 0;
    double d = e ? x - c->L : -x;
    *xa = e ? c->L : 0;
    if (!(d < c->L) || c->infl0[e][LD_DIR_VERTICAL] == 0)
        return 0;
    return ld_structure_rail(c->s, c->infl[e][LD_DIR_VERTICAL], e ? c->L - d : d, LD_RAIL_LEFT,
                             LD_DIR_VERTICAL, 0) / c->infl0[e][LD_DIR_VERTICAL];
}

/* The mean vertical static deflection of the end x = 0 under the wheels'
 * static vertical forces with car 0's leading axle at s0 (Maxwell: the
 * end's under a load at x is the end's influence line at x). */
static double end_static(const struct ld_ttc *c, double s0)
{
    double w = 0;
    for (size_t q = 0; q < c->ncars; q++)
        for (int k = 0; k < 4; k++) {
            const ttcar *car = &c->car[q];
            double x, xa;
            int on = track_x(c, s0 - car->off - ld_vehicle_axle_offset(car->m, k), &x);
            double share = applied_at(c, x, on, &xa);
            for (int i = 0; i < 2; i++)
                w += 0.5 * share * car->fst[k][i][1] *
                     ld_structure_rail(c->s, c->infl[0][LD_DIR_VERTICAL], xa, rail_of(i),
                                       LD_DIR_VERTICAL, 0);
        }
    return w;
}

/* The end x = 0's mean vertical displacement at the last exchange. */
static double end0_now(const struct ld_ttc *c)
{
    return 0.5 * (ld_structure_rail(c->s, c->u, 0, LD_RAIL_LEFT, LD_DIR_VERTICAL, 0) +
                  ld_structure_rail(c->s, c->u, 0, LD_RAIL_RIGHT, LD_DIR_VERTICAL, 0));
}

static int load(void *ctx, double t, double *f)
{
    const struct ld_ttc *c = ctx;
    (void)t;
    for (size_t q = 0; q < c->ncars; q++)
        for (int k = 0; k < 4; k++)
            for (int i = 0; i < 2; i++) {
                const ttcar *car = &c->car[q];
                const ld_vflex_wheel *w = &car->w[k][i];
                double x;
                if (track_x(c, w->s, &x)) {
                    const double F[3] = {w->Fy, w->Fz, w->Mx};
                    put_force(c, f, x, rail_of(i), F);
                } else {
                    preload(c, f, x, rail_of(i), car->fst[k][i]);
                }
            }
    return LD_OK;
}

/* The ends' influence lines (before the integrator exists: the static
 * solve and the integration share the structure's factorisation). */
static int influence(struct ld_ttc *c, size_t n)
{
    for (int e = 0; e < 2; e++)
        for (int dir = 0; dir < 2; dir++) {
            double *u = c->infl[e][dir] = calloc(n, sizeof *u), xe = e ? c->L : 0;
            if (!u)
                return ld_error(LD_ENOMEM, "contact coupling: out of memory (%zu track unknowns)", n);
            ld_structure_add_force(c->s, u, xe, LD_RAIL_LEFT, dir, 1);
            ld_structure_add_force(c->s, u, xe, LD_RAIL_RIGHT, dir, dir == LD_DIR_LATERAL ? -1 : 1);
            int rc = ld_structure_static(c->s, u);
            if (rc)
                return rc;
            c->infl0[e][dir] = ld_structure_rail(c->s, u, xe, LD_RAIL_LEFT, dir, 0);
        }
    return LD_OK;
}

/* One car (m, p) or the train t (m, p unused) on s. */
static ld_ttc *ttc_alloc(const ld_params *p, const ld_vehicle *m, const ld_train *t,
                         ld_structure *s)
{
    ld_so_scheme sch;
    if (ld_so_scheme_from_params(p, &sch))
        return NULL;
    size_t nc = t ? ld_train_ncars(t) : 1;
    ld_ttc *c = calloc(1, sizeof *c);
    if (!c || !(c->car = calloc(nc, sizeof *c->car))) {
        free(c);
        ld_error(LD_ENOMEM, "contact coupling: out of memory");
        return NULL;
    }
    c->s = s;
    c->train = nc > 1 ? t : NULL;
    c->H = ld_params_num(p, "integrator.track_dt");
    c->L = ld_structure_length(s);
    size_t n = ld_structure_ndof(s);
    for (size_t q = 0; q < nc; q++) {
        ttcar *car = &c->car[q];
        car->c = c;
        car->m = t ? ld_train_car(t, q) : m;
        car->off = t ? ld_train_car_offset(t, q) : 0;
        if (!(car->f = ld_vflex_alloc(car->m, t ? ld_train_car_params(t, q) : p, rail_at, car)))
            goto fail;
        c->ncars = q + 1;
        car->x0 = c->nx;
        c->nx += ld_vflex_nstate(car->f);
    }
    if (!(c->vir = ld_virreg_from_params(p, c->L + 1000)))
        goto fail;
    c->x = calloc(c->nx, sizeof *c->x);
    c->zero = calloc(n, sizeof *c->zero);
    c->ust = calloc(n, sizeof *c->ust);
    if (!c->x || !c->zero || !c->ust) {
        ld_error(LD_ENOMEM, "contact coupling: out of memory (%zu track unknowns)", n);
        goto fail;
    }
    if (c->train) {
        c->nv = ld_vehicle_nstate(c->car[0].m);
        if (tctx_init(&c->tc, t, ld_train_speed(t), 0, 0, 0, 0))
            goto fail;
        c->xt = calloc(nc * c->nv, sizeof *c->xt);
        c->conn = calloc(3 * (nc - 1), sizeof *c->conn);
        if (!c->xt || !c->conn) {
            ld_error(LD_ENOMEM, "contact coupling: out of memory");
            goto fail;
        }
        for (size_t q = 0; q < nc; q++)
            ld_vflex_set_body_wrench(c->car[q].f, c->car[q].ext, c->car[q].rate, 0);
    }
    if (influence(c, n))
        goto fail;
    ld_so_system sys;
    ld_structure_system(s, load, c, &sys);
    if (!(c->so = ld_so_alloc(&sys, &sch))) {
        ld_error(LD_ENOMEM, "contact coupling: out of memory (%zu track unknowns)", n);
        goto fail;
    }
    return c;
fail:
    ld_ttc_free(c);
    return NULL;
}

ld_ttc *ld_ttc_alloc(const ld_params *p, const ld_vehicle *m, ld_structure *s)
{
    return ttc_alloc(p, m, NULL, s);
}

ld_ttc *ld_ttc_alloc_train(const ld_params *p, const ld_train *t, ld_structure *s)
{
    return ttc_alloc(p, NULL, t, s);
}

void ld_ttc_free(ld_ttc *c)
{
    if (!c)
        return;
    for (size_t q = 0; c->car && q < c->ncars; q++)
        ld_vflex_free(c->car[q].f);
    ld_so_free(c->so);
    ld_ttw_free(c->win);
    ld_virreg_free(c->vir);
    if (c->train)
        tctx_free(&c->tc);
    free(c->xt);
    free(c->conn);
    for (int e = 0; e < 2; e++)
        for (int dir = 0; dir < 2; dir++)
            free(c->infl[e][dir]);
    free(c->car);
    free(c->x);
    free(c->zero);
    free(c->ust);
    free(c);
}

/* The connections' wrenches on the car bodies from the cars' states at the
 * exchange t, extrapolated linearly over the next exchange step with the
 * rate from the previous exchange (first = 1: none; ld_tt_contact.h says
 * why that is accurate); equal and opposite on the two bodies of a
 * connection at any time. */
static void exchange_conn(ld_ttc *c, double t, int first)
{
    if (!c->train)
        return;
    size_t nc = c->ncars, nv = c->nv;
    for (size_t q = 0; q < nc; q++) {
        ttcar *car = &c->car[q];
        memcpy(c->xt + q * nv, c->x + car->x0, nv * sizeof *c->xt);
        memcpy(car->rate, car->ext, sizeof car->rate); /* the previous, for the rate */
        memset(car->ext, 0, sizeof car->ext);
    }
    for (size_t j = 0; j + 1 < nc; j++) {
        double WU[6], WL[6];
        tconn_eval(&c->tc, j, t, c->xt, WU, WL, c->conn + 3 * j);
        for (int i = 0; i < 6; i++) {
            c->car[j].ext[i] += WU[i];
            c->car[j + 1].ext[i] += WL[i];
        }
    }
    for (size_t q = 0; q < nc; q++) {
        ttcar *car = &c->car[q];
        for (int i = 0; i < 6; i++)
            car->rate[i] = first ? 0 : (car->ext[i] - car->rate[i]) / c->H;
        ld_vflex_set_body_wrench(car->f, car->ext, car->rate, t);
    }
}

/* Every car's state from x0 (NULL: at rest, centred), seated on the rails
 * of c->u, and its wheel forces. */
static int seat_all(ld_ttc *c, const double *x0)
{
    if (x0)
        memcpy(c->x, x0, c->nx * sizeof *c->x);
    else
        memset(c->x, 0, c->nx * sizeof *c->x);
    for (size_t q = 0; q < c->ncars; q++) {
        ttcar *car = &c->car[q];
        double *x = c->x + car->x0;
        int rc;
        if ((rc = ld_vflex_seat(car->f, 0, x)) || (rc = ld_vflex_eval(car->f, 0, x, NULL, car->w)))
            return rc;
    }
    return LD_OK;
}

/* The track's static deflection under the wheel forces of state x0 (the
 * wheelsets seated on the rails of c->u) into c->ust. */
static int static_under(ld_ttc *c, const double *x0, size_t n)
{
    int rc;
    if ((rc = seat_all(c, x0)))
        return rc;
    memset(c->ust, 0, n * sizeof *c->ust);
    if ((rc = load(c, 0, c->ust)) || (rc = ld_structure_static(c->s, c->ust)))
        return rc;
    c->u = c->ust;
    return LD_OK;
}

/* Every wheel's static forces at the train's place with car 0's leading
 * axle at s0 (preloads beyond the ends) into f. */
static void static_load(const ld_ttc *c, double s0, double *f)
{
    for (size_t q = 0; q < c->ncars; q++)
        for (int k = 0; k < 4; k++) {
            const ttcar *car = &c->car[q];
            double x;
            int on = track_x(c, s0 - car->off - ld_vehicle_axle_offset(car->m, k), &x);
            for (int i = 0; i < 2; i++)
                if (on)
                    put_force(c, f, x, rail_of(i), car->fst[k][i]);
                else
                    preload(c, f, x, rail_of(i), car->fst[k][i]);
        }
}

/* The ground beyond each end: under each wheel, the rails at the end in
 * the static deflection of the train at rest (its wheels' static forces)
 * placed with that wheel at the end, so the rail a wheel sees is continuous
 * as it crosses an end in the quasi-static limit (a wheel of the contact
 * mode is on the Hertz spring, about 1e9 N/m: a step of 10 um in the rail
 * level is some 10 kN; a ground level with the end's present deflection
 * instead moves under the wheels beyond it as the train nears the end, and
 * the leading wheelset rang at 20 % of Q0 before it reached the end).  Two
 * static solves a wheelset. */
static int ground(ld_ttc *c, size_t n)
{
    const double dx = 0.01; /* the wheel's path at x = 0: its slope over 10 mm */
    for (size_t q = 0; q < c->ncars; q++)
        for (int k = 0; k < 4; k++)
            for (int e = 0; e < 2; e++)
                for (int pass = 0; pass < 1 + (e == 0); pass++) {
                    ttcar *car = &c->car[q];
                    double xe = e ? c->L : 0, xw = xe + pass * dx;
                    double s0 = ld_structure_origin(c->s) + xw + car->off +
                                ld_vehicle_axle_offset(car->m, k);
                    memset(c->ust, 0, n * sizeof *c->ust);
                    static_load(c, s0, c->ust);
                    int rc = ld_structure_static(c->s, c->ust);
                    if (rc)
                        return rc;
                    for (int i = 0; i < 2; i++) {
                        size_t idx[2];
                        double N[2], *g = car->gnd[e][k][i];
                        int rail = rail_of(i);
                        double y = ld_structure_rail(c->s, c->ust, xw, rail, LD_DIR_LATERAL, 0);
                        double z = ld_structure_rail(c->s, c->ust, xw, rail, LD_DIR_VERTICAL, 0);
                        if (pass) {
                            g[3] = (y - g[0]) / dx;
                            g[4] = (z - g[1]) / dx;
                            continue;
                        }
                        g[0] = y;
                        g[1] = z;
                        ld_structure_twist_shape(c->s, xe, rail, idx, N);
                        g[2] = N[0] * c->ust[idx[0]] + N[1] * c->ust[idx[1]];
                        g[3] = ld_structure_rail(c->s, c->ust, xe, rail, LD_DIR_LATERAL, 1);
                        g[4] = ld_structure_rail(c->s, c->ust, xe, rail, LD_DIR_VERTICAL, 1);
                    }
                    if (e == 0 && !pass)
                        car->dyn0[k] = 0.5 * (car->gnd[0][k][0][1] + car->gnd[0][k][1][1]) -
                                       end_static(c, s0);
                }
    return LD_OK;
}

/* The path position of the car's centre (midway between its end axles) at t. */
static double centre(const ld_ttc *c, double t)
{
    const ttcar *car = &c->car[0];
    return c->s0 + ld_vehicle_speed(car->m) * t - ld_vehicle_axle_offset(car->m, 3) / 2;
}

int ld_ttc_set_window(ld_ttc *c, int on)
{
    if (on && c->ncars > 1)
        return ld_error(LD_EINPUT, "moving track window: one car only (%zu cars)", c->ncars);
    ld_ttw_free(c->win);
    c->win = NULL;
    return on ? ld_ttw_alloc(c->s, &c->win) : LD_OK;
}

size_t ld_ttc_window_shifts(const ld_ttc *c)
{
    return c->win ? ld_ttw_shifts(c->win) : 0;
}

int ld_ttc_init(ld_ttc *c, double s0, const double *x0, int loaded)
{
    size_t n = ld_structure_ndof(c->s);
    int rc;
    c->s0 = s0;
    c->t = c->tn = 0;
    c->irr = 0;
    if (c->win)
        ld_ttw_place(c->win, centre(c, 0));
    if (c->train)
        tctx_set_s0(&c->tc, s0);
    for (size_t q = 0; q < c->ncars; q++)
        memset(c->car[q].ext, 0, sizeof c->car[q].ext);
    memset(c->zero, 0, n * sizeof *c->zero);
    c->u = c->v = c->zero;
    c->dyn[0] = c->dyn[1] = 0;
    for (size_t q = 0; q < c->ncars; q++) {
        memset(c->car[q].gnd, 0, sizeof c->car[q].gnd);
        memset(c->car[q].held, 0, sizeof c->car[q].held);
        ld_vflex_set_s0(c->car[q].f, s0 - c->car[q].off);
        if ((rc = ld_vflex_set_reference(c->car[q].f, 0)))
            return rc;
    }
    /* the wheels' static forces (the preload of an end by a wheel beyond
     * it): the cars at rest, centred, on the unloaded track */
    if ((rc = seat_all(c, NULL)))
        return rc;
    for (size_t q = 0; q < c->ncars; q++)
        for (int k = 0; k < 4; k++)
            for (int i = 0; i < 2; i++) {
                const ld_vflex_wheel *w = &c->car[q].w[k][i];
                double *F = c->car[q].fst[k][i];
                F[0] = w->Fy;
                F[1] = w->Fz;
                F[2] = w->Mx;
            }
    if ((rc = ground(c, n)))
        return rc;
    double *u0 = NULL;
    if (loaded) {
        /* the reference: the track under the cars at rest (centred, straight); then
         * the track under x0's forces, three fixed-point passes (the forces depend
         * on the rails through the contact) */
        if ((rc = static_under(c, NULL, n)))
            return rc;
        for (size_t q = 0; q < c->ncars; q++)
            if ((rc = ld_vflex_set_reference(c->car[q].f, 0)))
                return rc;
        for (int pass = 0; pass < 3 && x0; pass++)
            if ((rc = static_under(c, x0, n)))
                return rc;
        u0 = c->ust;
    }
    /* the start: x0 seated on the rails it will see */
    c->irr = 1;
    c->dyn[0] = c->dyn[1] = end0_now(c) - end_static(c, c->s0);
    if ((rc = seat_all(c, x0)) || (rc = ld_so_init(c->so, 0, u0, NULL)))
        return rc;
    c->u = ld_so_u(c->so);
    c->v = ld_so_v(c->so);
    c->a = ld_so_a(c->so);
    hold_left(c, 0, 1);
    exchange_conn(c, 0, 1);
    return LD_OK;
}

int ld_ttc_step(ld_ttc *c)
{
    double t1 = c->tn + c->H;
    int rc;
    if (c->win)
        ld_ttw_follow(c->win, c->so, centre(c, c->tn));
    /* 1. every car over [tn, t1] on the rails extrapolated from tn, with its
     *    connections' wrench extrapolated from tn */
    for (size_t q = 0; q < c->ncars; q++) {
        ttcar *car = &c->car[q];
        double t = c->tn;
        if ((rc = ld_vflex_advance(car->f, &t, t1, c->x + car->x0)))
            return rc;
    }
    /* 2. at t1: the connections, the wheels past x = L, every wheel's forces */
    exchange_conn(c, t1, 0);
    hold_left(c, t1, 0);
    for (size_t q = 0; q < c->ncars; q++) {
        ttcar *car = &c->car[q];
        if ((rc = ld_vflex_eval(car->f, t1, c->x + car->x0, NULL, car->w)))
            return rc;
    }
    /* 3. the track to t1 under them */
    if ((rc = ld_so_step(c->so, c->H)))
        return rc;
    c->tn = c->t = t1;
    c->dyn[1] = c->dyn[0];
    c->dyn[0] = end0_now(c) - end_static(c, c->s0 + ld_vehicle_speed(c->car[0].m) * t1);
    return LD_OK;
}

size_t ld_ttc_nstate(const ld_ttc *c)
{
    return c->nx;
}
double ld_ttc_time(const ld_ttc *c)
{
    return c->t;
}
double ld_ttc_step_size(const ld_ttc *c)
{
    return c->H;
}
const double *ld_ttc_state(const ld_ttc *c)
{
    return c->x;
}
const double *ld_ttc_track_u(const ld_ttc *c)
{
    return ld_so_u(c->so);
}
const double *ld_ttc_track_a(const ld_ttc *c)
{
    return ld_so_a(c->so);
}
ld_vflex *ld_ttc_vehicle(ld_ttc *c)
{
    return c->car[0].f;
}
unsigned long ld_ttc_nrhs(const ld_ttc *c)
{
    unsigned long n = 0;
    for (size_t q = 0; q < c->ncars; q++)
        n += ld_vflex_nrhs(c->car[q].f);
    return n;
}

int ld_ttc_sample(ld_ttc *c, ld_vehicle_sample *smp, ld_vflex_wheel w[4][2])
{
    return ld_ttc_sample_car(c, 0, smp, w);
}

size_t ld_ttc_ncars(const ld_ttc *c)
{
    return c->ncars;
}
size_t ld_ttc_car_offset(const ld_ttc *c, size_t k)
{
    return c->car[k].x0;
}
ld_vflex *ld_ttc_car_vehicle(ld_ttc *c, size_t k)
{
    return c->car[k].f;
}
const double *ld_ttc_conn(const ld_ttc *c)
{
    return c->conn;
}
const double *ld_ttc_car_wrench(const ld_ttc *c, size_t k)
{
    return c->car[k].ext;
}

int ld_ttc_sample_car(ld_ttc *c, size_t k, ld_vehicle_sample *smp, ld_vflex_wheel w[4][2])
{
    if (k >= c->ncars)
        return ld_error(LD_EINPUT, "contact coupling: no car %zu (%zu cars)", k + 1, c->ncars);
    ttcar *car = &c->car[k];
    return ld_vflex_eval(car->f, c->t, c->x + car->x0, smp, w);
}
