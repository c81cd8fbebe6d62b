/* The contact coupling mode (ld_tt_contact.h): the toolkit's vehicle with
 * its nonlinear wheel-rail contact on a flexible track. */
#include "testutil.h"
#include "ld_error.h"
#include "ld_tt_contact.h"
#include "ld_train.h"
#include "ld_vehicle.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    ld_params *p;
    ld_vehicle *m; /* one car, */
    ld_train *t;   /* or a train */
    ld_structure *s;
    ld_ttc *c;
} rig;

/* The default vehicle on the ballasted track with the settings sets (after
 * structure.length=48, which they may override); its structure. */
static ld_params *params_up(const char *const *sets, ld_structure **st)
{
    ld_params *p = ld_params_alloc();
    assert_non_null(p);
    assert_int_equal(ld_params_load_default_vehicle(p), LD_OK);
    static const char *const base[] = {"structure.type=ballasted", "structure.length=48", NULL};
    for (const char *const *s = base; *s; s++)
        assert_int_equal(ld_params_set(p, *s), 0);
    for (; sets && *sets; sets++)
        if (ld_params_set(p, *sets)) {
            print_error("%s\n", ld_error_message());
            fail();
        }
    *st = ld_structure_from_params(p);
    if (!*st)
        print_error("%s\n", ld_error_message());
    assert_non_null(*st);
    return p;
}

/* A handle must have been made. */
static void made(const void *h)
{
    if (!h)
        print_error("%s\n", ld_error_message());
    assert_non_null(h);
}

static void rig_up(rig *r, const char *const *sets)
{
    r->t = NULL;
    r->p = params_up(sets, &r->s);
    made(r->m = ld_vehicle_alloc(r->p, NULL));
    made(r->c = ld_ttc_alloc(r->p, r->m, r->s));
}

/* One exchange step, which must succeed. */
static void step_ok(ld_ttc *c)
{
    if (ld_ttc_step(c)) {
        print_error("%s\n", ld_error_message());
        fail();
    }
}

static void rig_down(rig *r)
{
    ld_ttc_free(r->c);
    ld_structure_free(r->s);
    ld_vehicle_free(r->m);
    ld_train_free(r->t);
    ld_params_free(r->p);
}

/* A record of a run: every wheel's Q and Y, every wheelset's y, at the
 * sample instants (one every `every` exchange steps). */
#define NREC 2048
typedef struct {
    size_t n;
    double t[NREC], Q[NREC][4][2], Y[NREC][4][2], y[NREC][4], w[NREC][4][2];
    unsigned flags[NREC][4][2];
} record;

static void put(record *rec, const ld_vehicle_sample *smp)
{
    assert_true(rec->n < NREC);
    size_t j = rec->n++;
    rec->t[j] = smp->t;
    for (int k = 0; k < 4; k++) {
        rec->y[j][k] = smp->ws_y[k];
        for (int i = 0; i < 2; i++) {
            rec->Q[j][k][i] = smp->Q[k][i];
            rec->Y[j][k][i] = smp->Y[k][i];
            rec->flags[j][k][i] = smp->flags[k][i];
        }
    }
}

/* Runs the contact mode for nsteps exchange steps from x0 (vehicle part
 * only; NULL at rest), sampling every `every` steps into rec. */
static void run_contact(rig *r, double s0, const double *x0, int loaded, int nsteps, int every,
                        record *rec)
{
    size_t n = ld_ttc_nstate(r->c);
    double *x = calloc(n, sizeof *x);
    if (x0)
        memcpy(x, x0, ld_vehicle_nstate(r->m) * sizeof *x);
    assert_int_equal(ld_ttc_init(r->c, s0, x, loaded), 0);
    free(x);
    rec->n = 0;
    for (int i = 0;; i++) {
        if (i % every == 0) {
            ld_vehicle_sample smp;
            ld_vflex_wheel w[4][2];
            assert_int_equal(ld_ttc_sample(r->c, &smp, w), 0);
            put(rec, &smp);
            for (int k = 0; k < 4; k++)
                for (int j = 0; j < 2; j++)
                    rec->w[rec->n - 1][k][j] = w[k][j].head_z;
        }
        if (i == nsteps)
            break;
        if (ld_ttc_step(r->c)) {
            print_error("%s\n", ld_error_message());
            fail();
        }
    }
}

static int rigid_fn(const ld_vehicle_sample *smp, void *user)
{
    put(user, smp);
    return 0;
}

/* A lateral sine alignment of 5 Hz at 100 km/h (5.6 m), 6 mm peak to
 * peak, ramped in over 2 m just ahead of the car standing with its leading
 * axle at S0: the car runs onto it from rest on straight track. */
#define S0 22.0
#define IRREG "irregularity.type=sine", "irregularity.frequency_hz=5", \
    "irregularity.amplitude_pp=0.006", "irregularity.start=22.5", "irregularity.ramp_length=2"

/* The largest differences of two records: wheel loads (N), wheelset
 * lateral displacements (m), and the ranges of the second. */
typedef struct {
    double dq, dy, qr, yr;
} diff;

static diff compare(const record *a, const record *b, double Q0)
{
    diff d = {0, 0, 0, 0};
    assert_int_equal(a->n, b->n);
    for (size_t j = 0; j < a->n; j++)
        for (int k = 0; k < 4; k++) {
            d.dy = fmax(d.dy, fabs(a->y[j][k] - b->y[j][k]));
            d.yr = fmax(d.yr, fabs(b->y[j][k]));
            for (int i = 0; i < 2; i++) {
                d.dq = fmax(d.dq, fabs(a->Q[j][k][i] - b->Q[j][k][i]));
                d.qr = fmax(d.qr, fabs(b->Q[j][k][i] - Q0));
            }
        }
    return d;
}

