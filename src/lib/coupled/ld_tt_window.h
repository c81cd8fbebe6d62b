/* A moving track window for long runs of one car on a flexible structure
 * (sweep at 0.2 Hz travels kilometres): the structure (ld_structure.h,
 * "Moving window") keeps its length and moves with the car by whole
 * periods.  When the car's centre is half a period or more ahead of the
 * window's centre, the rear period's unknowns are dropped, the integrator's
 * state (u, v, a and the last load) moves back by one period
 * (ld_so_remap), a fresh period in front starts at rest and undeflected
 * (the track far ahead of the car), and the origin moves on by one period.
 * For a uniform structure the shift is exact but for the window's ends:
 * the rear end cuts off the car's wake, and the front period starts at
 * rest, where the true track ahead carries the car's precursor (the rail's
 * deflection ahead of the wheels, decaying over metres).  Window
 * independence and the rigid limit: tests/test_tt_window.c.
 * Allocation-free after ld_ttw_alloc. */
#ifndef LD_TT_WINDOW_H
#define LD_TT_WINDOW_H
#include "ld_integ2.h"
#include "ld_structure.h"

typedef struct ld_ttw ld_ttw;

/* For structure s (it outlives the handle): *w, or an ld_error() code
 * (LD_ENOMEM; LD_EINPUT for a structure not longer than its period). */
int ld_ttw_alloc(ld_structure *s, ld_ttw **w);
void ld_ttw_free(ld_ttw *w);
/* The origin for a car centred at path position xc: the whole number of
 * periods nearest to xc - length / 2 (supports stay where a structure from
 * 0 has them). */
void ld_ttw_place(ld_ttw *w, double xc);
/* Moves the window on (state of so) while the car's centre xc is half a
 * period or more ahead of the window's centre; the shifts made. */
size_t ld_ttw_follow(ld_ttw *w, ld_so *so, double xc);
/* Shifts since ld_ttw_place. */
size_t ld_ttw_shifts(const ld_ttw *w);

#endif
