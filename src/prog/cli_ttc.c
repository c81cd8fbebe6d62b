/* simulate on a flexible structure with structure.coupling = contact: the
 * co-simulation of ld_tt_contact.h for one car or a train.  Columns: t,
 * every car's rigid-track columns (cli_carrow.h; car<k>_ from car 2, as a
 * train on rigid track), the connections conn<j>_Fx, _Fy, _Fz, every car's
 * body1_az, body2_az (car<k>_ from car 2), the probe (cli_flexout.h): the
 * seed mode's order for a train (cli_tt.c) with the full car columns;
 * --summary: the seeds' Table-1 maxima over every car.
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
 * or (0) until the last axle has left the structure (tail: the last axle
 * behind the leading one). */
static int span(const ld_params *p, double tail, double V, double L, double *s0, double *H,
                unsigned long *nsteps)
{
    double t_end = ld_params_num(p, "run.duration");
    *H = ld_params_num(p, "integrator.track_dt");
    *s0 = ld_params_num(p, "structure.start");
    if (t_end == 0) {
        if (*s0 >= L + tail)
            return ld_params_error(p, "structure.start",
                                   "%g m: the train starts beyond the structure (length %g m), so "
                                   "run.duration 0 (until the last axle leaves it) runs nothing",
                                   *s0, L);
        t_end = (L + tail - *s0) / V;
    }
    *nsteps = (unsigned long)ceil(t_end / *H - 1e-9);
    return LD_OK;
}

/* Per car: its axles, the floor's points above the bogies, the body rates
 * of the last step, the floor accelerations, the flags. */
typedef struct {
    double off[4], xb;
    size_t iz, ip;     /* body.z_dot, body.pitch_dot in its states */
    double zd, pd;     /* at the previous step */
    unsigned was[4][2];
} carout;

typedef struct {
    FILE *f;
    int summary;
    size_t ncars, ncol;
    double L;
    carout *car;
    ld_vehicle_sample *smp; /* per car */
    double *az;             /* 2 per car */
    size_t pnode;
    double px, probe[LD_TT_NPROBE];
    double *row;
    cli_flexsum sum;
} out;

static int columns(out *o)
{
    return cli_flex_columns(o->f, o->ncars, 1, &o->ncol);
}

/* The start state into x, n values (NULL: at rest, centred): the quasi-
 * static curving of the rigid-track model where the track under the
 * leading axle is curved or canted (a train: ld_train_steady, its states
 * carried into the co-simulation's layout, car k from ld_ttc_car_offset). */
static int start_state(const ld_params *p, const ld_vehicle *m, const ld_train *t,
                       const ld_ttc *c, double s0, double **x)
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
    if (!(*x = calloc(ld_ttc_nstate(c), sizeof **x)))
        return ld_error(LD_ENOMEM, "out of memory");
    if (!t)
        return ld_vehicle_steady(m, g.curvature, g.cant_angle, *x, NULL);
    double *xt = calloc(ld_train_nstate(t), sizeof *xt);
    int rc = xt ? ld_train_steady(t, g.curvature, g.cant_angle, xt, NULL)
                : ld_error(LD_ENOMEM, "out of memory");
    for (size_t k = 0; !rc && k < ld_train_ncars(t); k++)
        memcpy(*x + ld_ttc_car_offset(c, k), xt + ld_train_state_offset(t, k),
               ld_vehicle_nstate(ld_train_car(t, k)) * sizeof *xt);
    free(xt);
    return rc;
}

/* The floor's vertical accelerations above the bogies (+ up) of every car
 * from its body's bounce and pitch rates over the last exchange step h (a
 * backward difference; 0 at the start, where the train is at rest). */
static void floor_az(out *o, const ld_ttc *c, double h)
{
    const double *xs = ld_ttc_state(c);
    for (size_t k = 0; k < o->ncars; k++) {
        carout *q = &o->car[k];
        const double *x = xs + ld_ttc_car_offset(c, k);
        double zdd = h > 0 ? (x[q->iz] - q->zd) / h : 0, pdd = h > 0 ? (x[q->ip] - q->pd) / h : 0;
        o->az[2 * k] = zdd - pdd * q->xb;
        o->az[2 * k + 1] = zdd + pdd * q->xb;
        q->zd = x[q->iz];
        q->pd = x[q->ip];
    }
}

static int sample(out *o, ld_ttc *c, const ld_structure *s)
{
    size_t nc = o->ncars, n = 0;
    for (size_t k = 0; k < nc; k++) {
        int rc = ld_ttc_sample_car(c, k, &o->smp[k], NULL);
        if (rc)
            return rc;
        char who[32] = "";
        if (k)
            snprintf(who, sizeof who, "car %zu, ", k + 1);
        cli_car_report_flags(&o->smp[k], who, o->car[k].was);
    }
    ld_tt_probe_eval(s, o->pnode, o->px, ld_ttc_track_u(c), ld_ttc_track_a(c), o->probe);
    if (o->summary) {
        cli_flexsum_probe(&o->sum, o->probe);
        for (size_t k = 0; k < nc; k++)
            cli_flexsum_wheels(&o->sum, &o->smp[k], o->car[k].off, o->L);
        return cli_flexsum_floor(&o->sum, o->smp, o->az);
    }
    o->row[n++] = o->smp[0].t;
    for (size_t k = 0; k < nc; k++, n += CLI_CAR_NCOL)
        cli_car_row(&o->smp[k], o->row + n);
    const double *conn = ld_ttc_conn(c);
    for (size_t j = 0; j + 1 < nc; j++)
        for (int i = 0; i < 3; i++)
            o->row[n++] = conn[3 * j + (size_t)i];
    memcpy(o->row + n, o->az, 2 * nc * sizeof *o->az);
    n += 2 * nc;
    memcpy(o->row + n, o->probe, sizeof o->probe);
    n += LD_TT_NPROBE;
    ld_tsv_row(o->f, o->row, n);
    return LD_OK;
}