/* Rigid limit: the structure 1e4 times stiffer (rail bending and torsion,
 * pads, ballast) carries the car as the rigid-track model does (whose
 * massless rail springs are made 100 times stiffer too, so both rails are
 * effectively rigid; its tolerances tightened to 1e-8), over 0.5 s onto the
 * sine.  like = 1: like for like, the physics the rigid-track model leaves
 * out taken out of the contact mode too: the wheelsets' roll inertia (100
 * times smaller) and the primary dampers' share of the kinematic roll and
 * bounce velocities (primary.cz = 0 in both runs). */
static diff rigid_case(int like)
{
    static const char *const stiff[] = {
        "run.speed_kmh=100", "track.rail_ky=4e9", IRREG, "integrator.rtol=1e-8",
        "integrator.atol=1e-11", "structure.rail_Iv=3.217e-1", "structure.rail_Il=5.24e-2",
        "structure.rail_J=2.47e-2", "structure.pad_kv=6.5e11", "structure.pad_kl=1.5e11",
        "structure.pad_kx=2e11", "structure.pad_kt=1e9", "structure.ballast_kv=4.953e11",
        "structure.ballast_kl=5e11", NULL, NULL};
    const char *sets[sizeof stiff / sizeof *stiff];
    memcpy(sets, stiff, sizeof stiff);
    if (like)
        sets[sizeof stiff / sizeof *stiff - 2] = "primary.cz=0";
    rig r;
    rig_up(&r, sets);
    if (like)
        ld_vflex_set_roll_inertia(ld_ttc_vehicle(r.c), ld_params_num(r.p, "wheelset.yaw_inertia") / 100);
    static record flex, rigid;
    run_contact(&r, S0, NULL, 1, 5000, 10, &flex);
    ld_vehicle_run_opts o = {.t_end = 0.5, .rate_hz = 1000, .s0 = S0, .x0 = NULL};
    rigid.n = 0;
    assert_int_equal(ld_vehicle_run(r.m, &o, rigid_fn, &rigid, NULL), 0);
    double Q0 = rigid.Q[0][3][0];
    diff d = compare(&flex, &rigid, Q0);
    printf("rigid limit (%s): max |dQ| %.4g N = %.4f %% of Q0 %.6g N (Q varies by %.4g N); "
           "max |dy| %.4g m = %.4f %% of %.4g m\n", like ? "like for like" : "full contact mode",
           d.dq, 100 * d.dq / Q0, Q0, d.qr, d.dy, 100 * d.dy / d.yr, d.yr);
    assert_true(d.yr > 2e-4 && d.qr > 300);
    d.dq /= Q0;
    d.dy /= d.yr;
    rig_down(&r);
    return d;
}

static void rigid_limit(void **state)
{
    (void)state;
    diff d = rigid_case(1);
    assert_true(d.dq < 0.005);
    assert_true(d.dy < 0.01);
    /* With the wheelset roll inertia and the dampers' velocities (physics
     * of the contact mode): the lateral response still within 1 %; the
     * wheel loads differ by the roll inertia's J d2(roll)/dt2 / e0, reported. */
    d = rigid_case(0);
    assert_true(d.dy < 0.01);
}

/* The rail's static deflection (trackdyn --static: ld_structure_static
 * under point loads P = Q0 on both rails and H = Y0 towards the field side,
 * applied as trackdyn applies them) with the leading axle at s. */
static void static_line(ld_structure *st, const ld_vehicle *m, double s, double Q0, double Y0,
                        double *u)
{
    memset(u, 0, ld_structure_ndof(st) * sizeof *u);
    for (int k = 0; k < 4; k++) {
        double x = s - ld_vehicle_axle_offset(m, k);
        for (int rail = 0; rail < 2; rail++) {
            ld_structure_add_force(st, u, x, rail, LD_DIR_VERTICAL, Q0);
            ld_structure_add_force(st, u, x, rail, LD_DIR_LATERAL, rail == LD_RAIL_LEFT ? Y0 : -Y0);
        }
    }
    assert_int_equal(ld_structure_static(st, u), 0);
}

/* Standing train: a car at walking pace (5 km/h; creepage is relative to
 * the speed, so speed 0 itself is singular) on the statically loaded track.
 * The wheel forces are Q0 and the table's static lateral force Y0
 * (independently: the suspension preloads plus the wheelset's weight, and
 * the rigid-track model's force), and for 0.2 s the rail deflection under
 * every wheel is trackdyn --static's under them at the wheels' present
 * positions (on a structure of its own: the static solve and the time
 * integration share one factorisation slot). */
