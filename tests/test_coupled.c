/* The coupled train-track system (ld_tt.h) by its limits and laws:
 *   standing train: the coupled static equilibrium is the track's static
 *     solution (trackdyn --static, ld_structure_static) under the same wheel
 *     loads, and those loads are the car's weight shares;
 *   rigid limit: on a track stiffened x 1e4 the car's lateral
 *     transmissibility from a lateral irregularity and its wheel loads are
 *     those of the same car on rigid ground;
 *   moving mass: a car with (nearly) massless, softly sprung wheelsets gives
 *     the rail deflection of constant loads moving over the structure alone
 *     (trackdyn --moving-load's integration), the difference falling with
 *     the wheelset mass; and the closed-form steady state of loads moving on
 *     a damped Winkler beam (the rail on pads over rigid ground);
 *   hunting-wave partition (seed 000 Eq 7): prescribing the bogie lateral
 *     motion of a free run reproduces its other unknowns;
 *   convergence: step halving and element halving, with the error ratios;
 *   the solver: a step's solve (the track factor, the wheel-point Schur
 *   complement over truncated windows, the cached columns) leaves a residual
 *   of rounding size in the full coupled system. */
#include "testutil.h"
#include "ld_error.h"
#include "ld_hunting.h"
#include "ld_integ2.h"
#include "ld_structure.h"
#include "ld_tt.h"
#include "ld_tt_impl.h"

#include <complex.h>
#include <gsl/gsl_poly.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static ld_params *params(const char *const *sets, const char *const *more)
{
    ld_params *p = ld_params_alloc();
    assert_non_null(p);
    assert_int_equal(ld_params_load_default_vehicle(p), LD_OK);
    const char *const *lists[2] = {sets, more};
    for (int l = 0; l < 2; l++)
        for (const char *const *s = lists[l]; s && *s; s++)
            if (ld_params_set(p, *s)) {
                print_error("%s: %s\n", *s, ld_error_message());
                fail();
            }
    return p;
}

static ld_tt *build(const char *const *sets, const char *const *more)
{
    ld_params *p = params(sets, more);
    ld_tt *tt = ld_tt_from_params(p);
    if (!tt)
        print_error("%s\n", ld_error_message());
    assert_non_null(tt);
    ld_params_free(p);
    return tt;
}

static const char *const base[] = {"structure.type=ballasted", "structure.length=36",
                                   "irregularity.type=none", "run.speed_kmh=100", NULL};

/* Path positions of the car's axles behind the leading one. */
static void axles(const ld_tt *tt, double off[4])
{
    const ld_vehicle *m = ld_train_car(ld_tt_train(tt), 0);
    for (int k = 0; k < 4; k++)
        off[k] = ld_vehicle_axle_offset(m, k);
}

/* ---- standing train ------------------------------------------------------------ */
static void standing_train(void **state)
{
    (void)state;
    ld_tt *tt = build(base, NULL);
    const ld_structure *s = ld_tt_structure(tt);
    size_t n = ld_tt_nunknowns(tt), nt = ld_structure_ndof(s);
    double *u = calloc(n, sizeof *u), *f = calloc(nt, sizeof *f), Q[8], off[4];
    assert_non_null(u);
    assert_non_null(f);
    double s0 = 27.3, Q0 = ld_tt_wheel_load(tt, 0);
    axles(tt, off);
    assert_int_equal(ld_tt_static(tt, s0, u, Q), LD_OK);
    /* the loads: the car's weight, one eighth a wheel (the frame's pitch
     * springs carry a little of it between the axles: 1e-4) */
    double sum = 0;
    for (int i = 0; i < 8; i++) {
        assert_rel(Q[i], Q0, 1e-4);
        sum += Q[i];
    }
    /* trackdyn --static: the same loads on the structure alone */
    ld_params *p = params(base, NULL);
    ld_structure *s2 = ld_structure_from_params(p);
    assert_non_null(s2);
    for (int k = 0; k < 4; k++) {
        ld_structure_add_force(s2, f, s0 - off[k], LD_RAIL_LEFT, LD_DIR_VERTICAL, Q[2 * k]);
        ld_structure_add_force(s2, f, s0 - off[k], LD_RAIL_RIGHT, LD_DIR_VERTICAL, Q[2 * k + 1]);
    }
    assert_int_equal(ld_structure_static(s2, f), LD_OK);
    for (int k = 0; k < 4; k++)
        for (int r = 0; r < 2; r++) {
            double a = ld_structure_rail(s, u, s0 - off[k], r, LD_DIR_VERTICAL, 0);
            double b = ld_structure_rail(s2, f, s0 - off[k], r, LD_DIR_VERTICAL, 0);
            assert_rel(a, b, 1e-9);
            assert_true(b > 1e-4); /* a real deflection, about 0.5 mm */
            assert_abs(ld_structure_rail(s, u, s0 - off[k], r, LD_DIR_LATERAL, 0), 0, 1e-15);
        }
    /* support forces everywhere, and they carry the weight */
    double pads = 0, pmax = 0;
    for (size_t k = 0; k < ld_structure_nnodes(s); k++) {
        if (!ld_structure_is_support(s, k))
            continue;
        for (int r = 0; r < 2; r++) {
            double a = ld_structure_pad_force(s, u, k, r, LD_DIR_VERTICAL);
            double b = ld_structure_pad_force(s2, f, k, r, LD_DIR_VERTICAL);
            pmax = fmax(pmax, fabs(b));
            assert_abs(a, b, 1e-9 * 3e4);
            pads += a;
        }
    }
    print_message("standing train: wheel loads %.1f N (Q0 %.1f), max pad force %.0f N, "
                  "pads carry %.6f of the weight\n",
                  Q[0], Q0, pmax, pads / sum);
    ld_structure_free(s2);
    ld_params_free(p);
    free(u);
    free(f);
    ld_tt_free(tt);
}

