/* The coupled train-track system of seeds 000 and 002: a train (ld_train.h)
 * on a flexible track structure (ld_structure.h), one second-order linear
 * system M a + C v + K u = f(t) solved by integrator.second_order
 * (Wilson-theta, integrator.theta, by default) with the fixed step
 * integrator.track_dt, no iteration within a step.
 *
 * Coupling (structure.coupling = seed): "set in right position" (seed 000,
 * Eqs 3-4; seed 002, Sec 4).  Each wheel's vertical displacement is the
 * rail's under it plus the vertical irregularity; the wheelset's lateral
 * displacement is the mean of its two rails' plus the lateral irregularity
 * (the wheel and rail move together laterally: the seeds' lateral system
 * needs no contact condition, seed 000 Sec 2).  So wheelset heave, roll and
 * lateral are not unknowns; the wheelset mass and the primary suspension's
 * stiffness and damping enter the track matrices at the element the wheel is
 * on, as a term B(t)^T D B(t) in the wheel-point coordinates
 * g = B(t) u = (W_R, W_L, V_R, V_L) under each wheelset, and the primaries
 * couple the bogie frames to the same coordinates.  The convective terms of a
 * moving mass (2 V W_xt, V^2 W_xx) are not in the seeds' rule and not here.
 *
 * Vehicle bodies: each car body and bogie frame has lateral, vertical, roll,
 * pitch and yaw (5 each), the yaw dampers are Maxwell elements with a light
 * node (1 kg), couplers and inter-car dampers join the bodies.  The linear
 * form is derived here from each car's suspension keys (the same points,
 * heights and elements as the nonlinear vehicle, ld_vehicle_rhs.c), not from
 * the vehicle model's numerical Jacobian: the state layout of that model is
 * not an interface, and its wheelsets move on creep forces that the seeds'
 * coupling replaces.  Not included: the gravity (pendulum) stiffness of the
 * preloads, the bump stops (linear range), wheelset yaw and pitch (none in
 * the seeds' 26 DOF).  Wheels before x = 0 or after x = L run on rigid
 * ground at the static deflection of the structure's end.
 *
 * Solution: the track's effective matrix K + a0 M + a1 C is constant; it is
 * factored once per step size (LAPACK dpbtrf).  The moving wheel terms are a
 * low-rank correction in the wheel-point coordinates, applied each step by a
 * Schur complement (ld_tt_solve.c): the track factor's triangular solves
 * for the wheel points are truncated where they have decayed below 1e-16
 * of their peak (the effective matrix is strongly diagonally dominant at
 * small steps), so the correction is exact to rounding and costs a few
 * band lengths a wheel, not a refactorisation.
 *
 * Hunting wave (seed 000 Sec 4, Eqs 5-8): prescribed bogie-frame lateral
 * displacements are known DOFs; their terms move to the right-hand side
 * (Eq 7) and the remaining DOFs are solved for. */
#ifndef LD_TT_H
#define LD_TT_H
#include "ld_params.h"
#include "ld_structure.h"
#include "ld_train.h"
#include "ld_vehicle.h"
#include <stddef.h>

typedef struct ld_tt ld_tt;

/* The train of train.cars on the structure of structure.* (type ballasted
 * or slab), coupling structure.coupling, step integrator.track_dt.  NULL
 * after ld_error() (bad keys, curved track, out of memory). */
ld_tt *ld_tt_from_params(const ld_params *p);
void ld_tt_free(ld_tt *tt);

const ld_train *ld_tt_train(const ld_tt *tt);
const ld_structure *ld_tt_structure(const ld_tt *tt);
size_t ld_tt_nunknowns(const ld_tt *tt); /* track + vehicle unknowns */
size_t ld_tt_nwheelsets(const ld_tt *tt);
double ld_tt_dt(const ld_tt *tt);
double ld_tt_speed(const ld_tt *tt);
/* Probe position (structure.probe_x snapped to a support node), m. */
double ld_tt_probe_x(const ld_tt *tt);
/* First unknown of car k's vehicle block in ld_tt_sample.u. */
size_t ld_tt_car_offset(const ld_tt *tt, size_t car);
/* A car's block: the car body, the front and the rear bogie frame (each
 * LD_TT_Y .. LD_TT_YAW from its first unknown), then the four yaw-damper
 * nodes (bogie j, side s at LD_TT_YDNODE + 2 j + s), LD_TT_CAR_DOFS in all. */
