/* Keys of the coupled train-track system (ld_tt.h): in the structure
 * section, so every case file with a [structure] runs it. */
#include "ld_params.h"

const ld_param_def ld_params_coupled[] = {
    {"structure.coupling", LD_PARAM_CHOICE, "-", "seed", 0, 0, 0, "seed|contact",
     "wheel-rail coupling of a train on a flexible structure: seed (\"set in right position\", "
     "seeds 000/002: wheel vertical = rail + irregularity, wheelset lateral = mean rail lateral "
     "+ irregularity; straight track only) or contact (the toolkit's nonlinear wheel-rail "
     "contact on the flexible rail, co-simulation ld_ttc: one car or a train, straight track or curves, "
     "starting at structure.start)"},
    {"structure.probe_x", LD_PARAM_NUM, "m", "-1", -1, 5000, 0, NULL,
     "probe position along the structure for simulate's probe_* columns, snapped to the "
     "nearest support node; -1: the support nearest the middle"},
    {"structure.end_zone", LD_PARAM_NUM, "m", "5", 0, 5000, 0, NULL,
     "simulate --summary leaves a wheel out of the wheel-rail force maxima (Y, Q, Y/Q, dQ/Q) "
     "while it is within this distance of either end of the structure: there its load swings "
     "as it leaves the rigid ground or the rail (measured 3.5 m at the entry, 2.5 m at the "
     "exit, including the bogie's other wheelset; README Seed cases)"},
    {"structure.start", LD_PARAM_NUM, "m", "-3", -1e4, 1e4, 0, NULL,
     "structure.coupling = contact: position x of the leading axle along the structure at t = 0 "
     "(x is also the path position s of the track geometry and irregularities; before 0 or "
     "beyond structure.length the wheels run on rigid ground); default -3 m: before the "
     "structure, the clean start of ld_tt_contact.h"},
    {NULL, 0, NULL, NULL, 0, 0, 0, NULL, NULL},
};