/* ---- records of runs ----------------------------------------------------------- */
typedef struct {
    size_t n, cap, width;
    double *v; /* per sample: chosen values */
    size_t car0;
    const ld_tt *tt;
    double x_probe;
    int what; /* 0: lateral set, 1: vertical set, 2: bogies y v a */
} rec;

static int record(const ld_tt_sample *s, void *user)
{
    rec *r = user;
    if (r->n == r->cap) {
        r->cap = r->cap ? 2 * r->cap : 1024;
        r->v = realloc(r->v, r->cap * r->width * sizeof *r->v);
        assert_non_null(r->v);
    }
    double *o = r->v + r->n * r->width;
    const ld_vehicle_sample *c = &s->car[0];
    const double *q = s->u + r->car0, *qv = s->v + r->car0, *qa = s->a + r->car0;
    if (r->what == 0) {
        const double x[10] = {c->body_ay[0], c->body_ay[1], c->bogie_ay[0], c->ws_y[0],
                              c->Q[0][0],    c->Q[0][1],    c->Q[3][1],     c->Y[0][0],
                              s->probe[0],   s->t};
        memcpy(o, x, sizeof x);
    } else if (r->what == 1) {
        const double x[4] = {s->probe[2], c->Q[0][0], s->probe[10], s->t};
        memcpy(o, x, sizeof x);
    } else {
        /* the bogies' lateral unknowns, their rates and accelerations; the body's
         * lateral, roll, yaw; the front bogie's roll, yaw; the probe's rail */
        enum { B1 = LD_TT_BOGIE1, B2 = LD_TT_BOGIE2, CB = LD_TT_CARBODY };
        const double x[12] = {q[B1 + LD_TT_Y],     qv[B1 + LD_TT_Y],   qa[B1 + LD_TT_Y],
                              q[B2 + LD_TT_Y],     qv[B2 + LD_TT_Y],   qa[B2 + LD_TT_Y],
                              q[CB + LD_TT_Y],     q[CB + LD_TT_ROLL], q[CB + LD_TT_YAW],
                              q[B1 + LD_TT_ROLL],  q[B1 + LD_TT_YAW],  s->probe[0]};
        memcpy(o, x, sizeof x);
    }
    r->n++;
    return 0;
}

/* Amplitude of column c of a record at frequency f (least-squares sine and
 * cosine over whole periods at its end). */
static double amplitude(const rec *r, size_t c, double f, double dt, double periods)
{
    size_t m = (size_t)lround(periods / (f * dt));
    assert_true(m <= r->n);
    double sc = 0, ss = 0;
    for (size_t i = r->n - m; i < r->n; i++) {
        double ph = 2 * M_PI * f * (double)i * dt, x = r->v[i * r->width + c];
        sc += x * cos(ph);
        ss += x * sin(ph);
    }
    return 2 * hypot(sc, ss) / (double)m;
}

