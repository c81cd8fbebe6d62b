/* simulate on a flexible structure: the coupled train-track system's
 * history in the train table's columns plus the vertical body
 * accelerations and the probe, or the maxima (--summary) in the form of
 * the seeds' Table 1. */
#include "cli_tt.h"
#include "cli_flexout.h"
#include "ld_error.h"
#include "ld_tsv.h"
#include "ld_tt.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    FILE *f;
    const ld_tt *tt;
    double *row;
    size_t ncol, ncars;
    double axle[4 * 64]; /* axle offsets behind each car's leading axle (<= 64 cars) */
    int summary;
    cli_flexsum sum;
} run;

static int columns(run *r)
{
    return cli_flex_columns(r->f, r->ncars, 0, &r->ncol);
}

static int on_sample(const ld_tt_sample *s, void *user)
{
    run *r = user;
    if (r->summary) {
        cli_flexsum_probe(&r->sum, s->probe);
        double L = ld_structure_length(ld_tt_structure(r->tt));
        for (size_t k = 0; k < s->ncars; k++)
            cli_flexsum_wheels(&r->sum, &s->car[k], r->axle + 4 * k, L);
        int rc = cli_flexsum_floor(&r->sum, s->car, s->body_az);
        return rc ? -rc : 0;
    }
    size_t n = 0;
    double *row = r->row;
    row[n++] = s->t;
    for (size_t k = 0; k < s->ncars; k++, n += CLI_CAR_HEAD)
        cli_car_head_row(&s->car[k], row + n);
    for (size_t j = 0; j + 1 < s->ncars; j++)
        for (int i = 0; i < 3; i++)
            row[n++] = s->conn[3 * j + (size_t)i];
    for (size_t k = 0; k < 2 * s->ncars; k++)
        row[n++] = s->body_az[k];
    for (size_t i = 0; i < LD_TT_NPROBE; i++)
        row[n++] = s->probe[i];
    ld_tsv_row(r->f, row, n);
    return 0;
}

int cli_tt_simulate(FILE *f, const ld_params *p, int summary, int stats)
{
    ld_tt *tt = ld_tt_from_params(p);
    if (!tt)
        return LD_EINPUT;
    const ld_train *t = ld_tt_train(tt);
    run r = {.f = f, .tt = tt, .ncars = ld_train_ncars(t), .summary = summary};
    cli_flexsum_init(&r.sum, r.ncars);
    r.sum.end_zone = ld_tt_end_zone(tt);
    int rc = LD_OK;
    if (r.ncars > 64) {
        rc = ld_error(LD_EINPUT, "train.cars: at most 64 cars on a flexible structure");
        goto done;
    }
    for (size_t k = 0; k < r.ncars; k++)
        for (int a = 0; a < 4; a++)
            r.axle[4 * k + (size_t)a] = ld_vehicle_axle_offset(ld_train_car(t, k), a);
    ld_tt_run_opts o = {.rate_hz = ld_params_num(p, "output.rate_hz"), .s0 = 0};
    o.t_end = ld_params_num(p, "run.duration");
    if (o.t_end == 0)
        o.t_end = (ld_structure_length(ld_tt_structure(tt)) + ld_train_tail(t)) / ld_tt_speed(tt);
    char note[200];
    snprintf(note, sizeof note,
             "coupled train-track (structure.coupling seed): %zu cars, %zu unknowns, step %g s, "
             "probe at x = %.4f m",
             r.ncars, ld_tt_nunknowns(tt), ld_tt_dt(tt), ld_tt_probe_x(tt));
    ld_tsv_comment(f, note);
    if (!summary) {
        if ((rc = columns(&r)))
            goto done;
        if (!(r.row = malloc(r.ncol * sizeof *r.row))) {
            rc = ld_error(LD_ENOMEM, "out of memory");
            goto done;
        }
    }
    ld_tt_stats st;
    rc = ld_tt_run(tt, &o, on_sample, &r, &st);
    if (!rc && summary)
        rc = cli_flexsum_write(f, &r.sum, cli_flex_sample_dt(o.rate_hz, ld_tt_dt(tt)));
    if (!rc && stats)
        fprintf(stderr,
                "simulate: coupled, %zu cars, %.3f s simulated in %.3f s CPU; %lu steps of %g s, "
                "%zu unknowns\n",
                r.ncars, o.t_end, st.cpu_s, st.steps, ld_tt_dt(tt), st.n);
done:
    free(r.row);
    cli_flexsum_free(&r.sum);
    ld_tt_free(tt);
    return rc;
}
