/* simulate on a flexible structure with structure.coupling = contact: the
 * co-simulation of ld_tt_contact.h for one car.  Columns: t, the car's
 * rigid-track columns (cli_carrow.h), body1_az, body2_az, the probe
 * (cli_flexout.h); --summary: the seeds' Table-1 maxima.
 *
 * Start: the leading axle at x = structure.start along the structure, which
 * is also the path position s of the track's geometry and irregularities
 * (default -3 m: on the rigid ground before the structure, the clean start
 * of ld_tt_contact.h), the track statically deflected under the car.  On
 * straight track the car starts at rest and centred (as on rigid track);
 * where the track under the leading axle is curved or canted, in the
 * rigid-track model's quasi-static equilibrium at that curvature and cant
 * (ld_vehicle_steady): a start in a circular curve is then steady curving,
 * not the transient of a centred car.  Wheels beyond
 * the structure's ends run on ld_ttc's rigid ground. */
#include "cli_ttc.h"
#include "cli_carrow.h"
#include "cli_flexout.h"
#include "ld_error.h"
#include "ld_structure.h"
#include "ld_track.h"
#include "ld_tsv.h"
#include "ld_tt.h"
#include "ld_tt_contact.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* The start s0, the step H and the number of steps of the run: run.duration,
 * or (0) until the last axle has left the structure. */
static int span(const ld_params *p, const ld_vehicle *m, double L, double *s0, double *H,
                unsigned long *nsteps)
{
    double tail = ld_vehicle_axle_offset(m, 3), V = ld_vehicle_speed(m);
    double t_end = ld_params_num(p, "run.duration");
    *H = ld_params_num(p, "integrator.track_dt");
    *s0 = ld_params_num(p, "structure.start");
    if (t_end == 0) {
        if (*s0 >= L + tail)
            return ld_params_error(p, "structure.start",
                                   "%g m: the car starts beyond the structure (length %g m), so "
                                   "run.duration 0 (until the last axle leaves it) runs nothing",
                                   *s0, L);
        t_end = (L + tail - *s0) / V;
    }
    *nsteps = (unsigned long)ceil(t_end / *H - 1e-9);
    return LD_OK;
}

typedef struct {
    FILE *f;
    int summary;
    double L, off[4], xb;
    size_t iz, ip; /* body.z_dot, body.pitch_dot */
    double zd, pd; /* at the previous step */
    double az[2];
    size_t pnode;
    double px, probe[LD_TT_NPROBE];
    double row[1 + CLI_CAR_NCOL + 2 + LD_TT_NPROBE];
    unsigned was[4][2];
    cli_flexsum sum;
} out;

static int columns(out *o)
{
    enum { N = 1 + CLI_CAR_NCOL + 2 + LD_TT_NPROBE };
    cli_colname names[N];
    const char *cols[N];
    snprintf(names[0], sizeof *names, "t");
    cli_car_names("", names + 1);
    cli_flex_az_names(0, names + 1 + CLI_CAR_NCOL);
    cli_flex_probe_names(names + 3 + CLI_CAR_NCOL);
    for (size_t i = 0; i < N; i++)
        cols[i] = names[i];
    ld_tsv_columns(o->f, cols, N);
    return LD_OK;
}

/* The start state into x, n values (NULL: at rest, centred). */
static int start_state(const ld_params *p, const ld_vehicle *m, double s0, size_t n, double **x)
{
    *x = NULL;
    ld_track *tr = ld_track_from_params(p);
    if (!tr)
        return LD_EINPUT;
    ld_track_point g;
    ld_track_eval(tr, s0, &g);
    ld_track_free(tr);
    if (g.curvature == 0 && g.cant_angle == 0)
        return LD_OK;
    if (!(*x = calloc(n, sizeof **x)))
        return ld_error(LD_ENOMEM, "out of memory");
    return ld_vehicle_steady(m, g.curvature, g.cant_angle, *x, NULL);
}

/* The floor's vertical accelerations above the bogies (+ up) from the body's
 * bounce and pitch rates over the last exchange step h (a backward
 * difference; 0 at the start, where the car is at rest). */
static void floor_az(out *o, const double *x, double h)
{
    double zdd = h > 0 ? (x[o->iz] - o->zd) / h : 0, pdd = h > 0 ? (x[o->ip] - o->pd) / h : 0;
    o->az[0] = zdd - pdd * o->xb;
    o->az[1] = zdd + pdd * o->xb;
    o->zd = x[o->iz];
    o->pd = x[o->ip];
}