static void standing(void **state)
{
    (void)state;
    static const char *const sets[] = {"run.speed_kmh=5", NULL};
    rig r;
    rig_up(&r, sets);
    const double g = 9.80665;
    double Q0 = (ld_params_num(r.p, "body.mass") / 8 + ld_params_num(r.p, "bogie.mass") / 4 +
                 ld_params_num(r.p, "wheelset.mass") / 2) * g;
    ld_vehicle_sample rs;
    double *x0 = calloc(ld_vehicle_nstate(r.m), sizeof *x0);
    assert_int_equal(ld_vehicle_eval(r.m, 0, S0, x0, &rs), 0);
    free(x0);
    double Y0 = rs.Y[0][0];
    ld_structure *st = ld_structure_from_params(r.p);
    assert_non_null(st);
    double *u = calloc(ld_structure_ndof(st), sizeof *u);
    size_t nx = ld_ttc_nstate(r.c);
    double *x = calloc(nx, sizeof *x);
    assert_int_equal(ld_ttc_init(r.c, S0, x, 1), 0);
    free(x);
    double ew = 0, eq = 0, ey = 0, w0 = 0;
    for (int step = 0; step <= 2000; step++) {
        if (step % 100 == 0) {
            ld_vehicle_sample smp;
            ld_vflex_wheel w[4][2];
            assert_int_equal(ld_ttc_sample(r.c, &smp, w), 0);
            static_line(st, r.m, smp.s, Q0, Y0, u);
            const double *ut = ld_ttc_track_u(r.c);
            for (int k = 0; k < 4; k++)
                for (int i = 0; i < 2; i++) {
                    int rail = i ? LD_RAIL_RIGHT : LD_RAIL_LEFT;
                    double ws = ld_structure_rail(r.s, u, w[k][i].s, rail, LD_DIR_VERTICAL, 0);
                    double wt = ld_structure_rail(r.s, ut, w[k][i].s, rail, LD_DIR_VERTICAL, 0);
                    ew = fmax(ew, fabs(wt - ws) / ws);
                    w0 = fmax(w0, ws);
                    eq = fmax(eq, fabs(smp.Q[k][i] - Q0) / Q0);
                    ey = fmax(ey, fabs(smp.Y[k][i] - Y0) / Q0);
                    assert_int_equal(smp.flags[k][i] & LD_VEHICLE_LIFT, 0);
                }
        }
        if (step < 2000)
            step_ok(r.c);
    }
    printf("standing: rail deflection %.4g mm under Q0 %.6g N, Y0 %.5g N; over 0.2 s at 5 km/h "
           "max |w - w_static|/w_static %.2e, |Q - Q0|/Q0 %.2e, |Y - Y0|/Q0 %.2e\n", 1e3 * w0, Q0,
           Y0, ew, eq, ey);
    assert_true(w0 > 2e-4);
    assert_true(ew < 0.005);
    assert_true(eq < 0.005 && ey < 0.005);
    free(u);
    ld_structure_free(st);
    rig_down(&r);
}

/* A lifted wheelset: ws1 starts 0.5 mm above its seat at 100 km/h (the
 * track statically loaded by the other three, so its rail is up).  Both
 * its wheels report Q = 0 and LD_VEHICLE_LIFT while in the air, where it
 * falls as m z'' = -(2 P1 + m g) (preloads of its primary springs and its
 * weight; the springs' change over 0.5 mm is 1e6 N/m x 5e-4 m per box,
 * 1 % of that), then lands: Q > 0 and no flag. */
static void lift(void **state)
{
    (void)state;
    static const char *const sets[] = {"run.speed_kmh=100", NULL};
    rig r;
    rig_up(&r, sets);
    size_t nv = ld_vehicle_nstate(r.m), nx = ld_ttc_nstate(r.c);
    double *x = calloc(nx, sizeof *x);
    const double z0 = 5e-4;
    x[nv] = z0; /* ws1 bounce, ld_vflex_nstate's order */
    assert_int_equal(ld_ttc_init(r.c, S0, x, 1), 0);
    free(x);
    const double g = 9.80665, mw = ld_params_num(r.p, "wheelset.mass");
    double P1 = (ld_params_num(r.p, "body.mass") / 8 + ld_params_num(r.p, "bogie.mass") / 4) * g;
    /* the seat put it on its rail, which the static track under the others has lifted */
    double zs = ld_ttc_state(r.c)[nv];
    double acc = -(2 * P1 + mw * g) / mw, t_air = 0, zerr = 0;
    int landed = 0, lifted_steps = 0;
    for (int step = 0; step < 400 && !landed; step++) {
        ld_vehicle_sample smp;
        assert_int_equal(ld_ttc_sample(r.c, &smp, NULL), 0);
        int lifted = smp.Q[0][0] == 0 && smp.Q[0][1] == 0;
        if (lifted) {
            assert_true(smp.flags[0][0] & LD_VEHICLE_LIFT);
            assert_true(smp.flags[0][1] & LD_VEHICLE_LIFT);
            double t = smp.t, z = ld_ttc_state(r.c)[nv];
            zerr = fmax(zerr, fabs(z - (zs + 0.5 * acc * t * t)));
            t_air = t;
            lifted_steps++;
        } else {
            assert_true(smp.Q[0][0] > 0 && smp.Q[0][1] > 0);
            assert_int_equal(smp.flags[0][0] & LD_VEHICLE_LIFT, 0);
            landed = 1;
        }
        for (int k = 1; k < 4; k++)
            assert_true(smp.Q[k][0] > 0 && smp.Q[k][1] > 0);
        assert_int_equal(ld_ttc_step(r.c), 0);
    }
    printf("lift: in the air %d steps (to %.4f s), fall within %.3g m of z(0) + a t^2/2 "
           "(a = %.4g m/s^2)\n", lifted_steps, t_air, zerr, acc);
    assert_true(landed && lifted_steps > 10);
    assert_true(zerr < 0.02 * z0);
    rig_down(&r);
}

/* The largest differences of successive halvings: e[h][q] for wheel loads,
 * lateral wheel forces, rail deflections under the wheels, wheelset
 * displacements. */
static void halving_errors(const record *rec, int nh, double e[][4], const char *what)
{
    for (int h = 0; h + 1 < nh; h++) {
        const record *a = &rec[h], *b = &rec[h + 1];
        for (int q = 0; q < 4; q++)
            e[h][q] = 0;
        assert_int_equal(a->n, b->n);
        for (size_t j = 0; j < a->n; j++)
            for (int k = 0; k < 4; k++) {
                e[h][3] = fmax(e[h][3], fabs(a->y[j][k] - b->y[j][k]));
                for (int i = 0; i < 2; i++) {
                    e[h][0] = fmax(e[h][0], fabs(a->Q[j][k][i] - b->Q[j][k][i]));
                    e[h][1] = fmax(e[h][1], fabs(a->Y[j][k][i] - b->Y[j][k][i]));
                    e[h][2] = fmax(e[h][2], fabs(a->w[j][k][i] - b->w[j][k][i]));
                }
            }
        printf("step halving (%s) %.3g -> %.3g s: max |dQ| %.4g N, |dY| %.4g N, |dw_rail| %.4g m, "
               "|dy| %.4g m\n", what, 2e-4 / (1 << h), 1e-4 / (1 << h), e[h][0], e[h][1], e[h][2],
               e[h][3]);
    }
}