/* ---- rigid limit -------------------------------------------------------------- */
static void rigid_limit(void **state)
{
    (void)state;
    static const char *const stiff[] = {
        "structure.length=66",         "irregularity.type=sine",
        "irregularity.frequency_hz=4", "irregularity.amplitude_pp=0.004",
        "integrator.track_dt=5e-4",    "structure.pad_kv=6.5e11",
        "structure.pad_kl=1.5e11",     "structure.pad_kx=2e11",
        "structure.pad_kt=1e9",        "structure.ballast_kv=4.953e11",
        "structure.ballast_kl=5e11",   "structure.rail_Iv=3.217e-1",
        "structure.rail_Il=5.24e-2",   "structure.rail_J=2.47e-2",
        NULL};
    ld_tt *tt = build(base, stiff);
    double V = ld_tt_speed(tt), lambda = V / 4, dt = ld_tt_dt(tt);
    double off[4];
    axles(tt, off);
    rec a = {0, 0, 10, NULL, ld_tt_car_offset(tt, 0), tt, 0, 0}, b = a;
    double T = 1.3;
    /* on the structure: every axle on it for the whole run */
    double sA = off[3] + 1, sB = sA + lambda * ceil((66 + 40) / lambda);
    assert_true(sA + V * T < 66);
    ld_tt_run_opts o = {T, 1 / dt, sA};
    assert_int_equal(ld_tt_run(tt, &o, record, &a, NULL), LD_OK);
    /* the same car on rigid ground beyond the structure, the same phase of the
     * irregularity */
    o.s0 = sB;
    assert_int_equal(ld_tt_run(tt, &o, record, &b, NULL), LD_OK);
    assert_int_equal(a.n, b.n);
    const char *name[4] = {"body1_ay", "body2_ay", "bogie1_ay", "ws1_y"};
    double irr = 0.002;
    for (size_t c = 0; c < 4; c++) {
        double ta = amplitude(&a, c, 4, dt, 4) / irr, tb = amplitude(&b, c, 4, dt, 4) / irr;
        print_message("rigid limit: %s transmissibility %.6g (track x 1e4) vs %.6g (rigid), "
                      "%.2e\n",
                      name[c], ta, tb, ta / tb - 1);
        assert_rel(ta, tb, 0.01);
    }
    double Q0 = ld_tt_wheel_load(tt, 0), dq = 0, dqmax = 0;
    for (size_t i = 0; i < a.n; i++)
        for (size_t c = 4; c < 7; c++) {
            dq = fmax(dq, fabs(a.v[i * 10 + c] - b.v[i * 10 + c]) / Q0);
            dqmax = fmax(dqmax, fabs(b.v[i * 10 + c] - Q0) / Q0);
        }
    print_message("rigid limit: wheel loads differ by %.2e of Q0 at most (their own variation "
                  "%.2e)\n",
                  dq, dqmax);
    assert_true(dq < 0.005);
    free(a.v);
    free(b.v);
    ld_tt_free(tt);
}

/* ---- moving mass ---------------------------------------------------------------- */
typedef struct {
    const ld_structure *s;
    double V, s0, off[4], Q0;
} mload;

static int moving_loads(void *ctx, double t, double *f)
{
    const mload *m = ctx;
    for (int k = 0; k < 4; k++)
        for (int r = 0; r < 2; r++)
            ld_structure_add_force(m->s, f, m->s0 + m->V * t - m->off[k], r, LD_DIR_VERTICAL,
                                   m->Q0);
    return LD_OK;
}

/* Max over the run of |W under the leading wheel - the moving loads'|
 * relative to the loads' static deflection. */
static double moving_mass_error(double mass)
{
    char ms[64];
    snprintf(ms, sizeof ms, "wheelset.mass=%g", mass);
    const char *const more[] = {ms, "primary.kz=1e3", "primary.cz=0", "integrator.track_dt=2e-4",
                                NULL};
    ld_tt *tt = build(base, more);
    double T = 0.2, dt = ld_tt_dt(tt);
    mload m = {NULL, ld_tt_speed(tt), 0, {0}, ld_tt_wheel_load(tt, 0)};
    axles(tt, m.off);
    m.s0 = m.off[3] + 2;
    rec a = {0, 0, 4, NULL, ld_tt_car_offset(tt, 0), tt, 0, 1};
    ld_tt_run_opts o = {T, 1 / dt, m.s0};
    assert_int_equal(ld_tt_run(tt, &o, record, &a, NULL), LD_OK);
    /* the structure alone with the constant loads, as trackdyn --moving-load */
    ld_params *p = params(base, more);
    ld_structure *s = ld_structure_from_params(p);
    m.s = s;
    ld_so_system sys;
    ld_structure_system(s, moving_loads, &m, &sys);
    ld_so_scheme sc;
    assert_int_equal(ld_so_scheme_from_params(p, &sc), LD_OK);
    ld_so *w = ld_so_alloc(&sys, &sc);
    size_t nt = ld_structure_ndof(s);
    double *u0 = calloc(nt, sizeof *u0);
    moving_loads(&m, 0, u0);
    assert_int_equal(ld_structure_static(s, u0), LD_OK);
    assert_int_equal(ld_so_init(w, 0, u0, NULL), LD_OK);
    double err = 0, w0 = 0;
    for (size_t i = 0; i < a.n; i++) {
        if (i)
            assert_int_equal(ld_so_step(w, dt), LD_OK);
        /* the probe's rail (the support nearest the middle, 18 m) */
        double wp = ld_structure_rail(s, ld_so_u(w), 18, LD_RAIL_RIGHT, LD_DIR_VERTICAL, 0);
        err = fmax(err, fabs(a.v[i * 4] - wp));
        w0 = fmax(w0, fabs(wp));
    }
    ld_so_free(w);
    free(u0);
    ld_structure_free(s);
    ld_params_free(p);
    free(a.v);
    ld_tt_free(tt);
    return err / w0;
}

