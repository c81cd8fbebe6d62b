/* One car's history columns (cli_carrow.h). */
#include "cli_carrow.h"

#include "ld_error.h"
#include "ld_tsv.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The per-wheel quantities: the first four are the original interface (in
 * the head), the others (issue #11) follow H1..H4 and the bodies. */
enum { NWQ = 8 };
static const char *const wq[NWQ] = {"Y", "Q", "YQ", "dQQ", "Tx", "Ty", "rail", "delta"};

/* Per wheelset k and wheel L/R the quantities j0 .. j0 + 3. */
static size_t wheel_names(const char *pre, int j0, cli_colname *names)
{
    size_t n = 0;
    for (int k = 0; k < 4; k++)
        for (int j = j0; j < j0 + 4; j++)
            for (int w = 0; w < 2; w++)
                snprintf(names[n++], sizeof *names, "%s%s%d%c", pre, wq[j], k + 1, w ? 'R' : 'L');
    return n;
}

static size_t wheel_row(const ld_vehicle_sample *s, int j0, double *row)
{
    size_t n = 0;
    for (int k = 0; k < 4; k++) {
        const double *v[NWQ] = {s->Y[k],  s->Q[k],  s->YQ[k],     s->dQQ[k],
                                s->Fx[k], s->Fs[k], s->rail_u[k], s->delta[k]};
        for (int j = j0; j < j0 + 4; j++)
            for (int w = 0; w < 2; w++)
                row[n++] = v[j][w];
    }
    return n;
}

void cli_car_head_names(const char *pre, cli_colname *names)
{
    static const char *const head[12] = {"s",         "curvature", "cant",     "w1",
                                         "ws1_y",     "ws2_y",     "ws3_y",    "ws4_y",
                                         "bogie1_ay", "bogie2_ay", "body1_ay", "body2_ay"};
    size_t n = 0;
    for (; n < 12; n++)
        snprintf(names[n], sizeof *names, "%s%s", pre, head[n]);
    wheel_names(pre, 0, names + n);
}

void cli_car_head_row(const ld_vehicle_sample *s, double *row)
{
    size_t n = 0;
    const double head[4] = {s->s, s->curvature, s->cant, s->w1};
    for (int i = 0; i < 4; i++)
        row[n++] = head[i];
    for (int k = 0; k < 4; k++)
        row[n++] = s->ws_y[k];
    for (int j = 0; j < 2; j++)
        row[n++] = s->bogie_ay[j];
    for (int j = 0; j < 2; j++)
        row[n++] = s->body_ay[j];
    wheel_row(s, 0, row + n);
}

void cli_car_names(const char *pre, cli_colname *names)
{
    static const char *const rel[6] = {"body_y",   "body_roll",  "bogie1_y", "bogie1_roll",
                                       "bogie2_y", "bogie2_roll"};
    cli_car_head_names(pre, names);
    size_t n = CLI_CAR_HEAD;
    for (int k = 0; k < 4; k++)
        snprintf(names[n++], sizeof *names, "%sH%d", pre, k + 1);
    for (int i = 0; i < 6; i++)
        snprintf(names[n++], sizeof *names, "%s%s", pre, rel[i]);
    n += wheel_names(pre, 4, names + n);
    snprintf(names[n], sizeof *names, "%sflags", pre);
}

void cli_car_row(const ld_vehicle_sample *s, double *row)
{
    cli_car_head_row(s, row);
    size_t n = CLI_CAR_HEAD;
    for (int k = 0; k < 4; k++)
        row[n++] = s->H[k];
    for (int b = 0; b < 3; b++) {
        row[n++] = s->rel_y[b];
        row[n++] = s->rel_roll[b];
    }
    n += wheel_row(s, 4, row + n);
    unsigned all = 0;
    for (int k = 0; k < 4; k++)
        all |= s->flags[k][0] | s->flags[k][1];
    row[n] = all;
}

void cli_car_report_flags(const ld_vehicle_sample *s, const char *car, unsigned was[4][2])
{
    static const char *const why[3] = {"wheel lifted (Q = 0)", "Y/Q above Nadal's limit",
                                       "track-shifting force H above Prud'homme's 10 + P/3 kN"};
    for (int k = 0; k < 4; k++)
        for (int w = 0; w < 2; w++) {
            unsigned on = s->flags[k][w] & ~was[k][w];
            for (int b = 0; b < 3; b++)
                if (on & (1u << b))
                    fprintf(stderr,
                            "simulate: flag at t = %.4f s, s = %.3f m, %swheel %d%c: %s (Y/Q %.3g, "
                            "Q %.0f N, H %.0f N, contact angle %.1f deg)\n",
                            s->t, s->s, car, k + 1, w ? 'R' : 'L', why[b], s->YQ[k][w], s->Q[k][w],
                            s->H[k], s->delta[k][w] * 180 / M_PI);
            was[k][w] = s->flags[k][w];
        }
}

int cli_train_columns(FILE *f, size_t ncars, int full, const cli_colname *extra, size_t nextra,
                      size_t *ncol)
{
    size_t per = full ? CLI_CAR_NCOL : CLI_CAR_HEAD, n = 1 + ncars * per + 3 * (ncars - 1) + nextra;
    cli_colname *names = calloc(n, sizeof *names);
    const char **cols = calloc(n, sizeof *cols);
    if (!names || !cols) {
        free(names);
        free(cols);
        return ld_error(LD_ENOMEM, "out of memory");
    }
    size_t c = 0;
    snprintf(names[c++], sizeof *names, "t");
    for (size_t k = 0; k < ncars; k++, c += per) {
        char pre[24];
        snprintf(pre, sizeof pre, k ? "car%zu_" : "", k + 1);
        if (full)
            cli_car_names(pre, names + c);
        else
            cli_car_head_names(pre, names + c);
    }
    for (size_t j = 0; j + 1 < ncars; j++)
        for (int i = 0; i < 3; i++)
            snprintf(names[c++], sizeof *names, "conn%zu_F%c", j + 1, "xyz"[i]);
    if (nextra)
        memcpy(names + c, extra, nextra * sizeof *names);
    for (size_t i = 0; i < n; i++)
        cols[i] = names[i];
    ld_tsv_columns(f, cols, n);
    free(names);
    free(cols);
    *ncol = n;
    return LD_OK;
}