/* Step-halving: the car at 160 km/h onto the sine (8 mm peak to peak) on
 * the default ballasted track, exchange (and track) steps H = 2e-4, 1e-4,
 * 5e-5 s over 0.2 s, sampled each 1 ms; e(H) = max |r(H) - r(H/2)|.  The
 * wheelset displacements converge at second order (e falls by 3 or more a
 * halving), the rail deflections under the wheels at least at first order
 * (1.8).  The wheel loads and lateral forces carry a ripple of about 1 kHz
 * (the wheel-rail contact resonance, excited as the wheels cross the
 * rail's elements and supports; about +-100 N), which H = 1e-4 s does not
 * resolve (omega H ~ 0.6): their samples differ by a fraction of its
 * amplitude whatever the step (printed), and the check is that H = 1e-4
 * and 5e-5 s agree: wheel loads and lateral forces within 0.5 % of Q0,
 * rail deflections and wheelset displacements within 1 % of their
 * largest values. */
/* The exchange steps of the halving checks. */
static const char *const halving_keys[] = {"integrator.track_dt=2e-4", "integrator.track_dt=1e-4",
                                           "integrator.track_dt=5e-5"};

static void step_halving(void **state)
{
    (void)state;
    const char *const *hs = halving_keys;
    enum { NH = 3 };
    static record pt[NH];
    double Q0 = 0;
    for (int h = 0; h < NH; h++) {
        const char *sets[] = {"run.speed_kmh=160", IRREG, "irregularity.amplitude_pp=0.008", hs[h],
                              NULL};
        rig r;
        rig_up(&r, sets);
        int every = 5 << h;
        run_contact(&r, S0, NULL, 1, 200 * every, every, &pt[h]);
        Q0 = pt[h].Q[0][3][0];
        rig_down(&r);
    }
    double e[NH - 1][4];
    halving_errors(pt, NH, e, "1 ms samples");
    double ymax = 0, qmax = 0, wmax = 0;
    for (size_t j = 0; j < pt[NH - 1].n; j++)
        for (int k = 0; k < 4; k++) {
            ymax = fmax(ymax, fabs(pt[NH - 1].y[j][k]));
            for (int i = 0; i < 2; i++) {
                qmax = fmax(qmax, fabs(pt[NH - 1].Q[j][k][i] - Q0));
                wmax = fmax(wmax, fabs(pt[NH - 1].w[j][k][i]));
            }
        }
    printf("ratios e(2e-4)/e(1e-4): Q %.3g, Y %.3g, w_rail %.3g, y %.3g; at H = 1e-4 s: Q %.3f %% "
           "of Q0 (Q varies by %.4g N), Y %.3f %% of Q0, w_rail %.3f %% of %.4g mm, y %.4f %% of "
           "%.3g mm\n", e[0][0] / e[1][0], e[0][1] / e[1][1], e[0][2] / e[1][2],
           e[0][3] / e[1][3], 100 * e[1][0] / Q0, qmax, 100 * e[1][1] / Q0, 100 * e[1][2] / wmax,
           1e3 * wmax, 100 * e[1][3] / ymax, 1e3 * ymax);
    assert_true(ymax > 5e-4 && qmax > 500);
    assert_true(e[0][3] > 3 * e[1][3]);
    assert_true(e[0][2] > 1.8 * e[1][2]);
    assert_true(e[1][0] < 0.005 * Q0 && e[1][1] < 0.005 * Q0);
    assert_true(e[1][2] < 0.01 * wmax && e[1][3] < 0.01 * ymax);
}

/* Flange contact on the flexible track: a 1500 m curve without cant at
 * 200 km/h, where the rigid-track model's steady state has every outer
 * (right) wheel on its flange (y about -1.05 flange gaps); the contact
 * mode starts there on the default ballasted track, 0.1 s at H = 1e-4,
 * 5e-5 and 2.5e-5 s.  The outer wheels' contact is two-point (tread and
 * flange) and chatters: short flange-force spikes whose timing depends on
 * H, so single samples differ a lot (printed).  Compared: the 10 ms means
 * (trapezoid rule over every step) of the wheel loads, lateral forces and
 * wheelset displacements.  Their differences fall by more than 1.8 a
 * halving, and H = 5e-5 s is accurate enough (against 2.5e-5 s: within
 * 1 % of Q0, and of the flange gap); H = 1e-4 s is not (printed: several
 * % of Q0).  The leading wheelset stays beyond its flange gap with an
 * outer lateral force above 10 kN. */
enum { FL_WIN_MS = 10, FL_NWIN = 10, FL_NMS = FL_WIN_MS * FL_NWIN };
typedef struct {
    double Q[FL_NWIN][4][2], Y[FL_NWIN][4][2], y[FL_NWIN][4];
    double q1[FL_NMS][4][2]; /* 1 ms samples of Q */
} flange_rec;