static void moving_mass(void **state)
{
    (void)state;
    double e[3], m[3] = {1000, 100, 10};
    for (int i = 0; i < 3; i++) {
        e[i] = moving_mass_error(m[i]);
        print_message("moving mass: wheelset %g kg: probe rail deflection differs from the "
                      "moving loads' by %.3e of its peak\n",
                      m[i], e[i]);
    }
    assert_true(e[1] < e[0] / 3);
    assert_true(e[2] < e[1] / 3);
    assert_true(e[2] < 5e-4);
}

/* ---- moving loads on a Winkler beam: the closed form ---------------------------------
 * The rail on pads over rigid ground (the ballast 1e12 N/m, sleepers of 1 kg)
 * is in the continuum limit a beam on a damped Winkler foundation, k = kp/a,
 * c = cp/a per length, on the rail's mass.  A load P moving at v: in
 * xi = x - v t, EI w'''' + m v^2 w'' - c v w' + k w = P delta(xi), whose
 * steady state by the residues of its Fourier integral is
 *   w(xi) = P sum_{Re s < 0} e^{s xi} / p'(s)   (xi >= 0, ahead of the load),
 *   w(xi) = -P sum_{Re s > 0} e^{s xi} / p'(s)  (xi < 0, behind it),
 * p(s) = EI s^4 + m v^2 s^2 - c v s + k (as tests/test_trackmove.c at xi = 0).
 * A car with light, softly sprung wheelsets (10 kg, 1 kN/m: constant wheel
 * loads Q0) passes the probe; the probe's rail deflection is the superposed
 * lines of its four axles. */
typedef struct {
    double complex root[4];
    double EI, m, c, v;
} winkler;

static void winkler_init(winkler *w, double EI, double m, double c, double k, double v)
{
    double a[5] = {k, -c * v, m * v * v, 0, EI}, z[8];
    gsl_poly_complex_workspace *ws = gsl_poly_complex_workspace_alloc(5);
    assert_int_equal(gsl_poly_complex_solve(a, 5, ws, z), 0);
    gsl_poly_complex_workspace_free(ws);
    for (int i = 0; i < 4; i++)
        w->root[i] = z[2 * i] + I * z[2 * i + 1];
    w->EI = EI;
    w->m = m;
    w->c = c;
    w->v = v;
}

static double winkler_line(const winkler *w, double P, double xi)
{
    double complex sum = 0;
    for (int i = 0; i < 4; i++) {
        double complex s = w->root[i];
        double complex dp = 4 * w->EI * s * s * s + 2 * w->m * w->v * w->v * s - w->c * w->v;
        if (xi >= 0 && creal(s) < 0)
            sum += cexp(s * xi) / dp;
        if (xi < 0 && creal(s) > 0)
            sum -= cexp(s * xi) / dp;
    }
    return P * creal(sum);
}

