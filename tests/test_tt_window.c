/* The moving track window (ld_tt_window.h, ld_structure.h "Moving
 * window"): the periodic numbering, the exactness of one shift, window
 * independence of a car's run on the sine against a long fixed structure
 * and a longer window, and the rigid limit over many shifts. */
#include "testutil.h"
#include "ld_error.h"
#include "ld_tt_contact.h"
#include "ld_tt_window.h"
#include "ld_vehicle.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static ld_params *params(const char *const *sets)
{
    ld_params *p = ld_params_alloc();
    assert_non_null(p);
    assert_int_equal(ld_params_load_default_vehicle(p), LD_OK);
    for (; sets && *sets; sets++)
        if (ld_params_set(p, *sets)) {
            print_error("%s: %s\n", *sets, ld_error_message());
            fail();
        }
    return p;
}

/* The numbering repeats with the period: every kept unknown takes the one
 * D further on, the same D throughout; the fresh ones are the last D. */
static void periodic_map(const char *type, size_t *D_out)
{
    const char *sets[] = {type, "structure.length=30", NULL};
    ld_params *p = params(sets);
    ld_structure *s = ld_structure_from_params(p);
    assert_non_null(s);
    size_t n = ld_structure_ndof(s), *from = malloc(n * sizeof *from), D;
    assert_non_null(from);
    assert_int_equal(ld_structure_window_map(s, from), LD_OK);
    size_t kept = 0;
    D = from[0];
    for (size_t i = 0; i < n; i++) {
        if (from[i] == (size_t)-1) {
            assert_true(i + D >= n); /* fresh: only beyond the old end */
            continue;
        }
        assert_int_equal(from[i], i + D);
        kept++;
    }
    printf("%s: %zu unknowns, period %g m shifts them by D = %zu, %zu kept, %zu fresh\n", type, n,
           ld_structure_period(s), D, kept, n - kept);
    assert_int_equal(kept, n - D);
    *D_out = D;
    free(from);
    ld_structure_free(s);
    ld_params_free(p);
}

static int no_load(void *ctx, double t, double *f)
{
    (void)ctx;
    (void)t;
    (void)f;
    return LD_OK;
}

/* One shift is a relabelling: the rails' displacement at every path position
 * the window keeps is the same before and after, the fresh period is at rest. */
static void shift_exact(const char *type)
{
    const char *sets[] = {type, "structure.length=30", NULL};
    ld_params *p = params(sets);
    ld_structure *s = ld_structure_from_params(p);
    assert_non_null(s);
    size_t n = ld_structure_ndof(s);
    double *u = calloc(n, sizeof *u), P = ld_structure_period(s), L = ld_structure_length(s);
    assert_non_null(u);
    /* a deflection with every kind of unknown in it: loads on both rails */
    for (int r = 0; r < 2; r++) {
        ld_structure_add_force(s, u, 13.3 + r, r, LD_DIR_VERTICAL, 1e5);
        ld_structure_add_force(s, u, 17.1 - r, r, LD_DIR_LATERAL, 4e4);
    }
    assert_int_equal(ld_structure_static(s, u), LD_OK);
    ld_so_system sys;
    ld_so_scheme sch = ld_so_wilson(1.4);
    ld_structure_system(s, no_load, NULL, &sys);
    ld_so *so = ld_so_alloc(&sys, &sch);
    assert_non_null(so);
    assert_int_equal(ld_so_init(so, 0, u, NULL), LD_OK);
    ld_ttw *w;
    assert_int_equal(ld_ttw_alloc(s, &w), LD_OK);
    ld_ttw_place(w, 50 + L / 2); /* origin near 50 m */
    double x0 = ld_structure_origin(s);
    assert_true(fabs(x0 - 50) <= P / 2 + 1e-9);
    /* the rails at structure x = L k / 199, path position x0 + x */
    double before[2][2][200], peak = 0;
    for (int r = 0; r < 2; r++)
        for (int d = 0; d < 2; d++)
            for (int k = 0; k < 200; k++) {
                before[r][d][k] = ld_structure_rail(s, ld_so_u(so), L * k / 199.0, r, d, 0);
                peak = fmax(peak, fabs(before[r][d][k]));
            }
    /* the car's centre half a period ahead of the window's: one shift */
    assert_int_equal(ld_ttw_follow(w, so, x0 + L / 2 + 0.49 * P), 0);
    assert_int_equal(ld_ttw_follow(w, so, x0 + L / 2 + 0.51 * P), 1);
    assert_abs(ld_structure_origin(s), x0 + P, 1e-9);
    /* the same path positions are now at structure x - P */
    double err = 0, fresh = 0;
    for (int r = 0; r < 2; r++)
        for (int d = 0; d < 2; d++)
            for (int k = 0; k < 200; k++) {
                double x = L * k / 199.0;
                if (x < P)
                    continue;
                double now = ld_structure_rail(s, ld_so_u(so), x - P, r, d, 0);
                err = fmax(err, fabs(now - before[r][d][k]));
            }
    for (int r = 0; r < 2; r++)
        for (int k = 0; k <= 20; k++)
            fresh = fmax(fresh, fabs(ld_structure_rail(s, ld_so_u(so), L - P + P * k / 20.0, r,
                                                       LD_DIR_VERTICAL, 0)));
    printf("%s: one shift by %g m: rails moved by %.3g of their peak %.3g m; fresh period %.3g m\n",
           type, P, err / peak, peak, fresh);
    assert_true(peak > 1e-4);
    assert_true(err <= 1e-12 * peak);
    /* the old end's values only reach into the fresh period's first element */
    assert_true(fresh <= 1e-3 * peak);
    ld_ttw_free(w);
    ld_so_free(so);
    free(u);
    ld_structure_free(s);
    ld_params_free(p);
}