static void flange_run(double H, const char *hkey, flange_rec *fr, double *Q0, double *gap)
{
    const char *sets[] = {"run.speed_kmh=200", "track.radius=1500", "track.curve_start=0",
                          "track.transition_length=0", hkey, NULL};
    rig r;
    rig_up(&r, sets);
    double *x0 = calloc(ld_ttc_nstate(r.c), sizeof *x0);
    assert_int_equal(ld_vehicle_steady_on_track(r.m, x0, NULL), 0);
    assert_int_equal(ld_ttc_init(r.c, S0, x0, 1), 0);
    free(x0);
    memset(fr, 0, sizeof *fr);
    int per_ms = (int)lround(1e-3 / H), win = FL_WIN_MS * per_ms;
    ld_vehicle_sample prev, smp;
    assert_int_equal(ld_ttc_sample(r.c, &prev, NULL), 0);
    for (int i = 1; i <= FL_NWIN * win; i++) {
        step_ok(r.c);
        assert_int_equal(ld_ttc_sample(r.c, &smp, NULL), 0);
        int wdx = (i - 1) / win;
        for (int k = 0; k < 4; k++) {
            fr->y[wdx][k] += 0.5 * (prev.ws_y[k] + smp.ws_y[k]) / win;
            for (int j = 0; j < 2; j++) {
                fr->Q[wdx][k][j] += 0.5 * (prev.Q[k][j] + smp.Q[k][j]) / win;
                fr->Y[wdx][k][j] += 0.5 * (prev.Y[k][j] + smp.Y[k][j]) / win;
                if (i % per_ms == 0)
                    fr->q1[i / per_ms - 1][k][j] = smp.Q[k][j];
            }
        }
        prev = smp;
    }
    *Q0 = (ld_params_num(r.p, "body.mass") / 8 + ld_params_num(r.p, "bogie.mass") / 4 +
           ld_params_num(r.p, "wheelset.mass") / 2) * 9.80665;
    *gap = ld_vehicle_flange_gap(r.m);
    rig_down(&r);
}

static void flange_diff(const flange_rec *a, const flange_rec *b, double d[4])
{
    d[0] = d[1] = d[2] = d[3] = 0;
    for (int w = 0; w < FL_NWIN; w++)
        for (int k = 0; k < 4; k++) {
            d[2] = fmax(d[2], fabs(a->y[w][k] - b->y[w][k]));
            for (int j = 0; j < 2; j++) {
                d[0] = fmax(d[0], fabs(a->Q[w][k][j] - b->Q[w][k][j]));
                d[1] = fmax(d[1], fabs(a->Y[w][k][j] - b->Y[w][k][j]));
            }
        }
    for (int m = 0; m < FL_NMS; m++)
        for (int k = 0; k < 4; k++)
            for (int j = 0; j < 2; j++)
                d[3] = fmax(d[3], fabs(a->q1[m][k][j] - b->q1[m][k][j]));
}

static void flange_curve(void **state)
{
    (void)state;
    static flange_rec fr[3];
    static const double H[3] = {1e-4, 5e-5, 2.5e-5};
    static const char *const key[3] = {"integrator.track_dt=1e-4", "integrator.track_dt=5e-5",
                                        "integrator.track_dt=2.5e-5"};
    double Q0, gap, d[2][4], ymin = INFINITY, Ymin = INFINITY;
    for (int h = 0; h < 3; h++)
        flange_run(H[h], key[h], &fr[h], &Q0, &gap);
    for (int h = 0; h < 2; h++) {
        flange_diff(&fr[h], &fr[h + 1], d[h]);
        printf("flange curve, H %.3g vs %.3g s: 10 ms means Q %.3f %% of Q0, Y %.3f %% of Q0, y "
               "%.3f %% of the gap; 1 ms samples of Q up to %.4g N apart\n", H[h], H[h + 1],
               100 * d[h][0] / Q0, 100 * d[h][1] / Q0, 100 * d[h][2] / gap, d[h][3]);
    }
    for (int w = 0; w < FL_NWIN; w++) {
        ymin = fmin(ymin, -fr[2].y[w][0]);
        Ymin = fmin(Ymin, fr[2].Y[w][0][1]);
    }
    printf("flange curve: ws1's 10 ms means at least %.3g mm to the right (flange gap %.3g mm), "
           "outer Y at least %.4g N\n", 1e3 * ymin, 1e3 * gap, Ymin);
    assert_true(ymin > gap && Ymin > 1e4);
    for (int q = 0; q < 3; q++)
        assert_true(d[0][q] > 1.8 * d[1][q]);
    assert_true(d[1][0] < 0.01 * Q0 && d[1][1] < 0.01 * Q0 && d[1][2] < 0.01 * gap);
}

/* Rigid ground beyond the ends: the car on the default ballasted track cut
 * to 24 m (the car's axles span 19 m), straight and smooth, at 160 km/h
 * from its leading axle 3 m before the structure (beyond the ends'
 * influence: 0.05 of the end's) to its last one 1 m past the far end, at
 * H = 2e-4, 1e-4 and 5e-5 s.  No irregularity, so Q - Q0 is the ends'
 * transients and the ripple of the wheels crossing the rail's elements and
 * supports.  Asserted: the wheel loads stay within 5 % of Q0 at every H
 * (measured: printed; a level ground at the end's static deflection gave
 * 9.7 %), and the run converges as H is halved: the 2 ms
 * means of every wheel's Q (trapezoid rule over every step; single samples
 * carry the 1 kHz contact ripple that H = 1e-4 s does not resolve, see
 * step_halving) differ by at least 1.8 times less from 1e-4 to 5e-5 s than
 * from 2e-4 to 1e-4 s, and by less than 0.5 % of Q0. */
enum { ENDS_WIN_MS = 2, ENDS_NWIN = 600 };
typedef struct {
    size_t n;
    double Q[ENDS_NWIN][4][2];
} ends_rec;

