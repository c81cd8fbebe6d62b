/* simulate's outputs on a flexible structure (cli_flexout.h). */
#include "cli_flexout.h"
#include "ld_comfort.h"
#include "ld_error.h"
#include "ld_psd.h"
#include "ld_tsv.h"
#include "ld_tt.h"

#include <math.h>
#include <stdlib.h>

static const char *const sum_names[CLI_FLEXSUM_N] = {
    "lat_rail_disp_mm", "vert_rail_disp_mm", "lat_slp_disp_mm", "vert_slp_disp_mm",
    "lat_wr_force_kN",  "vert_wr_force_kN",  "derail_factor",   "load_reduction",
    "lat_body_acc",     "vert_body_acc",     "sperling_lat",    "sperling_vert"};

void cli_flex_probe_names(cli_colname *names)
{
    for (size_t i = 0; i < LD_TT_NPROBE; i++)
        snprintf(names[i], sizeof *names, "%s", ld_tt_probe_names()[i]);
}

void cli_flex_car_prefix(size_t car, char *pre, size_t n)
{
    snprintf(pre, n, car ? "car%zu_" : "", car + 1);
}

void cli_flex_az_names(size_t car, cli_colname *names)
{
    char pre[24];
    cli_flex_car_prefix(car, pre, sizeof pre);
    for (int j = 0; j < 2; j++)
        snprintf(names[j], sizeof *names, "%sbody%d_az", pre, j + 1);
}

int cli_flex_columns(FILE *f, size_t ncars, int full, size_t *ncol)
{
    size_t n = 2 * ncars + LD_TT_NPROBE;
    cli_colname *tail = calloc(n, sizeof *tail);
    if (!tail)
        return ld_error(LD_ENOMEM, "out of memory");
    for (size_t k = 0; k < ncars; k++)
        cli_flex_az_names(k, tail + 2 * k);
    cli_flex_probe_names(tail + 2 * ncars);
    int rc = cli_train_columns(f, ncars, full, (const cli_colname *)tail, n, ncol);
    free(tail);
    return rc;
}

double cli_flex_sample_dt(double rate_hz, double dt)
{
    if (rate_hz <= 0 || rate_hz * dt >= 1)
        return dt;
    return dt * (double)lround(1 / (rate_hz * dt));
}

void cli_flexsum_init(cli_flexsum *s, size_t ncars)
{
    *s = (cli_flexsum){.ncars = ncars};
}

void cli_flexsum_free(cli_flexsum *s)
{
    free(s->acc);
    s->acc = NULL;
}

static void upd(double *m, double v)
{
    if (fabs(v) > *m)
        *m = fabs(v);
}

void cli_flexsum_probe(cli_flexsum *s, const double *p)
{
    for (int i = 0; i < 2; i++) {
        upd(&s->max[0], 1e3 * p[0 + i]);
        upd(&s->max[1], 1e3 * p[2 + i]);
        upd(&s->max[2], 1e3 * p[8 + i]);
        upd(&s->max[3], 1e3 * p[10 + i]);
    }
}

void cli_flexsum_wheels(cli_flexsum *s, const ld_vehicle_sample *c, const double off[4], double L)
{
    for (int a = 0; a < 4; a++) {
        double x = c->s - off[a];
        if (x < s->end_zone || x > L - s->end_zone)
            continue; /* on the ground beyond the structure, or crossing an end */
        for (int w = 0; w < 2; w++) {
            upd(&s->max[4], 1e-3 * c->Y[a][w]);
            upd(&s->max[5], 1e-3 * c->Q[a][w]);
            upd(&s->max[6], c->YQ[a][w]);
            upd(&s->max[7], c->dQQ[a][w] > 0 ? c->dQQ[a][w] : 0);
        }
    }
}

int cli_flexsum_floor(cli_flexsum *s, const ld_vehicle_sample *car, const double *az)
{
    size_t nc = s->ncars;
    for (size_t k = 0; k < nc; k++)
        for (int j = 0; j < 2; j++) {
            upd(&s->max[8], car[k].body_ay[j]);
            upd(&s->max[9], az[2 * k + (size_t)j]);
        }
    if (s->nsmp == s->cap) {
        size_t cap = s->cap ? 2 * s->cap : 4096;
        double *a = realloc(s->acc, cap * 4 * nc * sizeof *a);
        if (!a)
            return ld_error(LD_ENOMEM, "out of memory");
        s->acc = a;
        s->cap = cap;
    }
    double *a = s->acc + s->nsmp * 4 * nc;
    for (size_t k = 0; k < nc; k++) {
        a[4 * k + 0] = car[k].body_ay[0];
        a[4 * k + 1] = car[k].body_ay[1];
        a[4 * k + 2] = az[2 * k];
        a[4 * k + 3] = az[2 * k + 1];
    }
    s->nsmp++;
    return LD_OK;
}

/* Sperling Wz of each car's floor records (Welch PSD, 2 s Hann segments). */
static int sperling(cli_flexsum *s, double dt)
{
    size_t nc = s->ncars, n = s->nsmp, nseg = 1;
    while (nseg * 2 <= (size_t)lround(2 / dt))
        nseg *= 2;
    if (n < nseg)
        return LD_OK; /* too short: left at 0 */
    ld_psd *p = ld_psd_alloc(nseg, LD_WINDOW_HANN);
    double *x = malloc(n * sizeof *x), *g = p ? malloc(ld_psd_nfreq(p) * sizeof *g) : NULL;
    int rc = (!p || !x || !g) ? ld_error(LD_ENOMEM, "out of memory") : LD_OK;
    for (size_t k = 0; k < nc && !rc; k++)
        for (size_t j = 0; j < 4 && !rc; j++) {
            for (size_t i = 0; i < n; i++)
                x[i] = s->acc[i * 4 * nc + 4 * k + j];
            rc = ld_psd_welch(p, x, n, dt, 0.5, g, NULL);
            if (!rc) {
                double wz = ld_sperling_wz(g, ld_psd_nfreq(p), 1 / ((double)nseg * dt), 0.5 / dt,
                                           j < 2, NULL);
                upd(&s->max[j < 2 ? 10 : 11], wz);
            }
        }
    ld_psd_free(p);
    free(x);
    free(g);
    return rc;
}

int cli_flexsum_write(FILE *f, cli_flexsum *s, double dt)
{
    int rc = sperling(s, dt);
    if (!rc) {
        ld_tsv_columns(f, sum_names, CLI_FLEXSUM_N);
        ld_tsv_row(f, s->max, CLI_FLEXSUM_N);
    }
    return rc;
}