static void numbering(void **state)
{
    (void)state;
    size_t Db, Ds;
    periodic_map("structure.type=ballasted", &Db);
    periodic_map("structure.type=slab", &Ds);
    /* ballasted: one bay, 2 elements of 2 rails x 6 unknowns and a sleeper (3);
     * slab: 8 fasteners x 2 elements of (12 + 8 slab unknowns), one joint (8) */
    assert_int_equal(Db, 2 * 12 + 3);
    assert_int_equal(Ds, 16 * 20 + 8);
    shift_exact("structure.type=ballasted");
    shift_exact("structure.type=slab");
}

/* ---- a car on the sine: window against fixed structures -------------------- */
enum { NS = 8192 };
typedef struct {
    size_t n, shifts;
    size_t shift_at[512], nshift; /* sample index just after each shift */
    double y[NS][4], Q[NS][4][2], z[NS][4][2];
} rec;

typedef struct {
    double y, Q, z, yr, Qr, zr; /* largest differences, and the second record's ranges */
} gap;

static double Q0_of(const rec *r)
{
    return r->Q[0][0][0];
}

static int rigid_put(const ld_vehicle_sample *smp, void *user)
{
    rec *r = user;
    size_t j = r->n++;
    assert_true(j < NS);
    for (int a = 0; a < 4; a++) {
        r->y[j][a] = smp->ws_y[a];
        for (int b = 0; b < 2; b++) {
            r->Q[j][a][b] = smp->Q[a][b];
            r->z[j][a][b] = 0;
        }
    }
    return 0;
}

/* The car (leading axle at s0, centred and at rest on the loaded track) over
 * nsteps exchange steps, every step recorded. */
static void drive(const char *const *sets, double len, int window, double s0, int nsteps, rec *out,
                  int like)
{
    char lkey[64];
    snprintf(lkey, sizeof lkey, "structure.length=%g", len);
    const char *all[40];
    size_t k = 0;
    all[k++] = lkey;
    for (; *sets; sets++)
        all[k++] = *sets;
    all[k] = NULL;
    ld_params *p = params(all);
    ld_vehicle *m = ld_vehicle_alloc(p, NULL);
    assert_non_null(m);
    ld_structure *s = ld_structure_from_params(p);
    assert_non_null(s);
    ld_ttc *c = ld_ttc_alloc(p, m, s);
    assert_non_null(c);
    assert_int_equal(ld_ttc_set_window(c, window), LD_OK);
    /* like for like with the rigid-track model (test_tt_contact.c's rigid
     * limit): the wheelsets' roll inertia 100 times smaller */
    if (like)
        ld_vflex_set_roll_inertia(ld_ttc_vehicle(c), ld_params_num(p, "wheelset.yaw_inertia") / 100);
    assert_int_equal(ld_ttc_init(c, s0, NULL, 1), LD_OK);
    out->n = out->nshift = 0;
    for (int i = 0; i <= nsteps; i++) {
        ld_vehicle_sample smp;
        ld_vflex_wheel w[4][2];
        assert_int_equal(ld_ttc_sample(c, &smp, w), LD_OK);
        size_t j = out->n++;
        assert_true(j < NS);
        for (int a = 0; a < 4; a++) {
            out->y[j][a] = smp.ws_y[a];
            for (int b = 0; b < 2; b++) {
                out->Q[j][a][b] = smp.Q[a][b];
                out->z[j][a][b] = w[a][b].head_z;
            }
        }
        if (i == nsteps)
            break;
        size_t before = ld_ttc_window_shifts(c);
        if (ld_ttc_step(c)) {
            print_error("%s\n", ld_error_message());
            fail();
        }
        if (ld_ttc_window_shifts(c) > before && out->nshift < 512)
            out->shift_at[out->nshift++] = out->n;
    }
    out->shifts = ld_ttc_window_shifts(c);
    if (like) {
        /* the rigid-track model over the same run into out[1] */
        rec *rg = out + 1;
        ld_vehicle_run_opts o = {.t_end = nsteps * ld_ttc_step_size(c) + 1e-9,
                                 .rate_hz = 1 / ld_ttc_step_size(c), .s0 = s0, .x0 = NULL};
        rg->n = rg->nshift = 0;
        assert_int_equal(ld_vehicle_run(m, &o, rigid_put, rg, NULL), LD_OK);
    }
    ld_ttc_free(c);
    ld_structure_free(s);
    ld_vehicle_free(m);
    ld_params_free(p);
}

