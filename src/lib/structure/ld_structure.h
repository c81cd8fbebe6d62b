/* Flexible track structures: the ballasted track of seed 000 (Sec 3.1,
 * Fig 1) and the slab track of seed 002 (Sec 3), as finite elements along
 * the track, with banded mass, damping and stiffness matrices.
 *
 * Both rails are Euler-Bernoulli beams (Hermite cubic elements) in vertical
 * and lateral bending, with axial and torsional rod elements: six unknowns a
 * node and rail, U, V, W, theta_x, W' and V' (the rotations about y and z are
 * kept as the slopes W' = dW/dx and V' = dV/dx).  W is positive downward
 * (the direction of a wheel load), V positive to the left (+y), x along the
 * track from 0 to structure.length.  Rails are supported at every
 * structure.support_spacing (nodes at the supports, structure.elements_per_span
 * elements a span):
 *   ballasted  pads (vertical, lateral, longitudinal, torsional) to a rigid
 *              sleeper with a lateral unknown and a vertical one at each rail
 *              seat (heave and roll), on ballast springs and dampers;
 *   slab       fasteners to the slab, a thin plate whose vertical displacement
 *              comes from the lateral finite strip and slab segment element of
 *              seed 002 (Hermite cubic across the width between the two long
 *              edges, Hermite cubic along x for the edge displacement, linear
 *              along x for the edge rotation), and a lateral Hermite beam; the
 *              CAM layer is a continuous spring-damper to a rigid base.  Slabs
 *              are separate: joints at mid-span between fasteners.
 * Unknowns are numbered node by node along the track, so the band is
 * narrow.  Ends are free, clamped (rail unknowns fixed) or semi-infinite (the
 * exact static end stiffness of a semi-infinite beam on the equivalent
 * Winkler foundation, Hetenyi 1946, with the foundation's damping).
 *
 * Moving points: ld_structure_shape() gives the rail interpolation at any x,
 * and ld_structure_add_point() adds a mass, damper or spring there (a wheel
 * "set in right position" at time t), after which an integrator must factor
 * again (ld_so_invalidate). */
#ifndef LD_STRUCTURE_H
#define LD_STRUCTURE_H
#include "ld_band.h"
#include "ld_integ2.h"
#include "ld_params.h"
#include <complex.h>
#include <stddef.h>

typedef enum { LD_STRUCT_RIGID, LD_STRUCT_BALLASTED, LD_STRUCT_SLAB } ld_structure_type;
enum { LD_RAIL_RIGHT = 0, LD_RAIL_LEFT = 1 };
enum { LD_DIR_VERTICAL = 0, LD_DIR_LATERAL = 1 };

typedef struct ld_structure ld_structure;

/* structure.type of the set. */
ld_structure_type ld_structure_type_of(const ld_params *p);

/* The model of the structure.* keys (and track.rail_spacing, the distance
 * of the rail seats); NULL with ld_error() for bad keys, for type rigid
 * (nothing to model) or out of memory. */
ld_structure *ld_structure_from_params(const ld_params *p);
void ld_structure_free(ld_structure *s);

size_t ld_structure_ndof(const ld_structure *s);
size_t ld_structure_nnodes(const ld_structure *s);
double ld_structure_node_x(const ld_structure *s, size_t node);
double ld_structure_length(const ld_structure *s);
double ld_structure_spacing(const ld_structure *s);
/* Nonzero when a support (sleeper, fastener) is at the node. */
int ld_structure_is_support(const ld_structure *s, size_t node);
const ld_band *ld_structure_mass(const ld_structure *s);
const ld_band *ld_structure_damping(const ld_structure *s);
const ld_band *ld_structure_stiffness(const ld_structure *s);
/* y = (cm M + cc C + ck K) x over the structure's unknowns. */
void ld_structure_apply(const ld_structure *s, double cm, double cc, double ck, const double *x,
                        double *y);

/* The rail at x (0 <= x <= length): its displacement (deriv 0), slope (1)
 * or curvature (2) in direction dir is sum N[i] u[idx[i]] over 4 terms
 * (fixed unknowns carry N = 0). */
void ld_structure_shape(const ld_structure *s, double x, int rail, int dir, int deriv,
                        size_t idx[4], double N[4]);
double ld_structure_rail(const ld_structure *s, const double *u, double x, int rail, int dir,
                         int deriv);
/* Rail bending moment, sagging positive: -EI W'' (vertical), -EI V'' (lateral). */
double ld_structure_moment(const ld_structure *s, const double *u, double x, int rail, int dir);
/* f += F N(x): a point force on the rail (consistent nodal loads). */
void ld_structure_add_force(const ld_structure *s, double *f, double x, int rail, int dir, double F);
/* Force in the pad/fastener at a support node (compression or in the sense
 * of +V), NAN where there is no support. */
/* Displacement of the sleeper or slab under the rail seat at a support
 * node (vertical + down, lateral + left), NAN where there is no support. */
double ld_structure_support_disp(const ld_structure *s, const double *u, size_t node, int rail,
                                 int dir);
double ld_structure_pad_force(const ld_structure *s, const double *u, size_t node, int rail, int dir);
/* A mass m, damper c and spring k (to ground) at x on the rail:
 * M += m N N^T and so on (negative values take them off again). */
int ld_structure_add_point(ld_structure *s, double x, int rail, int dir, double m, double c,
                           double k);

/* K u = f in place (f in, u out); K is factored once and kept. */
int ld_structure_static(ld_structure *s, double *fu);

/* Receptance at frequency f_hz: displacement at (x_r, rail_r, dir_r) per
 * unit harmonic force at (x_f, rail_f, dir_f), from the complex stiffness
 * K + i w C - w^2 M (one band LU, zgbsv). */
int ld_structure_receptance(ld_structure *s, double f_hz, double x_f, int rail_f, int dir_f,
                            double x_r, int rail_r, int dir_r, double complex *alpha);

/* Natural frequencies (Hz) below fmax, ascending, at most cap of them;
 * *count is how many there are (dsbgv). */
int ld_structure_modes(const ld_structure *s, double f_max, double *freq, size_t cap, size_t *count);

/* The equations M a + C v + K u = f(t) as an ld_so_system: products and
 * factorisations on the bands, the load from load(ctx, t, f) (f zeroed
 * before the call). */
void ld_structure_system(ld_structure *s, int (*load)(void *ctx, double t, double *f), void *ctx,
                         ld_so_system *sys);

/* Moving window (sweep's long runs on a flexible track): the structure is
 * a window of fixed length whose node 0 sits at path position origin
 * (default 0).  Every x above is the structure's own, 0 .. length; a user
 * that follows the vehicle's path position s takes x = s - origin (the
 * contact coupling does, ld_tt_contact.c track_x).  The window moves along by whole periods, one support spacing
 * (ballasted) or one slab (slab track: fasteners_per_slab spacings), so
 * that a uniform structure maps onto itself: after a shift the model's
 * matrices are unchanged, only the unknowns are renumbered.  The numbering
 * is periodic: from[i] = i + D for every unknown kept (D the unknowns of one
 * period, tests/test_tt_window.c checks it). */
double ld_structure_origin(const ld_structure *s);
void ld_structure_set_origin(ld_structure *s, double x0);
double ld_structure_period(const ld_structure *s);  /* m */
size_t ld_structure_period_nodes(const ld_structure *s);
/* For a shift by one period: from[i] (ndof entries) is the unknown whose
 * value unknown i takes, (size_t)-1 for the fresh period in front (and for
 * fixed unknowns).  LD_EINPUT when the window is not longer than a period. */
int ld_structure_window_map(const ld_structure *s, size_t *from);

#endif
