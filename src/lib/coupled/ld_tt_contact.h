/* The contact coupling mode of the train-track solver: the toolkit's vehicle
 * with its own nonlinear wheel-rail contact (ld_vehicle_flex.h) on a
 * flexible track structure (ld_structure.h), one car or a train
 * (ld_train.h).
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
 * Trains: every car is an ld_vflex with its own state; the connections
 * between neighbouring car bodies (couplers, inter-car dampers: ld_train's
 * tconn_eval, the same wrenches as the rigid-track train) are evaluated
 * from the cars' states at each exchange time and extrapolated linearly
 * over the next step (with their change over the last one), the same force
 * on both bodies, opposite, at any time (so the exchange balances exactly:
 * Newton's third law).  That is accurate because the connections are slow
 * against H: with the default keys (coupler.ky 1e5, kz 1e6, kx 5e6 N/m
 * between bodies of some 30 t and 2e6 kg m^2) their frequencies are below
 * 2 Hz, and inter-car yaw dampers of 1e6 N s/m a side at 1.2 m give a rate
 * of about 1 /s, so omega H is about 1e-3 at H = 1e-4 s; the extrapolation's
 * error is of order (omega H)^2 of a connection force (held instead, of
 * order omega H: the wheelsets converged at first order).  Step halving:
 * tests/test_tt_contact.c, train_halving (numbers: notes of issue 16).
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
#include "ld_train.h"
#include "ld_vehicle.h"
#include "ld_vehicle_flex.h"

typedef struct ld_ttc ld_ttc;

/* Vehicle m on structure s (both outlive the handle); keys read: the
 * integrator.* of the track, contact.*, structure.rail_head_height, virreg.*
 * (the rail heads' vertical irregularity, added to the rails the wheels see,
 * not to their static reference).  NULL after ld_error(). */
ld_ttc *ld_ttc_alloc(const ld_params *p, const ld_vehicle *m, ld_structure *s);
/* The train t on s (both outlive the handle): car k is ld_train_car(t, k)
 * with the contact keys of ld_train_car_params(t, k); p gives the track's
 * integrator.*.  A one-car train is ld_ttc_alloc's car. */
ld_ttc *ld_ttc_alloc_train(const ld_params *p, const ld_train *t, ld_structure *s);
void ld_ttc_free(ld_ttc *c);

/* Starts at t = 0 with the (car 0's) leading axle at path position s0
 * (= structure x; any value, the ends above), state x0 (ld_ttc_nstate
 * values, car k's from ld_ttc_car_offset; NULL: at rest, centred;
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

size_t ld_ttc_nstate(const ld_ttc *c);   /* all cars' */
size_t ld_ttc_ncars(const ld_ttc *c);
/* Car k's states (its ld_vflex_nstate: the vehicle's, then 16) from this
 * index of ld_ttc_state. */
size_t ld_ttc_car_offset(const ld_ttc *c, size_t k);
double ld_ttc_time(const ld_ttc *c);
double ld_ttc_step_size(const ld_ttc *c);
const double *ld_ttc_state(const ld_ttc *c);   /* the cars' (ld_ttc_nstate) */
const double *ld_ttc_track_u(const ld_ttc *c); /* the structure's displacements */
const double *ld_ttc_track_a(const ld_ttc *c); /* and accelerations */
/* Car 0's sample and wheel forces at the present time (either may be
 * NULL); car k's (its own s: its leading axle). */
int ld_ttc_sample(ld_ttc *c, ld_vehicle_sample *smp, ld_vflex_wheel w[4][2]);
int ld_ttc_sample_car(ld_ttc *c, size_t k, ld_vehicle_sample *smp, ld_vflex_wheel w[4][2]);
/* A train's connections at the present time: per connection j (behind car
 * j) the force on the rear body at the joint, x y z in N (the front body
 * gets its opposite), 3 (ncars - 1) values as ld_train_sample.conn; NULL
 * for one car.  And the wrench on car k's body (force, moment about its CG,
 * its track frame), held over the next step. */
const double *ld_ttc_conn(const ld_ttc *c);
const double *ld_ttc_car_wrench(const ld_ttc *c, size_t k);
/* The vehicle side of car 0, of car k (for ld_vflex_set_roll_inertia). */
ld_vflex *ld_ttc_vehicle(ld_ttc *c);
ld_vflex *ld_ttc_car_vehicle(ld_ttc *c, size_t k);
/* Vehicle right-hand-side evaluations so far. */
unsigned long ld_ttc_nrhs(const ld_ttc *c);

#endif
