/* Direct time integration of second-order linear systems
 *
 *     M a + C v + K u = f(t)
 *
 * by Wilson-theta, the Newmark family, HHT-alpha and generalised-alpha.
 * The integrator never sees the matrices: the system supplies products
 * (c_m M + c_c C + c_k K) x, a factorisation of one such combination and a
 * solve with it, and the load.  So a band matrix, a dense one or a
 * matrix-free operator all fit, and a system whose matrices change (wheels
 * moving over a track) calls ld_so_invalidate() to have the effective matrix
 * factored again at the next step; otherwise it is factored once per step
 * size.  The step allocates nothing.
 *
 * Formulas: Wilson-theta as in Bathe, Finite Element Procedures (1996),
 * Table 9.3; Newmark (1959); HHT-alpha, Hilber, Hughes & Taylor (1977);
 * generalised-alpha, Chung & Hulbert (1993) J. Appl. Mech. 60, Eqs (6)-(8),
 * with HHT as alpha_m = 0, alpha_f = alpha (Hilber's alpha with its sign
 * reversed, 0 <= alpha <= 1/3). */
#ifndef LD_INTEG2_H
#define LD_INTEG2_H
#include "ld_params.h"
#include <stddef.h>

typedef struct {
    size_t n;  /* number of unknowns */
    void *ctx; /* passed to every callback */
    /* y = (cm M + cc C + ck K) x; x and y do not overlap. */
    int (*apply)(void *ctx, double cm, double cc, double ck, const double *x, double *y);
    /* Factors S = cm M + cc C + ck K (kept by the system for solve). */
    int (*factor)(void *ctx, double cm, double cc, double ck);
    /* b := S^-1 b with the last factorisation. */
    int (*solve)(void *ctx, double *b);
    /* f = f(t) (all n entries written). */
    int (*load)(void *ctx, double t, double *f);
} ld_so_system;

typedef enum { LD_SO_WILSON, LD_SO_NEWMARK, LD_SO_HHT, LD_SO_GENALPHA } ld_so_method;

typedef struct {
    ld_so_method method;
    double theta;            /* Wilson */
    double beta, gamma;      /* Newmark family (all but Wilson) */
    double alpha_m, alpha_f; /* generalised-alpha weights (0 for Newmark) */
} ld_so_scheme;

ld_so_scheme ld_so_wilson(double theta);
ld_so_scheme ld_so_newmark(double beta, double gamma);
ld_so_scheme ld_so_hht(double alpha);        /* 0 <= alpha <= 1/3 */
ld_so_scheme ld_so_genalpha(double rho_inf); /* spectral radius at infinity, 0..1 */
/* The scheme of the integrator.* keys. */
int ld_so_scheme_from_params(const ld_params *p, ld_so_scheme *s);

typedef struct ld_so ld_so;

/* NULL when out of memory.  sys is copied; its ctx must outlive the handle. */
ld_so *ld_so_alloc(const ld_so_system *sys, const ld_so_scheme *s);
void ld_so_free(ld_so *w);

/* State at t0: u0, v0 (NULL = zero); the acceleration follows from
 * equilibrium, M a0 = f(t0) - C v0 - K u0 (one factorisation of M). */
int ld_so_init(ld_so *w, double t0, const double *u0, const double *v0);

/* One step of dt; the effective matrix is factored when dt changed or after
 * ld_so_invalidate().  LD_ENUMERIC when the state is no longer finite. */
int ld_so_step(ld_so *w, double dt);

/* The system's matrices changed: factor again before the next step. */
void ld_so_invalidate(ld_so *w);

/* Overwrites unknown i's displacement, velocity and acceleration (a
 * prescribed unknown set to its exact values after each step). */
void ld_so_set(ld_so *w, size_t i, double u, double v, double a);

/* Renumbers the state: unknown i takes the displacement, velocity,
 * acceleration and last load of unknown from[i], zero where from[i] is
 * (size_t)-1 (a moving structure window, ld_structure_window_map). */
void ld_so_remap(ld_so *w, const size_t *from);

double ld_so_time(const ld_so *w);
const double *ld_so_u(const ld_so *w);
const double *ld_so_v(const ld_so *w);
const double *ld_so_a(const ld_so *w);

#endif