static double winkler_error(double kmh, double *peak, double *speed_effect)
{
    char vs[64];
    snprintf(vs, sizeof vs, "run.speed_kmh=%g", kmh);
    const char *const sets[] = {"structure.type=ballasted",
                                "structure.length=60",
                                "structure.ballast_kv=1e12",
                                "structure.sleeper_mass=1",
                                "structure.sleeper_roll_inertia=1",
                                "structure.elements_per_span=4",
                                "irregularity.type=none",
                                "wheelset.mass=10",
                                "primary.kz=1e3",
                                "primary.cz=0",
                                vs,
                                NULL};
    ld_tt *tt = build(sets, NULL);
    ld_params *p = params(sets, NULL);
    double EI = ld_params_num(p, "structure.rail_E") * ld_params_num(p, "structure.rail_Iv");
    double a = ld_params_num(p, "structure.support_spacing");
    double k = ld_params_num(p, "structure.pad_kv") / a, c = ld_params_num(p, "structure.pad_cv") / a;
    double mr = ld_params_num(p, "structure.rail_mass"), V = ld_tt_speed(tt);
    ld_params_free(p);
    winkler wd, ws;
    winkler_init(&wd, EI, mr, c, k, V);
    winkler_init(&ws, EI, mr, c, k, 1e-6);
    double off[4], dt = ld_tt_dt(tt), Q0 = ld_tt_wheel_load(tt, 0), xp = ld_tt_probe_x(tt);
    axles(tt, off);
    rec r = {0, 0, 4, NULL, ld_tt_car_offset(tt, 0), tt, 0, 1};
    /* from every axle 3 m on the structure until the car's middle is as far
     * beyond the probe as it started before it */
    double s0 = off[3] + 3, T = 2 * (xp - (s0 - 0.5 * off[3])) / V;
    ld_tt_run_opts o = {T, 1 / dt, s0};
    assert_int_equal(ld_tt_run(tt, &o, record, &r, NULL), LD_OK);
    double err = 0, pk = 0, se = 0;
    for (size_t i = 0; i < r.n; i++) {
        double t = r.v[i * 4 + 3], wdyn = 0, wst = 0;
        for (int ax = 0; ax < 4; ax++) {
            double xi = xp - (s0 + V * t - off[ax]);
            wdyn += winkler_line(&wd, Q0, xi);
            wst += winkler_line(&ws, Q0, xi);
        }
        err = fmax(err, fabs(r.v[i * 4] - wdyn));
        se = fmax(se, fabs(wdyn - wst));
        pk = fmax(pk, fabs(wdyn));
    }
    free(r.v);
    ld_tt_free(tt);
    *peak = pk;
    *speed_effect = se / pk;
    return err / pk;
}

static void moving_load_winkler(void **state)
{
    (void)state;
    const double kmh[2] = {100, 500};
    for (int i = 0; i < 2; i++) {
        double pk, se, e = winkler_error(kmh[i], &pk, &se);
        print_message("Winkler moving loads, %g km/h: probe rail deflection within %.3f %% of the "
                      "closed form's peak %.4f mm (speed and damping move the closed form by "
                      "%.3f %% of it)\n",
                      kmh[i], 100 * e, 1e3 * pk, 100 * se);
        /* the discrete supports' share (0.55 % at 100 km/h), and closer to the
         * moving load's line than the static line is */
        assert_true(e < 0.01);
        assert_true(e < 0.5 * se);
    }
}

/* ---- hunting-wave partition --------------------------------------------------------- */
typedef struct {
    const rec *r;
    double dt;
} presc;

static void prescribed(void *ctx, double t, size_t bogie, double *y, double *v, double *a)
{
    const presc *p = ctx;
    size_t i = (size_t)lround(t / p->dt);
    assert_true(i < p->r->n && bogie < 2);
    const double *o = p->r->v + i * 12 + 3 * bogie;
    *y = o[0];
    *v = o[1];
    *a = o[2];
}

static double partition_error(double dt)
{
    char ds[64];
    snprintf(ds, sizeof ds, "integrator.track_dt=%g", dt);
    const char *const more[] = {"irregularity.type=sine", "irregularity.frequency_hz=3",
                                "irregularity.amplitude_pp=0.004", ds, NULL};
    ld_tt *tt = build(base, more);
    double off[4];
    axles(tt, off);
    rec a = {0, 0, 12, NULL, ld_tt_car_offset(tt, 0), tt, 0, 2}, b = a;
    ld_tt_run_opts o = {0.25, 1 / dt, off[3] + 1};
    assert_int_equal(ld_tt_run(tt, &o, record, &a, NULL), LD_OK);
    presc pr = {&a, dt};
    ld_tt_prescribe_bogies(tt, prescribed, &pr);
    assert_int_equal(ld_tt_run(tt, &o, record, &b, NULL), LD_OK);
    assert_int_equal(a.n, b.n);
    double err = 0, peak = 0;
    for (size_t c = 6; c < 12; c++) {
        double e = 0, pk = 0;
        for (size_t i = 0; i < a.n; i++) {
            e = fmax(e, fabs(a.v[i * 12 + c] - b.v[i * 12 + c]));
            pk = fmax(pk, fabs(a.v[i * 12 + c]));
        }
        assert_true(pk > 0);
        err = fmax(err, e / pk);
        peak = fmax(peak, pk);
    }
    /* the bogies themselves follow the prescription exactly */
    for (size_t i = 0; i < a.n; i++)
        assert_abs(b.v[i * 12], a.v[i * 12], 1e-15);
    free(a.v);
    free(b.v);
    ld_tt_free(tt);
    return err;
}