static void ends_run(double H, const char *hkey, ends_rec *e, double *worst, double *where,
                     double *Q0)
{
    const char *sets[] = {"run.speed_kmh=160", "structure.length=24", hkey, NULL};
    rig r;
    rig_up(&r, sets);
    double V = ld_params_num(r.p, "run.speed_kmh") / 3.6, s0 = -3;
    double s_end = 24 + ld_vehicle_axle_offset(r.m, 3) + 1;
    int win = (int)lround(ENDS_WIN_MS * 1e-3 / H);
    int nwin = (int)ceil((s_end - s0) / V / (ENDS_WIN_MS * 1e-3));
    assert_true(nwin <= ENDS_NWIN);
    double *x = calloc(ld_ttc_nstate(r.c), sizeof *x);
    assert_int_equal(ld_ttc_init(r.c, s0, x, 1), 0);
    free(x);
    *Q0 = (ld_params_num(r.p, "body.mass") / 8 + ld_params_num(r.p, "bogie.mass") / 4 +
           ld_params_num(r.p, "wheelset.mass") / 2) * 9.80665;
    *worst = 0;
    memset(e, 0, sizeof *e);
    e->n = (size_t)nwin;
    ld_vehicle_sample prev, smp;
    ld_vflex_wheel w[4][2];
    assert_int_equal(ld_ttc_sample(r.c, &prev, NULL), 0);
    for (int i = 1; i <= nwin * win; i++) {
        step_ok(r.c);
        assert_int_equal(ld_ttc_sample(r.c, &smp, w), 0);
        for (int k = 0; k < 4; k++)
            for (int j = 0; j < 2; j++) {
                double d = fabs(smp.Q[k][j] - *Q0) / *Q0;
                e->Q[(i - 1) / win][k][j] += 0.5 * (prev.Q[k][j] + smp.Q[k][j]) / win;
                if (d > *worst) {
                    *worst = d;
                    *where = w[k][j].s;
                }
            }
        prev = smp;
    }
    rig_down(&r);
}

static void ends(void **state)
{
    (void)state;
    static const double H[3] = {2e-4, 1e-4, 5e-5};
    const char *const *hs = halving_keys;
    static ends_rec rec[3];
    double worst[3], where[3], Q0 = 0, e[2] = {0, 0};
    for (int h = 0; h < 3; h++) {
        ends_run(H[h], hs[h], &rec[h], &worst[h], &where[h], &Q0);
        printf("ends, H = %.3g s: wheel loads within %.3f %% of Q0 (largest at x = %.3f m)\n", H[h],
               100 * worst[h], where[h]);
        assert_true(worst[h] < 0.05);
    }
    for (int h = 0; h < 2; h++) {
        assert_int_equal(rec[h].n, rec[h + 1].n);
        for (size_t j = 0; j < rec[h].n; j++)
            for (int k = 0; k < 4; k++)
                for (int i = 0; i < 2; i++)
                    e[h] = fmax(e[h], fabs(rec[h].Q[j][k][i] - rec[h + 1].Q[j][k][i]));
    }
    printf("ends, step halving of the 2 ms means of Q: max |dQ| %.4g N (2e-4 / 1e-4 s), %.4g N "
           "(1e-4 / 5e-5 s), ratio %.3g; %.3f %% of Q0\n", e[0], e[1], e[0] / e[1], 100 * e[1] / Q0);
    assert_true(e[0] > 1.8 * e[1]);
    assert_true(e[1] < 0.005 * Q0);
}

/* ---- trains ------------------------------------------------------------- */

/* Allocation counter (glibc's allocator underneath; not under ASan, which
 * has its own). */
#if defined(__SANITIZE_ADDRESS__)
#define COUNT_ALLOCS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define COUNT_ALLOCS 0
#endif
#endif
#ifndef COUNT_ALLOCS
#define COUNT_ALLOCS 1
#endif
static unsigned long n_allocs;
#if COUNT_ALLOCS
extern void *__libc_malloc(size_t);
extern void *__libc_calloc(size_t, size_t);
extern void *__libc_realloc(void *, size_t);
void *malloc(size_t n)
{
    n_allocs++;
    return __libc_malloc(n);
}
void *calloc(size_t n, size_t m)
{
    n_allocs++;
    return __libc_calloc(n, m);
}
void *realloc(void *q, size_t n)
{
    n_allocs++;
    return __libc_realloc(q, n);
}
#endif

static void train_up(rig *r, const char *const *sets)
{
    r->m = NULL;
    r->p = params_up(sets, &r->s);
    made(r->t = ld_train_alloc(r->p, NULL));
    made(r->c = ld_ttc_alloc_train(r->p, r->t, r->s));
}

/* Per-car records of a train run, and the connection forces. */
#define MAXCARS 3
typedef struct {
    record car[MAXCARS];
    double conn[NREC][3];
    double bal;   /* max |sum of the wrench forces on all bodies| */
    double fmax;  /* max |connection force| */
    double bay[NREC][MAXCARS]; /* car-body lateral acceleration above the front bogie */
    unsigned long allocs;
} train_record;

/* The train from rest at s0 for nsteps exchange steps, sampled every
 * `every`; Newton's third law checked at every step. */
static void run_train(rig *r, double s0, const double *x0, int nsteps, int every,
                      train_record *tr)
{
    size_t nc = ld_ttc_ncars(r->c);
    assert_true(nc <= MAXCARS);
    assert_int_equal(ld_ttc_init(r->c, s0, x0, 1), 0);
    for (size_t k = 0; k < nc; k++)
        tr->car[k].n = 0;
    tr->bal = tr->fmax = 0;
    size_t ns = 0;
    unsigned long a0 = n_allocs;
    for (int i = 0;; i++) {
        double sum[3] = {0, 0, 0};
        for (size_t k = 0; k < nc; k++)
            for (int j = 0; j < 3; j++) {
                const double *W = ld_ttc_car_wrench(r->c, k);
                sum[j] += W[j];
                tr->fmax = fmax(tr->fmax, fabs(W[j]));
            }
        for (int j = 0; j < 3; j++)
            tr->bal = fmax(tr->bal, fabs(sum[j]));
        if (i % every == 0) {
            for (size_t k = 0; k < nc; k++) {
                ld_vehicle_sample smp;
                assert_int_equal(ld_ttc_sample_car(r->c, k, &smp, NULL), 0);
                put(&tr->car[k], &smp);
                tr->bay[ns][k] = smp.body_ay[0];
            }
            if (nc > 1)
                memcpy(tr->conn[ns], ld_ttc_conn(r->c), sizeof tr->conn[ns]);
            ns++;
        }
        if (i == nsteps)
            break;
        step_ok(r->c);
    }
    tr->allocs = n_allocs - a0;
}

