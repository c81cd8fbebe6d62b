/* What simulate writes on a flexible structure in every coupling mode
 * (structure.coupling seed, cli_tt.c; contact, cli_ttc.c): the probe
 * columns, each car's vertical floor accelerations, and the --summary
 * table, the maxima in the form of the seeds' Table 1 with Sperling's Wz of
 * the floor records. */
#ifndef CLI_FLEXOUT_H
#define CLI_FLEXOUT_H
#include "cli_carrow.h"
#include "ld_vehicle.h"
#include <stddef.h>
#include <stdio.h>

/* The probe's column names (ld_tt_probe_names(), LD_TT_NPROBE of them). */
void cli_flex_probe_names(cli_colname *names);
/* Car k's body1_az, body2_az names (car 1 without prefix, as the head). */
void cli_flex_az_names(size_t car, cli_colname *names);
/* The prefix of car k's columns: "" for car 1, "car<k+1>_" for the others. */
void cli_flex_car_prefix(size_t car, char *pre, size_t n);
/* What a flexible-track history writes after the cars and connections:
 * every car's body<j>_az, then the probe columns; returns the header line's
 * column count (as cli_train_columns).  LD_ENOMEM or 0. */
int cli_flex_columns(FILE *f, size_t ncars, int full, size_t *ncol);

/* The output sample interval of a run with steps dt at rate_hz (the runs
 * sample every round(1 / (rate_hz dt)) steps, every step at or above 1 /
 * dt), s. */
double cli_flex_sample_dt(double rate_hz, double dt);

/* --summary: the maxima over a run. */
enum { CLI_FLEXSUM_N = 12 };
typedef struct {
    size_t ncars;
    double end_zone; /* m (structure.end_zone; 0 after init): a wheel within it of an
                        end of the structure is not counted */
    double max[CLI_FLEXSUM_N];
    double *acc; /* floor records, 4 per car per sample (ay1 ay2 az1 az2) */
    size_t nsmp, cap;
} cli_flexsum;

void cli_flexsum_init(cli_flexsum *s, size_t ncars);
void cli_flexsum_free(cli_flexsum *s);
/* One sample's probe values (LD_TT_NPROBE, in the names' order). */
void cli_flexsum_probe(cli_flexsum *s, const double *probe);
/* One car's wheels at a sample: those whose axle (c->s - off[a], off the
 * axle offsets behind the leading axle) is on the structure, end_zone .. L -
 * end_zone, count for the wheel-rail maxima (off the structure a wheel is on
 * rigid ground; within end_zone of an end its load swings as it crosses). */
void cli_flexsum_wheels(cli_flexsum *s, const ld_vehicle_sample *c, const double off[4], double L);
/* One sample's floor accelerations of every car: car[k].body_ay and az[2 k],
 * az[2 k + 1] (vertical, + up); an ld_error code when out of memory. */
int cli_flexsum_floor(cli_flexsum *s, const ld_vehicle_sample *car, const double *az);
/* Sperling's Wz of every floor record (samples dt apart), then the table:
 * one line of column names, one row of maxima. */
int cli_flexsum_write(FILE *f, cli_flexsum *s, double dt);

#endif
