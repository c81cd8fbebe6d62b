/* The toolkit's vehicle in the contact mode on a flexible track: its own
 * nonlinear wheel-rail contact against rails that move.
 *
 * Each wheel sees the contact table (ld_wrgeom.h) at its lateral
 * displacement relative to the displaced rail head, and a Hertz normal
 * contact whose approach follows from the wheelset's bounce and roll, now
 * dynamic states, against the rail head's vertical displacement, so a wheel
 * can separate (N = 0, sample flag LD_VEHICLE_LIFT).  The creep forces are
 * Kalker's (ld_creep.h) with the vehicle's saturation law, from the Hertz
 * ellipse of the actual load.  The rails are seen through a callback (the
 * coupler's view of the track structure); the forces on them come back per
 * wheel (ld_vflex_wheel), to be put on the structure at the contact points.
 *
 * Model: ld_wrc.h (the contact of one wheelset on moving rails, with a
 * second Hertz point where the table has a two-point contact); the
 * wheelset's bounce and roll equations take the contact forces and the
 * primary suspension; roll inertia wheelset.roll_inertia (default
 * wheelset.yaw_inertia, assumed: a wheelset's roll and yaw inertias are
 * equal but for the axle's small polar share); no spin creepage, as the
 * vehicle; the rail head's own velocity is left out of the lateral creepage (ld_wrc.c says why).
 * V_ref, Z_ref are the rails' static displacements under each wheel
 * (ld_vflex_set_reference), as the vehicle's table describes loaded rails.
 * The vehicle's own massless rail springs are off in this mode (their
 * states stay 0).  Allocation-free in the time loop. */
#ifndef LD_VEHICLE_FLEX_H
#define LD_VEHICLE_FLEX_H
#include "ld_params.h"
#include "ld_vehicle.h"
#include <stddef.h>

/* The rail under wheel `side` (0 left, 1 right, as ld_wrgeom.h) of
 * wheelset `axle` (0 .. 3) at path position s and time t: r[0] lateral displacement (m, + left), r[1]
 * vertical (m, + down, like the structure's W), r[2] roll (rad), r[3..5]
 * their rates at the material point.  0 ok, else an ld_error() code. */
typedef int (*ld_vflex_rail_fn)(void *user, int axle, int side, double s, double t,
                                double r[6]);

/* What wheel (k, side) puts on its rail, from the last evaluation. */
typedef struct {
    double s;          /* path position of the contact, m */
    double Fy;         /* lateral force on the rail, N, + left (y) */
    double Fz;         /* vertical force on the rail, N, + down */
    double Mx;         /* roll moment on the rail about its torsion axis, N m */
    double N;          /* normal force, N */
    double approach;   /* normal approach, m (< 0: the wheel is off the rail) */
    double head_y;     /* rail head lateral displacement at the contact, m, + left */
    double head_z;     /* rail head vertical displacement at the contact, m, + down */
} ld_vflex_wheel;

typedef struct ld_vflex ld_vflex;

/* For vehicle m (it must outlive the handle) with the contact.* and
 * structure.rail_head_height keys of p; NULL after ld_error(). */
ld_vflex *ld_vflex_alloc(const ld_vehicle *m, const ld_params *p, ld_vflex_rail_fn rail,
                         void *user);
void ld_vflex_free(ld_vflex *f);

/* States: the vehicle's ld_vehicle_nstate(), then per wheelset bounce, roll,
 * their rates (16). */
size_t ld_vflex_nstate(const ld_vflex *f);
/* Path position of the leading axle at t = 0 (default 0). */
void ld_vflex_set_s0(ld_vflex *f, double s0);
/* The rails' present displacements under the wheels at time t (state x)
 * become the static reference V_ref, Z_ref. */
int ld_vflex_set_reference(ld_vflex *f, double t);
/* Adds to each wheelset's bounce and roll in x the pose at which both its
 * wheels touch the rails at their static approach (for a start: x's bounce
 * and roll become offsets from that seat). */
int ld_vflex_seat(ld_vflex *f, double t, double *x);
/* One step of x from *t to t1: GSL's rkf45 as a fixed step, no error
 * control (the exchange step of a co-simulation is short enough for the
 * Hertz contact, h omega ~ 0.15 at 1e-4 s; an error-controlled pair
 * restarts at every exchange, where the rails' extrapolated motion has a
 * kink, and took 5x the evaluations; GSL's rk4 doubles its steps for an
 * error estimate, 12 evaluations).  The rails are the callback's over the
 * interval. */
int ld_vflex_advance(ld_vflex *f, double *t, double t1, double *x);
/* Evaluates the state x at t: the sample (may be NULL; rail_u is the rail
 * head's displacement) and the wheels' forces on the rails w (may be NULL). */
int ld_vflex_eval(ld_vflex *f, double t, const double *x, ld_vehicle_sample *smp,
                  ld_vflex_wheel w[4][2]);
/* The external wrench on the car body (a train's connections): at time t
 * the force ext[0..2] (N) and moment ext[3..5] (N m) about the body's CG in
 * the body's track frame, plus (t - t0) rate[0..5] (rate may be NULL); read
 * at every evaluation (both must outlive their use); ext NULL: none (the
 * default). */
void ld_vflex_set_body_wrench(ld_vflex *f, const double *ext, const double *rate, double t0);
/* The wheelsets' roll inertia (kg m^2; default wheelset.roll_inertia); the
 * rigid-limit check sets it small, as the rigid-track model has none. */
void ld_vflex_set_roll_inertia(ld_vflex *f, double J);
/* Right-hand-side evaluations so far. */
unsigned long ld_vflex_nrhs(const ld_vflex *f);

#endif