static void hunting_partition(void **state)
{
    (void)state;
    double e1 = partition_error(4e-4), e2 = partition_error(2e-4);
    print_message("hunting partition: other unknowns reproduced to %.3e (dt 4e-4 s), %.3e "
                  "(2e-4 s) of their peaks, ratio %.2f\n",
                  e1, e2, e1 / e2);
    assert_true(e2 < 1e-2);
    assert_true(e2 < e1);
}

/* The hunting.* keys prescribe the bogies (ld_hunt_eval, delayed along the
 * train): each bogie's lateral unknown is the wave exactly. */
typedef struct {
    ld_hunt *h;
    size_t car0;
    unsigned long n;
} hcheck;

static int hunt_sample(const ld_tt_sample *s, void *user)
{
    hcheck *c = user;
    for (size_t b = 0; b < 2; b++) {
        double y, v, a;
        ld_hunt_eval(c->h, s->t, b, &y, &v, &a);
        size_t k = c->car0 + (b ? LD_TT_BOGIE2 : LD_TT_BOGIE1) + LD_TT_Y;
        assert_abs(s->u[k], y, 1e-15);
        assert_abs(s->v[k], v, 1e-12);
    }
    c->n++;
    return 0;
}

static void hunting_from_keys(void **state)
{
    (void)state;
    const char *const more[] = {"hunting.type=sine", "hunting.amplitude=0.003",
                                "hunting.frequency_hz=2", "hunting.ramp_time=0.05",
                                "integrator.track_dt=4e-4", NULL};
    ld_tt *tt = build(base, more);
    ld_params *p = params(base, more);
    ld_hunt *h = ld_hunt_from_params(p);
    assert_non_null(h);
    double off[4];
    axles(tt, off);
    /* the rear bogie runs 2 L behind the front one */
    double x[2] = {0, off[2]};
    assert_int_equal(ld_hunt_set_layout(h, 2, x), LD_OK);
    hcheck c = {h, ld_tt_car_offset(tt, 0), 0};
    ld_tt_run_opts o = {0.3, 500, off[3] + 1};
    assert_int_equal(ld_tt_run(tt, &o, hunt_sample, &c, NULL), LD_OK);
    assert_true(c.n > 100);
    ld_hunt_free(h);
    ld_params_free(p);
    ld_tt_free(tt);
}

/* ---- convergence ---------------------------------------------------------------------- */
static double *history(const char *dt, const char *eps, size_t *n, double *dts)
{
    const char *const more[] = {"irregularity.type=sine", "irregularity.frequency_hz=3",
                                "irregularity.amplitude_pp=0.004", dt, eps, NULL};
    ld_tt *tt = build(base, more);
    double off[4];
    axles(tt, off);
    rec a = {0, 0, 4, NULL, ld_tt_car_offset(tt, 0), tt, 0, 1};
    *dts = ld_tt_dt(tt);
    /* output every 8e-4 s for every step */
    ld_tt_run_opts o = {0.3, 1250, off[3] + 1};
    assert_int_equal(ld_tt_run(tt, &o, record, &a, NULL), LD_OK);
    ld_tt_free(tt);
    *n = a.n;
    return a.v;
}

static double maxdiff(const double *a, const double *b, size_t n, size_t c, size_t w)
{
    double e = 0;
    for (size_t i = 0; i < n; i++)
        e = fmax(e, fabs(a[i * w + c] - b[i * w + c]));
    return e;
}

