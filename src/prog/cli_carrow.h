/* One car's columns of simulate's time history (the names and the values
 * of a sample), shared by the rigid-track run, the train, the seed coupling
 * and the contact coupling on a flexible track: one writer, one order. */
#ifndef CLI_CARROW_H
#define CLI_CARROW_H
#include "ld_vehicle.h"
#include <stddef.h>
#include <stdio.h>

enum {
    /* s, curvature, cant, w1, ws1_y..ws4_y, bogie1_ay, bogie2_ay, body1_ay, body2_ay, then per
     * wheelset k and wheel L/R Y, Q, YQ, dQQ: the head every mode writes */
    CLI_CAR_HEAD = 12 + 4 * 4 * 2,
    /* the head, H1..H4, body_y .. bogie2_roll, per wheel Tx, Ty, rail, delta, flags: the
     * rigid-track vehicle's (and the contact coupling's) columns */
    CLI_CAR_NCOL = CLI_CAR_HEAD + 4 + 6 + 4 * 4 * 2 + 1
};

typedef char cli_colname[48];

/* The head's CLI_CAR_HEAD names with prefix pre ("" for car 1, "car<k>_"
 * for the others), and its values from sample s. */
void cli_car_head_names(const char *pre, cli_colname *names);
void cli_car_head_row(const ld_vehicle_sample *s, double *row);
/* All CLI_CAR_NCOL columns (the head first). */
void cli_car_names(const char *pre, cli_colname *names);
void cli_car_row(const ld_vehicle_sample *s, double *row);

/* The header line of a train's table (one car: ncars 1): "t", every car's
 * columns (all CLI_CAR_NCOL if full, else the head; car<k>_ from car 2), the
 * connections conn<j>_Fx, _Fy, _Fz, then the nextra names of extra (may be
 * NULL).  *ncol receives the count.  LD_ENOMEM or 0. */
int cli_train_columns(FILE *f, size_t ncars, int full, const cli_colname *extra, size_t nextra,
                      size_t *ncol);

/* One stderr line when a safety flag of a wheel comes on (ld_vehicle.h):
 * results, not failures; the run goes on.  car: "" or "car <k>, "; was:
 * the flags of the previous sample, updated. */
void cli_car_report_flags(const ld_vehicle_sample *s, const char *car, unsigned was[4][2]);

#endif