int cli_ttc_simulate(FILE *f, const ld_params *p, const ld_vehicle *m, const ld_train *t,
                     int summary, int stats)
{
    size_t nc = t ? ld_train_ncars(t) : 1;
    out o = {.f = f, .summary = summary, .ncars = nc};
    o.ncol = 1 + nc * CLI_CAR_NCOL + 3 * (nc - 1) + 2 * nc + LD_TT_NPROBE;
    ld_structure *s = ld_structure_from_params(p);
    ld_ttc *c = NULL;
    cli_flexsum_init(&o.sum, nc);
    o.sum.end_zone = ld_params_num(p, "structure.end_zone"); /* as the seed mode */
    o.car = calloc(nc, sizeof *o.car);
    o.smp = calloc(nc, sizeof *o.smp);
    o.az = calloc(2 * nc, sizeof *o.az);
    o.row = calloc(o.ncol, sizeof *o.row);
    double s0 = 0, H = 0;
    unsigned long nsteps = 0;
    int rc = !o.car || !o.smp || !o.az || !o.row ? ld_error(LD_ENOMEM, "out of memory")
             : s                                  ? LD_OK
                                                  : LD_EINPUT;
    const ld_vehicle *last = t ? ld_train_car(t, nc - 1) : m;
    double tail = t ? ld_train_tail(t) : ld_vehicle_axle_offset(m, 3);
    if (!rc) {
        o.L = ld_structure_length(s);
        rc = span(p, tail, ld_vehicle_speed(last), o.L, &s0, &H, &nsteps);
    }
    if (!rc)
        rc = ld_tt_probe_at(p, s, &o.pnode, &o.px);
    if (!rc && !(c = t ? ld_ttc_alloc_train(p, t, s) : ld_ttc_alloc(p, m, s)))
        rc = LD_EINPUT;
    if (rc)
        goto done;
    for (size_t k = 0; k < nc; k++) {
        const ld_vehicle *mk = t ? ld_train_car(t, k) : m;
        carout *q = &o.car[k];
        for (int a = 0; a < 4; a++)
            q->off[a] = ld_vehicle_axle_offset(mk, a);
        q->xb = 0.25 * (q->off[2] + q->off[3] - q->off[0] - q->off[1]);
        q->iz = ld_vehicle_state_index(mk, "body.z_dot");
        q->ip = ld_vehicle_state_index(mk, "body.pitch_dot");
    }
    double *x0 = NULL;
    clock_t c0 = clock();
    if ((rc = start_state(p, m, t, c, s0, &x0)) || (rc = ld_ttc_init(c, s0, x0, 1))) {
        free(x0);
        goto done;
    }
    free(x0);
    double rate = ld_params_num(p, "output.rate_hz"), t_end = (double)nsteps * H;
    unsigned long every = 1;
    if (rate > 0 && rate * H < 1)
        every = (unsigned long)lround(1 / (rate * H));
    char note[320];
    snprintf(note, sizeof note,
             "coupled train-track (structure.coupling contact): %zu car%s, %zu track unknowns, "
             "exchange step %g s, leading axle from x = %.4f m, probe at x = %.4f m; flange gap %.6g "
             "m", nc, nc > 1 ? "s" : "", ld_structure_ndof(s), H, s0, o.px,
             ld_vehicle_flange_gap(t ? ld_train_car(t, 0) : m));
    ld_tsv_comment(f, note);
    for (size_t k = 1; k < nc; k++) {
        snprintf(note, sizeof note, "car %zu: leading axle %.4f m behind car 1's", k + 1,
                 ld_train_car_offset(t, k));
        ld_tsv_comment(f, note);
    }
    if (!summary && (rc = columns(&o)))
        goto done;
    floor_az(&o, c, 0);
    rc = sample(&o, c, s);
    for (unsigned long k = 1; !rc && k <= nsteps; k++) {
        if ((rc = ld_ttc_step(c)))
            break;
        floor_az(&o, c, H);
        if (k % every == 0 || k == nsteps)
            rc = sample(&o, c, s);
    }
    double cpu = (double)(clock() - c0) / CLOCKS_PER_SEC;
    if (!rc && summary)
        rc = cli_flexsum_write(f, &o.sum, cli_flex_sample_dt(rate, H));
    if (!rc && stats)
        fprintf(stderr,
                "simulate: contact coupling, %zu car%s, %.3f s simulated in %.3f s CPU (%.2fx "
                "real time); %lu exchange steps of %g s, %lu vehicle RHS evaluations, %zu track "
                "unknowns\n",
                nc, nc > 1 ? "s" : "", t_end, cpu, t_end / cpu, nsteps, H, ld_ttc_nrhs(c),
                ld_structure_ndof(s));
done:
    cli_flexsum_free(&o.sum);
    free(o.car);
    free(o.smp);
    free(o.az);
    free(o.row);
    ld_ttc_free(c);
    ld_structure_free(s);
    return rc;
}