static int sample(out *o, ld_ttc *c, const ld_structure *s)
{
    ld_vehicle_sample smp;
    int rc = ld_ttc_sample(c, &smp, NULL);
    if (rc)
        return rc;
    ld_tt_probe_eval(s, o->pnode, o->px, ld_ttc_track_u(c), ld_ttc_track_a(c), o->probe);
    cli_car_report_flags(&smp, "", o->was);
    if (o->summary) {
        cli_flexsum_probe(&o->sum, o->probe);
        cli_flexsum_wheels(&o->sum, &smp, o->off, o->L);
        return cli_flexsum_floor(&o->sum, &smp, o->az);
    }
    o->row[0] = smp.t;
    cli_car_row(&smp, o->row + 1);
    memcpy(o->row + 1 + CLI_CAR_NCOL, o->az, sizeof o->az);
    memcpy(o->row + 3 + CLI_CAR_NCOL, o->probe, sizeof o->probe);
    ld_tsv_row(o->f, o->row, sizeof o->row / sizeof *o->row);
    return LD_OK;
}

int cli_ttc_simulate(FILE *f, const ld_params *p, const ld_vehicle *m, int summary, int stats)
{
    out o = {.f = f, .summary = summary};
    ld_structure *s = ld_structure_from_params(p);
    ld_ttc *c = NULL;
    cli_flexsum_init(&o.sum, 1);
    o.sum.end_zone = ld_params_num(p, "structure.end_zone"); /* as the seed mode */
    double s0 = 0, H = 0;
    unsigned long nsteps = 0;
    int rc = s ? LD_OK : LD_EINPUT;
    if (!rc) {
        o.L = ld_structure_length(s);
        rc = span(p, m, o.L, &s0, &H, &nsteps);
    }
    if (!rc)
        rc = ld_tt_probe_at(p, s, &o.pnode, &o.px);
    if (!rc && !(c = ld_ttc_alloc(p, m, s)))
        rc = LD_EINPUT;
    if (rc)
        goto done;
    for (int a = 0; a < 4; a++)
        o.off[a] = ld_vehicle_axle_offset(m, a);
    o.xb = 0.25 * (o.off[2] + o.off[3] - o.off[0] - o.off[1]);
    o.iz = ld_vehicle_state_index(m, "body.z_dot");
    o.ip = ld_vehicle_state_index(m, "body.pitch_dot");
    double *x0 = NULL;
    clock_t c0 = clock();
    if ((rc = start_state(p, m, s0, ld_ttc_nstate(c), &x0)) || (rc = ld_ttc_init(c, s0, x0, 1))) {
        free(x0);
        goto done;
    }
    free(x0);
    double rate = ld_params_num(p, "output.rate_hz"), t_end = (double)nsteps * H;
    unsigned long every = 1;
    if (rate > 0 && rate * H < 1)
        every = (unsigned long)lround(1 / (rate * H));
    char note[240];
    snprintf(note, sizeof note,
             "coupled train-track (structure.coupling contact): 1 car, %zu track unknowns, exchange "
             "step %g s, leading axle from x = %.4f m, probe at x = %.4f m; flange gap %.6g m",
             ld_structure_ndof(s), H, s0, o.px, ld_vehicle_flange_gap(m));
    ld_tsv_comment(f, note);
    if (!summary)
        columns(&o);
    floor_az(&o, ld_ttc_state(c), 0);
    rc = sample(&o, c, s);
    for (unsigned long k = 1; !rc && k <= nsteps; k++) {
        if ((rc = ld_ttc_step(c)))
            break;
        floor_az(&o, ld_ttc_state(c), H);
        if (k % every == 0 || k == nsteps)
            rc = sample(&o, c, s);
    }
    double cpu = (double)(clock() - c0) / CLOCKS_PER_SEC;
    if (!rc && summary)
        rc = cli_flexsum_write(f, &o.sum, cli_flex_sample_dt(rate, H));
    if (!rc && stats)
        fprintf(stderr,
                "simulate: contact coupling, 1 car, %.3f s simulated in %.3f s CPU (%.2fx real "
                "time); %lu exchange steps of %g s, %lu vehicle RHS evaluations, %zu track "
                "unknowns\n",
                t_end, cpu, t_end / cpu, nsteps, H, ld_ttc_nrhs(c), ld_structure_ndof(s));
done:
    cli_flexsum_free(&o.sum);
    ld_ttc_free(c);
    ld_structure_free(s);
    return rc;
}
