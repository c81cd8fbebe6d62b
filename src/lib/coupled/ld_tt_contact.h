/* The contact coupling mode of the train-track solver: the toolkit's vehicle
 * with its own nonlinear wheel-rail contact (ld_vehicle_flex.h) on a
 * flexible track structure (ld_structure.h), one car.
 *
 * Scheme: co-simulation with a fixed exchange step H = integrator.track_dt,
 * Gauss-Seidel, vehicle first.  Over [t_n, t_n + H] the vehicle (GSL
 * adaptive pair, its own steps) sees each rail at its moving contact point
 * as the track state at t_n extrapolated linearly, u_n + tau v_n (tau =
 * t - t_n, the structure's own shape functions at the point); the
 * wheel forces at t_n + H go onto the rails as consistent nodal loads
 * (ld_structure_add_force, and the roll moment on the torsion unknowns),
 * and the track takes one step of integrator.second_order (Wilson-theta by
 * default) to t_n + H with them.  The track matrices do not change (no
 * wheel mass is added to them), so they are factored once.
 * Ends: wheels before x = 0 or after x = L run on rigid ground at the
 * structure's end (as the seed mode, ld_tt.h): level with the end's static
 * deflection when that wheel is there (entering) or with the end as the
 * wheel left it, continuous in level and slope with the rail the wheel saw
 * (ld_tt_contact.c, rail_at, says why and how); their forces do not go on
 * the structure, which carries instead each such wheel's static forces at
 * the end times the end's influence line at the wheel's distance (as the
 * seed mode).  So a car can start anywhere before, on or after the
 * structure and roll onto and off it (for a clean start, 3 m or more before
 * it: a start near an end starts the structure at rest under loads that
 * move).
 * Accuracy: step-halving of H, tests/test_tt_contact.c (numbers in the
 * README's coupling section).  Allocation-free after ld_ttc_alloc. */
#ifndef LD_TT_CONTACT_H
#define LD_TT_CONTACT_H
#include "ld_params.h"
#include "ld_structure.h"
#include "ld_vehicle.h"
#include "ld_vehicle_flex.h"

typedef struct ld_ttc ld_ttc;

/* Vehicle m on structure s (both outlive the handle); keys read: the
 * integrator.* of the track, contact.*, structure.rail_head_height.  NULL
 * after ld_error(). */
ld_ttc *ld_ttc_alloc(const ld_params *p, const ld_vehicle *m, ld_structure *s);
void ld_ttc_free(ld_ttc *c);

/* Starts at t = 0 with the leading axle at path position s0 (= structure
 * x; any value, the ends above), vehicle state x0 (ld_ttc_nstate values; NULL: at rest, centred;
 * its wheelset bounce and roll are offsets from the seat, ld_vflex_seat).
 * loaded = 1: the rails' reference (ld_vflex_set_reference) is the track's
 * static deflection under the car at rest, centred (the contact table
 * describes loaded rails), and the track starts in static equilibrium under
 * the wheel forces of x0 (ld_structure_static; three fixed-point passes, as
 * the forces depend on the rails); loaded = 0: the unloaded track,
 * reference zero (the car settles onto it). */
int ld_ttc_init(ld_ttc *c, double s0, const double *x0, int loaded);
/* A moving track window (ld_tt_window.h) on (before ld_ttc_init; the
 * structure's origin follows the car, init places it with the car centred)
 * or off; LD_ENOMEM, LD_EINPUT (a structure not longer than its period).
 * One car. */
int ld_ttc_set_window(ld_ttc *c, int on);
/* Shifts of the window since init (0 without one). */
size_t ld_ttc_window_shifts(const ld_ttc *c);
/* One exchange step H.  LD_EDERAIL, LD_ENUMERIC. */
int ld_ttc_step(ld_ttc *c);

size_t ld_ttc_nstate(const ld_ttc *c);
double ld_ttc_time(const ld_ttc *c);
double ld_ttc_step_size(const ld_ttc *c);
const double *ld_ttc_state(const ld_ttc *c);   /* the vehicle's (ld_ttc_nstate) */
const double *ld_ttc_track_u(const ld_ttc *c); /* the structure's displacements */
const double *ld_ttc_track_a(const ld_ttc *c); /* and accelerations */
/* The sample and the wheel forces at the present time (either may be NULL). */
int ld_ttc_sample(ld_ttc *c, ld_vehicle_sample *smp, ld_vflex_wheel w[4][2]);
/* The vehicle side (for ld_vflex_set_roll_inertia). */
ld_vflex *ld_ttc_vehicle(ld_ttc *c);
/* Vehicle right-hand-side evaluations so far. */
unsigned long ld_ttc_nrhs(const ld_ttc *c);

#endif