static gap compare(const rec *a, const rec *b)
{
    gap g = {0};
    double Q0 = Q0_of(b);
    assert_int_equal(a->n, b->n);
    for (size_t j = 0; j < a->n; j++)
        for (int k = 0; k < 4; k++) {
            g.y = fmax(g.y, fabs(a->y[j][k] - b->y[j][k]));
            g.yr = fmax(g.yr, fabs(b->y[j][k]));
            for (int i = 0; i < 2; i++) {
                g.Q = fmax(g.Q, fabs(a->Q[j][k][i] - b->Q[j][k][i]));
                g.Qr = fmax(g.Qr, fabs(b->Q[j][k][i] - Q0));
                g.z = fmax(g.z, fabs(a->z[j][k][i] - b->z[j][k][i]));
                g.zr = fmax(g.zr, fabs(b->z[j][k][i]));
            }
        }
    return g;
}

static void report(const char *what, const gap *g, double Q0)
{
    printf("%s: ws lateral %.3g m (%.3g %% of %.3g m), wheel load %.3g N (%.3g %% of Q0 %.6g N, "
           "%.3g %% of its swing %.4g N)", what, g->y, 100 * g->y / g->yr, g->yr, g->Q,
           100 * g->Q / Q0, Q0, 100 * g->Q / g->Qr, g->Qr);
    if (g->zr > 0)
        printf(", rail under the wheels %.3g m (%.3g %% of %.4g m)", g->z, 100 * g->z / g->zr, g->zr);
    printf("\n");
}

/* The change of a record over each step, at the steps with a shift and at
 * the others: the largest |dQ| and |dz| (rail under the wheels) of each. */
static void step_changes(const rec *r, double dq[2], double dz[2])
{
    dq[0] = dq[1] = dz[0] = dz[1] = 0;
    size_t si = 0;
    for (size_t j = 1; j < r->n; j++) {
        int at = si < r->nshift && r->shift_at[si] == j;
        if (at)
            si++;
        for (int k = 0; k < 4; k++)
            for (int i = 0; i < 2; i++) {
                dq[at] = fmax(dq[at], fabs(r->Q[j][k][i] - r->Q[j - 1][k][i]));
                dz[at] = fmax(dz[at], fabs(r->z[j][k][i] - r->z[j - 1][k][i]));
            }
    }
}

/* 200 km/h onto a 5 Hz lateral sine (11.1 m, 6 mm peak to peak) ramped in
 * over 2 m ahead of the car: 0.5 s, 27.8 m, 46 shifts of a 48 m window. */
#define RUN "structure.type=ballasted", "run.speed_kmh=200", "irregularity.type=sine", \
    "irregularity.frequency_hz=5", "irregularity.amplitude_pp=0.006", \
    "irregularity.start=40.5", "irregularity.ramp_length=2"