static void convergence(void **state)
{
    (void)state;
    const char *dts[4] = {"integrator.track_dt=8e-4", "integrator.track_dt=4e-4",
                          "integrator.track_dt=2e-4", "integrator.track_dt=1e-4"};
    double *h[4], d;
    size_t n[4];
    for (int i = 0; i < 4; i++)
        h[i] = history(dts[i], "structure.elements_per_span=2", &n[i], &d);
    for (int i = 1; i < 4; i++)
        assert_int_equal(n[i], n[0]);
    double e[3];
    for (int c = 0; c < 2; c++) {
        for (int i = 0; i < 3; i++)
            e[i] = maxdiff(h[i], h[i + 1], n[0], (size_t)c, 4);
        print_message("step halving (%s): differences %.3e %.3e %.3e, ratios %.2f %.2f\n",
                      c ? "wheel load Q1L" : "probe rail W", e[0], e[1], e[2], e[0] / e[1],
                      e[1] / e[2]);
        /* Wilson-theta is second order (4 in the limit): the rail under the
         * wheel is; the wheel load, with the wheelset's inertia on the rail's
         * acceleration and curvature (discontinuous between elements), less */
        if (c == 0) {
            assert_true(e[1] / e[2] > 3);
            assert_true(e[0] / e[1] > 2.5);
        } else {
            assert_true(e[1] / e[2] > 2);
            assert_true(e[0] / e[1] > 2);
            assert_true(e[2] < 0.01 * 52906.9);
        }
    }
    for (int i = 0; i < 4; i++)
        free(h[i]);
    const char *eps[3] = {"structure.elements_per_span=1", "structure.elements_per_span=2",
                          "structure.elements_per_span=4"};
    double *g[3];
    size_t m[3];
    for (int i = 0; i < 3; i++)
        g[i] = history("integrator.track_dt=2e-4", eps[i], &m[i], &d);
    for (int c = 0; c < 2; c++) {
        double e1 = maxdiff(g[0], g[1], m[0], (size_t)c, 4),
               e2 = maxdiff(g[1], g[2], m[0], (size_t)c, 4);
        print_message("element halving (%s): differences %.3e %.3e, ratio %.2f\n",
                      c ? "wheel load Q1L" : "probe rail W", e1, e2, e1 / e2);
        assert_true(e2 < e1);
    }
    for (int i = 0; i < 3; i++)
        free(g[i]);
}

/* ---- wheels crossing the structure's ends ------------------------------------------ */
/* A car rolls onto and off the structure, sampled at every step.  Wilson-theta
 * places the wheels at the collocation time t + 0.4 dt, so at the sample time
 * t a wheel within 0.4 V dt before the far end is no longer in the step's
 * matrices: its force must come from where the step had it (the ground), not
 * from the rail's motion at the end without its mass (before: 27 % of Q0 here,
 * 2.4 Q0 at 200 km/h on seed 002's slab track).  Every wheel load stays
 * within 20 % of Q0 (measured 2.3 %: the ends' own transients as a wheel
 * leaves the rigid ground or the rail).
 *
 * The end zones (structure.end_zone, ld_tt_end_zone): the transients are
 * confined to them.  Outside them (what --summary counts) the largest load
 * swing is within 10 % of the largest in the middle third of the track,
 * where no end is within 12 m; inside them it is at least 1.5 times that
 * (so the zone holds a transient and the bound is not empty). */
typedef struct {
    const ld_tt *tt;
    double off[4], Q0, V, L, dt, s0, worst, at;
    unsigned long crossing;
    double zone, in_zone, counted, mid, at_counted;
} ends_rec;

static int ends_sample(const ld_tt_sample *s, void *user)
{
    ends_rec *e = user;
    const ld_vehicle_sample *c = &s->car[0];
    for (int k = 0; k < 4; k++) {
        double x = c->s - e->off[k];
        if (x <= e->L && x > e->L - 0.4 * e->V * e->dt)
            e->crossing++;
        for (int w = 0; w < 2; w++) {
            double d = fabs(c->Q[k][w] - e->Q0) / e->Q0;
            if (d > e->worst) {
                e->worst = d;
                e->at = x;
            }
            if (x < 0 || x > e->L)
                continue;
            if (x < e->zone || x > e->L - e->zone) {
                e->in_zone = fmax(e->in_zone, d);
            } else if (d > e->counted) {
                e->counted = d;
                e->at_counted = x;
            }
            if (x >= e->L / 3 && x <= 2 * e->L / 3)
                e->mid = fmax(e->mid, d);
        }
    }
    return 0;
}

