/* Inside the structure module: the model and its assembly helpers. */
#ifndef LD_STRUCTURE_IMPL_H
#define LD_STRUCTURE_IMPL_H
#include "ld_structure.h"
#include <lapacke.h>

#define LD_NONE ((size_t)-1)
/* Unknowns of a rail at a node, offsets from 6 * rail. */
enum { RU = 0, RV = 1, RW = 2, RTX = 3, RSW = 4, RSV = 5, RAIL_DOFS = 6 };
/* Unknowns of a slab at a node: each long edge (right, left) w, w_x, w_y,
 * then the lateral v, v_x. */
enum { SWR = 0, SWXR = 1, SWYR = 2, SWL = 3, SWXL = 4, SWYL = 5, SV = 6, SVX = 7, SLAB_DOFS = 8 };
enum { SLEEPER_DOFS = 3 }; /* V, W at the right seat, W at the left seat */

struct ld_structure {
    ld_structure_type type;
    int ends; /* 0 semi-infinite, 1 free, 2 clamped */
    size_t nspan, eps, nnode, ndof, kd;
    double a, h, L, gauge;
    double x0; /* origin: the path position of node 0 (ld_structure_window.c) */
    /* rail */
    double E, G, mr, A, Iv, Il, J, Ip;
    /* supports */
    double kpv, cpv, kpl, cpl, kpx, kpt;
    double ms, Is, kbv, cbv, kbl, cbl;
    double sE, snu, srho, sW, st, kcv, ccv, kcl, ccl;
    size_t nf; /* fasteners per slab */
    size_t *rail0;    /* first rail unknown at each node */
    size_t *sleeper0; /* sleeper unknowns at a node, LD_NONE */
    size_t *slab_in;  /* slab unknowns of the slab ending at a node (element to the left) */
    size_t *slab_out; /* ... and of the slab starting there (element to the right) */
    unsigned char *fixed;
    ld_band *M, *C, *K;
    /* assembly: pass 0 measures the band, pass 1 adds */
    int pass;
    /* factor of a combination of M, C, K, and which */
    ld_band_chol *chol;
    double fc[3];
    int fc_valid;
    /* receptance workspace (complex general band, zgbsv) */
    double complex *zab, *zb;
    lapack_int *ipiv;
    /* the moving-load system */
    int (*load)(void *ctx, double t, double *f);
    void *load_ctx;
};

/* Adds the symmetric element matrix e (n x n, row major) on unknowns idx
 * into band which (0 M, 1 C, 2 K), or measures the band in pass 0.
 * Unknowns LD_NONE are skipped. */
int ld_str_put(ld_structure *s, int which, const size_t *idx, size_t n, const double *e);
/* Hermite cubic basis on [0, l] at t = x/l: H1, l H2, H3, l H4 (d = 0) or
 * their physical derivatives (d = 1, 2). */
void ld_str_herm(double t, double l, int d, double H[4]);
/* The slab elements of one element span (node k to k+1). */
int ld_str_slab_element(ld_structure *s, size_t k);
/* Slab vertical displacement at the node's rail seat of rail: coefficients
 * g[4] on the slab unknowns w_R, w_yR, w_L, w_yL (offsets in gi[4]). */
void ld_str_slab_seat(const ld_structure *s, int rail, double g[4], size_t gi[4]);

#endif