/* Records the rigid-track train's samples. */
static int rigid_train_fn(const ld_train_sample *smp, void *user)
{
    train_record *tr = user;
    size_t j = tr->car[0].n;
    for (size_t k = 0; k < smp->ncars; k++) {
        put(&tr->car[k], &smp->car[k]);
        tr->bay[j][k] = smp->car[k].body_ay[0];
    }
    if (smp->ncars > 1)
        memcpy(tr->conn[j], smp->conn, sizeof tr->conn[j]);
    return 0;
}

/* Largest |a - b| of the connection forces (x y z of the first) and the
 * largest |b|. */
static void conn_diff(const train_record *a, const train_record *b, size_t n, double d[2])
{
    d[0] = d[1] = 0;
    for (size_t j = 0; j < n; j++)
        for (int i = 0; i < 3; i++) {
            d[0] = fmax(d[0], fabs(a->conn[j][i] - b->conn[j][i]));
            d[1] = fmax(d[1], fabs(b->conn[j][i]));
        }
}

/* Two-car train in the rigid limit: as rigid_case like for like (the
 * structure 1e4 times stiffer, primary.cz = 0, wheelset roll inertia / 100)
 * against ld_train_run (the rigid-track train, partitioned, tolerances
 * 1e-8), default couplers, inter-car yaw dampers of 3e5 N s/m a side and a
 * lateral damper of 1e5 N s/m, 0.5 s at 100 km/h (as rigid_case: like for
 * like, the wheelsets' roll mode at a hundredth of their roll inertia is
 * weakly unstable in the co-simulation and grows to 50 % of Q0 by 1.1 s, one
 * car as well): car 1 onto the 5 Hz sine, the bodies released 5 mm (car 1)
 * and 3 mm (car 2) to the left and right of the track.  Asserted: every
 * car's wheel loads within 0.5 % of Q0 and wheelset displacements within
 * 1 % of their range, the connection forces within 1 % of theirs, Newton's
 * third law at every step (the wrenches' forces on all bodies sum to zero
 * within 1e-12 of the largest), and no allocation in the loop. */
#define S0T 50.0
static void train_rigid(void **state)
{
    (void)state;
    static const char *const sets[] = {
        "run.speed_kmh=100", "track.rail_ky=4e9", "irregularity.type=sine",
        "irregularity.frequency_hz=5", "irregularity.amplitude_pp=0.006",
        "irregularity.start=50.5", "irregularity.ramp_length=2", "integrator.rtol=1e-8",
        "integrator.atol=1e-11", "structure.rail_Iv=3.217e-1", "structure.rail_Il=5.24e-2",
        "structure.rail_J=2.47e-2", "structure.pad_kv=6.5e11", "structure.pad_kl=1.5e11",
        "structure.pad_kx=2e11", "structure.pad_kt=1e9", "structure.ballast_kv=4.953e11",
        "structure.ballast_kl=5e11", "primary.cz=0", "structure.length=72", "train.cars=2",
        "intercar.cyaw=3e5", "intercar.cy=1e5", NULL};
    rig r;
    train_up(&r, sets);
    for (size_t k = 0; k < 2; k++)
        ld_vflex_set_roll_inertia(ld_ttc_car_vehicle(r.c, k),
                                  ld_params_num(r.p, "wheelset.yaw_inertia") / 100);
    const ld_vehicle *m = ld_train_car(r.t, 0);
    size_t nv = ld_vehicle_nstate(m), iy = ld_vehicle_state_index(m, "body.y");
    double *x0 = calloc(ld_ttc_nstate(r.c), sizeof *x0), xr[2 * 64] = {0};
    assert_true(nv <= 64);
    const double y0[2] = {5e-3, -3e-3};
    for (size_t k = 0; k < 2; k++) {
        x0[ld_ttc_car_offset(r.c, k) + iy] = y0[k];
        xr[k * nv + iy] = y0[k];
    }
    static train_record flex, rigid;
    run_train(&r, S0T, x0, 5000, 10, &flex);
    free(x0);
    ld_vehicle_run_opts o = {.t_end = 0.5, .rate_hz = 1000, .s0 = S0T, .x0 = xr};
    for (size_t k = 0; k < 2; k++)
        rigid.car[k].n = 0;
    assert_int_equal(ld_train_run(r.t, &o, rigid_train_fn, &rigid, NULL), 0);
    for (size_t k = 0; k < 2; k++) {
        double Q0 = rigid.car[k].Q[0][3][0];
        diff d = compare(&flex.car[k], &rigid.car[k], Q0);
        printf("train rigid limit, car %zu: max |dQ| %.4g N = %.4f %% of Q0 (Q varies by %.4g N); "
               "max |dy| %.4g m = %.4f %% of %.4g m\n", k + 1, d.dq, 100 * d.dq / Q0, d.qr, d.dy,
               100 * d.dy / d.yr, d.yr);
        assert_true(d.yr > 5e-5 && d.qr > 100);
        assert_true(d.dq < 0.005 * Q0);
        assert_true(d.dy < 0.01 * d.yr);
    }
    double dc[2];
    conn_diff(&flex, &rigid, flex.car[0].n, dc);
    printf("train rigid limit: connection forces within %.4g N = %.3f %% of their largest %.4g N; "
           "wrench forces balance within %.3g N of %.4g N; %lu allocations in the loop\n", dc[0],
           100 * dc[0] / dc[1], dc[1], flex.bal, flex.fmax, flex.allocs);
    assert_true(dc[1] > 100 && dc[0] < 0.01 * dc[1]);
    assert_true(flex.bal <= 1e-12 * flex.fmax);
    if (COUNT_ALLOCS)
        assert_true(flex.allocs == 0);
    rig_down(&r);
}