enum { LD_TT_Y = 0, LD_TT_Z, LD_TT_ROLL, LD_TT_PITCH, LD_TT_YAW, LD_TT_BODY_DOFS };
enum {
    LD_TT_CARBODY = 0,
    LD_TT_BOGIE1 = LD_TT_BODY_DOFS,
    LD_TT_BOGIE2 = 2 * LD_TT_BODY_DOFS,
    LD_TT_YDNODE = 3 * LD_TT_BODY_DOFS,
    LD_TT_CAR_DOFS = LD_TT_YDNODE + 4
};
/* structure.end_zone (m): simulate --summary counts a wheel's forces only
 * at end_zone <= x <= length - end_zone.  Within it a wheel's load swings
 * by up to 8 % of Q0 as it moves from the rigid ground beyond an end onto
 * the rail or back: the ground holds it at the end's static deflection
 * under its own load (at rest), the rail takes it at the rail's moving
 * deflection there, and the structure's end (semi-infinite end springs plus
 * a whole support at the end node) is 12 % stiffer than its interior. */
double ld_tt_end_zone(const ld_tt *tt);
/* Static wheel load of car k (each wheel), N. */
double ld_tt_wheel_load(const ld_tt *tt, size_t car);

/* Prescribed bogie-frame lateral motion (the hunting wave): y (m, + left),
 * v, a of bogie b (0-based along the train, 2 per car, front first) at t.
 * Set before ld_tt_run; fn NULL removes it.  From the keys: hunting.*. */
typedef void (*ld_tt_bogie_fn)(void *ctx, double t, size_t bogie, double *y, double *v,
                               double *a);
void ld_tt_prescribe_bogies(ld_tt *tt, ld_tt_bogie_fn fn, void *ctx);

/* structure.coupling = contact (the toolkit's nonlinear contact on the
 * flexible rail, one car or a train) is not this solver's: it is ld_ttc,
 * ld_tt_contact.h (the seam ld_tt_set_contact that was here is removed). */

/* ---- running ---------------------------------------------------------------- */
enum { LD_TT_NPROBE = 20 };
/* Names of the probe columns, LD_TT_NPROBE of them (ld_tt_sample.probe). */
const char *const *ld_tt_probe_names(void);
/* The probe of structure.probe_x on s: the support node nearest it (-1: the
 * middle) and its x; LD_EINPUT naming the key beyond the structure. */
int ld_tt_probe_at(const ld_params *p, const ld_structure *s, size_t *node, double *x);
/* The LD_TT_NPROBE values of the track's displacements u and accelerations a
 * at that probe (ld_tt_probe.c). */
void ld_tt_probe_eval(const ld_structure *s, size_t node, double x, const double *u,
                      const double *a, double *probe);

typedef struct {
    double t;
    size_t ncars;
    const ld_vehicle_sample *car; /* per car: s (its leading axle), w1, ws_y, bogie_ay,
                                     body_ay, Y, Q, YQ, dQQ, H, rel_y, rel_roll; x NULL */
    const double *body_az;        /* 2 per car: floor vertical acceleration above the
                                     front / rear bogie, m/s^2, + up */
    const double *conn;           /* 3 per connection: force on the rear body, N */
    const double *probe;          /* LD_TT_NPROBE values */
    const double *u, *v, *a;      /* all unknowns (track first, then the vehicles: car k's
                                     from ld_tt_car_offset(), LD_TT_CARBODY ...), rates,
                                     accelerations */
} ld_tt_sample;

typedef int (*ld_tt_sample_fn)(const ld_tt_sample *smp, void *user);

typedef struct {
    double t_end;   /* s */
    double rate_hz; /* output samples per second (rounded to a whole number of steps) */
    double s0;      /* leading axle at t = 0, m along the structure */
} ld_tt_run_opts;

typedef struct {
    unsigned long steps;
    double cpu_s;
    size_t n; /* unknowns */
} ld_tt_stats;

/* From the static equilibrium at t = 0 (train at rest on the deflected
 * track), steps of integrator.track_dt to t_end; fn at each output sample
 * (0 continues, > 0 stops, < 0 stops with that code).  Allocation-free in
 * the loop. */
int ld_tt_run(ld_tt *tt, const ld_tt_run_opts *o, ld_tt_sample_fn fn, void *user,
              ld_tt_stats *st);

/* The static equilibrium with the leading axle at s0 into u (unknowns;
 * ld_tt_nunknowns values) and the wheel loads Q (2 per wheelset: left,
 * right; may be NULL), for checks. */
int ld_tt_static(ld_tt *tt, double s0, double *u, double *Q);

#endif
