/* simulate with structure.coupling = contact: one car or a train with the
 * toolkit's own nonlinear wheel-rail contact on the flexible track
 * (ld_tt_contact.h), on straight track and curves. */
#ifndef CLI_TTC_H
#define CLI_TTC_H
#include "ld_params.h"
#include "ld_train.h"
#include "ld_vehicle.h"
#include <stdio.h>

/* Vehicle m (the one car, built from p; t NULL) or the train t (more than
 * one car; m unused) on the structure of p: the history (summary = 0) or
 * the --summary table to f; stats: one line on stderr.  An ld_error code
 * on failure (LD_EINPUT naming the key before any step). */
int cli_ttc_simulate(FILE *f, const ld_params *p, const ld_vehicle *m, const ld_train *t,
                     int summary, int stats);

#endif