/* Uncoupled cars (couplers 0, no inter-car dampers; car.length 60 m, so
 * 41 m between the cars) on the default ballasted track, both
 * bodies released 5 mm to the left at 100 km/h for 0.3 s: each car is the
 * one-car run from its own leading axle's place (the train's delayed by the
 * car's offset), within 1e-4 of the response (the cars still share the
 * track: printed). */
static void train_uncoupled(void **state)
{
    (void)state;
    static const char *const sets[] = {"run.speed_kmh=100", "structure.length=108",
                                       "car.length=60", "coupler.kx=0", "coupler.ky=0",
                                       "coupler.kz=0", "train.cars=2", NULL};
    rig r;
    train_up(&r, sets);
    const double s0 = 90;
    size_t n = ld_ttc_nstate(r.c), nv = ld_vehicle_nstate(ld_train_car(r.t, 0));
    size_t iy = ld_vehicle_state_index(ld_train_car(r.t, 0), "body.y");
    double *x0 = calloc(n, sizeof *x0);
    for (size_t k = 0; k < 2; k++)
        x0[ld_ttc_car_offset(r.c, k) + iy] = 5e-3;
    static train_record tr;
    run_train(&r, s0, x0, 3000, 10, &tr);
    for (size_t k = 0; k < 2; k++) {
        const char *one[] = {"run.speed_kmh=100", "structure.length=108", NULL};
        rig r1;
        rig_up(&r1, one);
        static record solo;
        double *x1 = calloc(nv, sizeof *x1);
        x1[iy] = 5e-3;
        run_contact(&r1, s0 - ld_train_car_offset(r.t, k), x1, 1, 3000, 10, &solo);
        free(x1);
        double Q0 = solo.Q[0][3][0];
        diff d = compare(&tr.car[k], &solo, Q0);
        printf("uncoupled car %zu against the one-car run %.1f m behind: max |dQ| %.3g N (Q varies "
               "by %.4g N), max |dy| %.3g m of %.3g m\n", k + 1, ld_train_car_offset(r.t, k), d.dq,
               d.qr, d.dy, d.yr);
        assert_true(d.yr > 5e-5 && d.qr > 100);
        assert_true(d.dq < 1e-4 * d.qr && d.dy < 1e-4 * d.yr);
        rig_down(&r1);
    }
    free(x0);
    rig_down(&r);
}

/* Step halving of a two-car train on the default ballasted track at
 * 160 km/h, the leading car's body released 5 mm to the left, inter-car
 * yaw dampers of 1e6 N s/m a side (the largest of README's table) and a
 * lateral damper of 1e5 N s/m, 0.3 s at H = 2e-4, 1e-4, 5e-5 s, sampled
 * each 1 ms: the connection forces converge at second order (their
 * differences fall by more than 3 a halving; with the wrenches held over a
 * step instead of extrapolated, 2.0) and at 1e-4 s are within 0.5 % of
 * their largest; the wheelsets' lateral displacements of both cars as in
 * step_halving (falling by more than 3, within 1 % at 1e-4 s); and the
 * wrenches balance at every step. */
static void train_halving(void **state)
{
    (void)state;
    const char *const *hs = halving_keys;
    enum { NH = 3 };
    static train_record tr[NH];
    for (int h = 0; h < NH; h++) {
        const char *sets[] = {"run.speed_kmh=160", "structure.length=72", "train.cars=2",
                              "intercar.cyaw=1e6", "intercar.cy=1e5", hs[h], NULL};
        rig r;
        train_up(&r, sets);
        double *x0 = calloc(ld_ttc_nstate(r.c), sizeof *x0);
        x0[ld_vehicle_state_index(ld_train_car(r.t, 0), "body.y")] = 5e-3;
        int every = 5 << h;
        run_train(&r, S0T, x0, 300 * every, every, &tr[h]);
        free(x0);
        assert_true(tr[h].bal <= 1e-12 * tr[h].fmax);
        rig_down(&r);
    }
    double ec[NH - 1][2], ey[NH - 1] = {0, 0}, ymax = 0;
    for (int h = 0; h + 1 < NH; h++) {
        conn_diff(&tr[h], &tr[h + 1], tr[h].car[0].n, ec[h]);
        for (size_t k = 0; k < 2; k++) {
            diff d = compare(&tr[h].car[k], &tr[h + 1].car[k], 0);
            ey[h] = fmax(ey[h], d.dy);
            ymax = fmax(ymax, d.yr);
        }
        printf("train step halving %.3g -> %.3g s: connection forces max |dF| %.4g N (largest "
               "%.4g N), wheelsets max |dy| %.4g m (largest %.4g m)\n", 2e-4 / (1 << h),
               1e-4 / (1 << h), ec[h][0], ec[h][1], ey[h], ymax);
    }
    printf("train step halving ratios: connection forces %.3g, wheelsets %.3g\n",
           ec[0][0] / ec[1][0], ey[0] / ey[1]);
    assert_true(ec[1][1] > 100 && ymax > 5e-5);
    assert_true(ec[0][0] > 3 * ec[1][0] && ec[1][0] < 0.005 * ec[1][1]);
    assert_true(ey[0] > 3 * ey[1] && ey[1] < 0.01 * ymax);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(standing),
        cmocka_unit_test(lift),
        cmocka_unit_test(rigid_limit),
        cmocka_unit_test(step_halving),
        cmocka_unit_test(flange_curve),
        cmocka_unit_test(ends),
        cmocka_unit_test(train_rigid),
        cmocka_unit_test(train_uncoupled),
        cmocka_unit_test(train_halving),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