static void ends_crossing(void **state)
{
    (void)state;
    const char *const more[] = {"integrator.track_dt=2e-4", NULL};
    ld_tt *tt = build(base, more);
    ends_rec e = {tt, {0}, ld_tt_wheel_load(tt, 0), ld_tt_speed(tt), 36, ld_tt_dt(tt), 0, 0, 0, 0,
                  ld_tt_end_zone(tt), 0, 0, 0, 0};
    axles(tt, e.off);
    /* 36 m and the axle spacings are whole numbers of steps V dt: every axle
     * is 0.2 V dt before the end at one sample */
    e.s0 = 0.8 * e.V * e.dt;
    ld_tt_run_opts o = {(36 + e.off[3] + 2) / e.V, 1 / e.dt, e.s0};
    assert_int_equal(ld_tt_run(tt, &o, ends_sample, &e, NULL), LD_OK);
    print_message("ends: wheel loads within %.2f %% of Q0 (largest at x = %.2f m), %lu samples "
                  "of a wheel just before the far end\n",
                  100 * e.worst, e.at, e.crossing);
    print_message("ends: end zones of %g m: %.3f %% of Q0 inside them, %.3f %% outside (at x = "
                  "%.2f m), %.3f %% in the middle third\n",
                  e.zone, 100 * e.in_zone, 100 * e.counted, e.at_counted, 100 * e.mid);
    assert_true(e.crossing >= 4);
    assert_true(e.worst < 0.2);
    assert_true(e.counted <= 1.1 * e.mid);
    assert_true(e.in_zone >= 1.5 * e.mid);
    ld_tt_free(tt);
}

/* ---- the solver against the full system ------------------------------------------ */
static void bogie_wave(void *ctx, double t, size_t bogie, double *y, double *v, double *a)
{
    (void)ctx;
    double w = 2 * M_PI * 2, ph = 0.7 * (double)bogie;
    *y = 3e-3 * sin(w * t + ph);
    *v = 3e-3 * w * cos(w * t + ph);
    *a = -3e-3 * w * w * sin(w * t + ph);
}

/* max |S x - b| / max |b| for x = solve(b), S = the Wilson-theta effective
 * matrix with the car's leading axle at s (some wheelsets off the structure
 * when s is near an end) */
static double residual(ld_tt *tt, double s, double *b, double *x, double *r)
{
    ld_so_system sys;
    tt_system(tt, &sys);
    size_t n = ld_tt_nunknowns(tt);
    double tau = 1.4 * ld_tt_dt(tt), c[3] = {6 / (tau * tau), 3 / tau, 1};
    tt_place(tt, s);
    assert_int_equal(sys.factor(tt, c[0], c[1], c[2]), LD_OK);
    unsigned long seed = 12345;
    double bmax = 0;
    for (size_t i = 0; i < n; i++) {
        seed = seed * 6364136223846793005UL + 1442695040888963407UL;
        b[i] = (double)(seed >> 11) / 9007199254740992.0 - 0.5;
        x[i] = b[i];
        bmax = fmax(bmax, fabs(b[i]));
    }
    assert_int_equal(sys.solve(tt, x), LD_OK);
    assert_int_equal(sys.apply(tt, c[0], c[1], c[2], x, r), LD_OK);
    double e = 0;
    for (size_t i = 0; i < n; i++)
        e = fmax(e, fabs(r[i] - b[i]));
    return e / bmax;
}

static void solver_residual(void **state)
{
    (void)state;
    ld_tt *tt = build(base, NULL);
    double off[4];
    axles(tt, off);
    size_t n = ld_tt_nunknowns(tt);
    double *b = malloc(n * sizeof *b), *x = malloc(n * sizeof *x), *r = malloc(n * sizeof *r);
    assert_non_null(b);
    assert_non_null(x);
    assert_non_null(r);
    /* all wheelsets on, the rear ones still off, the front ones already off */
    const double at[3] = {off[3] + 9.3, off[2] - 0.1, 36 + 0.5 * off[1]};
    double worst = 0;
    for (int k = 0; k < 2; k++) {
        ld_tt_prescribe_bogies(tt, k ? bogie_wave : NULL, NULL);
        for (int i = 0; i < 3; i++) {
            double e = residual(tt, at[i], b, x, r);
            print_message("solver: residual %.2e of the load (%s, leading axle at %.2f m)\n", e,
                          k ? "bogies prescribed" : "free", at[i]);
            worst = fmax(worst, e);
        }
    }
    assert_true(worst < 1e-12);
    free(b);
    free(x);
    free(r);
    ld_tt_free(tt);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(standing_train), cmocka_unit_test(rigid_limit),
        cmocka_unit_test(moving_mass),    cmocka_unit_test(moving_load_winkler),    cmocka_unit_test(hunting_partition),
        cmocka_unit_test(hunting_from_keys),
        cmocka_unit_test(convergence),
        cmocka_unit_test(ends_crossing),
        cmocka_unit_test(solver_residual),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