static void independence(void **state)
{
    (void)state;
    static const char *const sets[] = {RUN, NULL};
    static rec fixed, win, wide;
    int nsteps = 5000;
    drive(sets, 48, 1, 40, nsteps, &win, 0);
    drive(sets, 72, 1, 40, nsteps, &wide, 0);
    drive(sets, 96, 0, 40, nsteps, &fixed, 0);
    double Q0 = Q0_of(&fixed);
    gap gf = compare(&win, &fixed), gw = compare(&win, &wide), gl = compare(&wide, &fixed);
    printf("window 48 m: %zu shifts; 72 m: %zu\n", win.shifts, wide.shifts);
    report("48 m window vs 96 m fixed", &gf, Q0);
    report("48 m window vs 72 m window", &gw, Q0);
    report("72 m window vs 96 m fixed", &gl, Q0);
    assert_true(win.shifts >= 45 && wide.shifts >= 45 && fixed.shifts == 0);
    /* the run does something: the wheelsets move by mm, the loads by kN */
    assert_true(gf.yr > 1e-3 && gf.Qr > 1e3 && gf.zr > 5e-4);
    /* bounds: the measured differences (printed above; 48 m against 96 m
     * fixed: 1e-10 of the lateral motion, 4e-7 of Q0, 4e-8 of the rail's
     * deflection) with a margin of 2.5 to 10 */
    assert_true(gf.y <= 1e-9 * gf.yr);
    assert_true(gf.Q <= 1e-6 * Q0);
    assert_true(gf.z <= 1e-7 * gf.zr);
    assert_true(gw.y <= 1e-9 * gw.yr && gw.Q <= 1e-6 * Q0 && gw.z <= 1e-7 * gw.zr);
    /* and the longer window is closer to the fixed structure */
    assert_true(gl.Q < gf.Q && gl.z < gf.z);
    /* across a shift: the step's change no larger than at the steps between */
    double dq[2], dz[2];
    step_changes(&win, dq, dz);
    printf("step changes of the 48 m window's run: wheel load %.4g N at shifts, %.4g N between; "
           "rail under the wheels %.4g m at shifts, %.4g m between\n", dq[1], dq[0], dz[1], dz[0]);
    assert_true(dq[1] <= dq[0] && dz[1] <= dz[0]);
}

/* The same on the slab track: a shift moves a whole slab (4.8 m). */
static void independence_slab(void **state)
{
    (void)state;
    static const char *const sets[] = {RUN, "structure.type=slab", NULL};
    static rec fixed, win;
    drive(sets, 48, 1, 40, 5000, &win, 0);
    drive(sets, 96, 0, 40, 5000, &fixed, 0);
    gap g = compare(&win, &fixed);
    printf("slab, window 48 m: %zu shifts; ", win.shifts);
    report("48 m window vs 96 m fixed", &g, Q0_of(&fixed));
    assert_true(win.shifts >= 5);
    assert_true(g.yr > 1e-3 && g.Qr > 1e3 && g.zr > 3e-4);
    /* measured: 5e-11 of the lateral motion, 1.0e-6 of Q0, 1.3e-7 of the
     * rail's deflection (the slab's window ends reach further); margin 3 */
    assert_true(g.y <= 1e-9 * g.yr && g.Q <= 3e-6 * Q0_of(&fixed) && g.z <= 4e-7 * g.zr);
}

/* The rigid limit over many shifts: the structure 1e4 times stiffer
 * (test_tt_contact.c's keys) carries the car as the rigid-track model does,
 * like for like (primary.cz = 0 in both, the contact mode's roll inertia
 * 100 times smaller), 0.5 s at 100 km/h onto the 5 Hz sine (test_tt_contact's
 * run) in a 36 m window, 23 shifts.  Longer like-for-like runs are not a
 * check: without the primary dampers the contact mode's wheel loads on the
 * stiffened track carry an oscillation that grows (the difference from the
 * rigid model: 70 N at 0.5 s, 1.3 kN at 0.8 s; the same, to all digits
 * printed, on a 96 m fixed structure, so not the window's). */
static void rigid_limit(void **state)
{
    (void)state;
    static const char *const sets[] = {
        "structure.type=ballasted", "run.speed_kmh=100", "irregularity.type=sine",
        "irregularity.frequency_hz=5", "irregularity.amplitude_pp=0.006",
        "irregularity.start=40.5", "irregularity.ramp_length=2", "track.rail_ky=4e9",
        "integrator.rtol=1e-8", "integrator.atol=1e-11", "structure.rail_Iv=3.217e-1",
        "structure.rail_Il=5.24e-2", "structure.rail_J=2.47e-2", "structure.pad_kv=6.5e11",
        "structure.pad_kl=1.5e11", "structure.pad_kx=2e11", "structure.pad_kt=1e9",
        "structure.ballast_kv=4.953e11", "structure.ballast_kl=5e11", "primary.cz=0", NULL};
    static rec two[2];
    drive(sets, 36, 1, 40, 5000, two, 1);
    double Q0 = two[1].Q[0][3][0];
    gap g = compare(&two[0], &two[1]);
    printf("rigid limit, 36 m window, %zu shifts: ", two[0].shifts);
    report("against the rigid-track model", &g, Q0);
    assert_true(two[0].shifts >= 20);
    assert_true(g.yr > 2e-4 && g.Qr > 300);
    assert_true(g.Q <= 0.005 * Q0);
    assert_true(g.y <= 0.01 * g.yr);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(numbering),
        cmocka_unit_test(independence),
        cmocka_unit_test(independence_slab),
        cmocka_unit_test(rigid_limit),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
