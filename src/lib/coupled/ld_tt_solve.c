/* The coupled system as the integrators see it (ld_integ2.h): products,
 * factorisation and solve with S = cm M + cc C + ck K over the track
 * unknowns u and the vehicle unknowns q,
 *
 *     S = [ A + B^T D B   B^T E ]      A  the track's band (constant),
 *         [ E^T B         F     ]      F  the cars' (dense, constant),
 *
 * B (4 rows a wheelset on the structure) the wheel points' shape functions
 * at the current positions, D and E the wheelsets' terms (ld_tt_vehicle.c).
 * With A = U^T U factored once per step size (dpbtrf) and F once (dpotrf),
 * a solve is the Schur complement in the wheel points g = B u:
 *
 *     y' = U^-T b_u,  q0 = F^-1 b_q,  h = E q0,  D' = D - E F^-1 E^T,
 *     (I + G D') g = Z^T y' - G h,  G = B A^-1 B^T = Z^T Z,  Z = U^-T B^T,
 *     u = U^-1 (y' - Z (D' g + h)),  q = q0 - F^-1 E^T g
 *
 * (Z^T y' = B A^-1 b_u), so a solve sweeps the track twice, U^-T and U^-1.
 *
 * The track's unknowns are solved in another order than the structure's
 * (order_track): its decoupled groups one after the other (on the slab
 * track of seed 002: vertical 6650 unknowns, lateral 3926, the rails' axial
 * and torsion 641 each), so the factor's band is 17 instead of 32 and its
 * profile 8.9 a column instead of 22; the groups' triangular sweeps are
 * chains (each unknown waits for the one before), so the full sweeps run
 * the groups' chains side by side (tt_sweep: one unknown of each in turn).
 *
 * The columns of Z are triangular solves over a window from the
 * wheel's first unknown (one window per wheel-point coordinate: a
 * coordinate's unknowns are in one group): U^-T decays exponentially away from the diagonal
 * when A is diagonally dominant (K + a0 M at small steps); the window is
 * where a column has decayed below 1e-16 of its peak (measured on the
 * factor once per step size), so nothing is dropped that rounding would
 * keep (tests/test_coupled.c solver_residual: the full system's residual).
 *
 * Cost: a step's work is the two triangular sweeps over the track (the
 * factor's profile, in the solver's order), the sparse products with M and
 * C, per wheelset its
 * window, and the dense LU of I + G D' (4 a wheelset on the structure).
 * Z is linear in the shape functions: Z = sum N_t U^-T e_j over the
 * wheel's unknowns j, and those columns U^-T e_j are computed once per
 * factorisation, when a wheel first touches j, and kept (the pool; without
 * it, above POOL_MAX bytes, each step solves for Z).  With the pool, G's
 * entries are sums of A^-1 (i, j) = (U^-T e_i) . (U^-T e_j), each dot
 * computed once per factorisation and kept (the table).  G's blocks are
 * zero where two wheelsets' windows do not overlap, and S = I + G D' is
 * formed over the nonzero blocks only.  Same arithmetic, other rounding
 * order: the results agree to rounding.
 *
 * Prescribed (known) vehicle unknowns are decoupled here: their rows and
 * columns are zero but for M = K = 1 on the diagonal, and the load gives
 * them a + u of the prescribed motion (so they follow it exactly, static or
 * dynamic); their coupling terms are in the load of the others (Eq 7 of
 * seed 000). */
#include "ld_error.h"
#include "ld_tt_impl.h"

#include <gsl/gsl_cblas.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define DECAY 1e-16
#define POOL_MAX ((size_t)64 << 20) /* bytes */

static size_t uf_find(size_t *up, size_t i)
{
    while (up[i] != i)
        i = up[i] = up[up[i]];
    return i;
}

/* The solver's order of the track unknowns (tt->perm) and the track
 * matrices in it: the connected components of the pattern of M, C and K,
 * by their first unknown, each in the structure's order.  The structure
 * numbers node by node, so its band holds all of a node's unknowns; its
 * groups (vertical: rails W, W' and the slab or sleeper heave and roll;
 * lateral; axial; torsion) do not couple, and in this order each has the
 * band of its own unknowns: the factor's profile and the wheel windows are
 * shorter, the arithmetic is the same (the blocks' zeros are exact). */
static int order_track(ld_tt *tt)
{
    size_t nt = tt->nt, kd = tt->kd;
    const ld_band *A[3] = {ld_structure_mass(tt->s), ld_structure_damping(tt->s),
                           ld_structure_stiffness(tt->s)};
    size_t *up = malloc(nt * sizeof *up), *first = malloc(nt * sizeof *first);
    size_t *cnt = calloc(nt + 1, sizeof *cnt);
    tt->perm = malloc(nt * sizeof *tt->perm);
    if (!up || !first || !cnt || !tt->perm) {
        free(up);
        free(first);
        free(cnt);
        return ld_error(LD_ENOMEM, "coupled: out of memory for the solver");
    }
    for (size_t i = 0; i < nt; i++)
        up[i] = i;
    for (size_t i = 0; i < nt; i++)
        for (size_t j = i + 1; j <= i + kd && j < nt; j++)
            for (int k = 0; k < 3; k++)
                if (ld_band_get(A[k], i, j) != 0) {
                    size_t a = uf_find(up, i), b = uf_find(up, j);
                    if (a != b)
                        up[a > b ? a : b] = a < b ? a : b; /* the root is the first unknown */
                    break;
                }
    /* component sizes by root, then their starts in the order of their roots */
    for (size_t i = 0; i < nt; i++)
        cnt[uf_find(up, i)]++;
    size_t at = 0, nc = 0;
    for (size_t i = 0; i < nt; i++)
        nc += cnt[i] != 0;
    tt->cs = malloc((nc + 1) * sizeof *tt->cs);
    if (!tt->cs) {
        free(up);
        free(first);
        free(cnt);
        return ld_error(LD_ENOMEM, "coupled: out of memory for the solver");
    }
    tt->ncomp = 0;
    for (size_t i = 0; i < nt; i++) {
        first[i] = at;
        if (cnt[i])
            tt->cs[tt->ncomp++] = at;
        at += cnt[i];
    }
    tt->cs[tt->ncomp] = nt;
    for (size_t i = 0; i < nt; i++)
        tt->perm[i] = first[uf_find(up, i)]++;
    free(up);
    free(first);
    free(cnt);
    size_t pkd = 0;
    for (size_t i = 0; i < nt; i++)
        for (size_t j = i + 1; j <= i + kd && j < nt; j++)
            for (int k = 0; k < 3; k++)
                if (ld_band_get(A[k], i, j) != 0) {
                    size_t a = tt->perm[i], b = tt->perm[j], d = a > b ? a - b : b - a;
                    if (d > pkd)
                        pkd = d;
                    break;
                }
    tt->pkd = pkd;
    ld_band **B[3] = {&tt->Mp, &tt->Cp, &tt->Kp};
    for (int k = 0; k < 3; k++) {
        if (!(*B[k] = ld_band_alloc(nt, pkd)))
            return ld_error(LD_ENOMEM, "coupled: out of memory for the solver");
        for (size_t i = 0; i < nt; i++)
            for (size_t j = i; j <= i + kd && j < nt; j++) {
                double v = ld_band_get(A[k], i, j);
                int rc;
                if (v != 0 && (rc = ld_band_add(*B[k], tt->perm[i], tt->perm[j], v)))
                    return rc;
            }
    }
    return LD_OK;
}

int tt_solve_alloc(ld_tt *tt)
{
    size_t m = TT_G * tt->nws, nv = tt->nv;
    int rc = order_track(tt);
    if (rc)
        return rc;
    tt->chol = ld_band_chol_alloc(tt->nt, tt->pkd);
    tt->bp = malloc(tt->nt * sizeof *tt->bp);
    tt->udi = malloc(tt->nt * sizeof *tt->udi);
    tt->rn = malloc(tt->nt * sizeof *tt->rn);
    tt->rp = malloc(tt->nt * sizeof *tt->rp);
    tt->cp = malloc(tt->nt * sizeof *tt->cp);
    tt->cf = malloc(tt->nt * sizeof *tt->cf);
    tt->F = calloc(nv * nv, sizeof *tt->F);
    tt->X = calloc(nv * m, sizeof *tt->X);
    tt->P = calloc(m * m, sizeof *tt->P);
    tt->E = calloc(m * nv, sizeof *tt->E);
    tt->Z = calloc(m * tt->nt, sizeof *tt->Z);
    tt->act = calloc(tt->nws, sizeof *tt->act);
    tt->G = calloc(m * m, sizeof *tt->G);
    tt->S = calloc(m * m, sizeof *tt->S);
    tt->Dp = calloc(m * m, sizeof *tt->Dp);
    tt->r = calloc(m, sizeof *tt->r);
    tt->h = calloc(m, sizeof *tt->h);
    tt->lam = calloc(m, sizeof *tt->lam);
    tt->gv = calloc(m, sizeof *tt->gv);
    tt->tmpv = calloc(nv, sizeof *tt->tmpv);
    tt->yv = calloc(nv, sizeof *tt->yv);
    tt->tmpt = calloc(tt->nt, sizeof *tt->tmpt);
    tt->ipiv = calloc(m, sizeof *tt->ipiv);
    tt->gnz = calloc(tt->nws * tt->nws, 1);
    tt->Mk = calloc(nv * nv, sizeof *tt->Mk);
    tt->Ck = calloc(nv * nv, sizeof *tt->Ck);
    tt->Kk = calloc(nv * nv, sizeof *tt->Kk);
    tt->zc_slot = malloc(tt->nt * sizeof *tt->zc_slot);
    tt->trank = malloc((tt->nt + 1) * sizeof *tt->trank);
    tt->touch = calloc(tt->nt, 1);
    if (!tt->chol || !tt->F || !tt->X || !tt->P || !tt->E || !tt->Z || !tt->act || !tt->G ||
        !tt->S || !tt->Dp || !tt->r || !tt->h || !tt->lam || !tt->gv || !tt->tmpv || !tt->yv ||
        !tt->tmpt || !tt->ipiv || !tt->gnz || !tt->Mk || !tt->Ck || !tt->Kk || !tt->zc_slot ||
        !tt->touch || !tt->trank || !tt->bp || !tt->udi || !tt->rn || !tt->rp || !tt->cp ||
        !tt->cf)
        return ld_error(LD_ENOMEM, "coupled: out of memory for the solver");
    /* the track unknowns a wheel point can touch: every element's, both rails,
     * vertical and lateral */
    size_t nn = ld_structure_nnodes(tt->s);
    for (size_t k = 0; k + 1 < nn; k++) {
        double x = 0.5 * (ld_structure_node_x(tt->s, k) + ld_structure_node_x(tt->s, k + 1));
        for (int r = 0; r < 2; r++)
            for (int d = 0; d < 2; d++) {
                size_t idx[4];
                double N[4];
                ld_structure_shape(tt->s, x, r ? LD_RAIL_LEFT : LD_RAIL_RIGHT,
                                   d ? LD_DIR_LATERAL : LD_DIR_VERTICAL, 0, idx, N);
                for (int t = 0; t < 4; t++)
                    tt->touch[tt->perm[idx[t]]] = 1;
            }
    }
    tt->ntouch = 0;
    for (size_t j = 0; j < tt->nt; j++) {
        tt->trank[j] = tt->ntouch; /* touched before j */
        tt->ntouch += tt->touch[j];
        tt->zc_slot[j] = (size_t)-1;
    }
    tt->trank[tt->nt] = tt->ntouch;
    return LD_OK;
}

void tt_solve_free(ld_tt *tt)
{
    ld_band_chol_free(tt->chol);
    ld_band_free(tt->Mp);
    ld_band_free(tt->Cp);
    ld_band_free(tt->Kp);
    free(tt->perm);
    free(tt->bp);
    free(tt->cs);
    free(tt->ur);
    free(tt->uc);
    free(tt->udi);
    free(tt->rn);
    free(tt->rp);
    free(tt->cp);
    free(tt->cf);
    double *b[] = {tt->F,  tt->X,   tt->P,    tt->E,  tt->Z,  tt->G,  tt->S,  tt->Dp,
                   tt->r,  tt->h,   tt->lam,  tt->gv, tt->tmpv, tt->yv, tt->tmpt, tt->Mk,
                   tt->Ck, tt->Kk, tt->zc, tt->ai};
    for (size_t i = 0; i < sizeof b / sizeof *b; i++)
        free(b[i]);
    free(tt->act);
    free(tt->ipiv);
    free(tt->gnz);
    free(tt->zc_slot);
    free(tt->trank);
    free(tt->touch);
}

/* The vehicle matrices with the known unknowns decoupled: their rows and
 * columns zero but for M = K = 1 on the diagonal. */
static void veh_masked(ld_tt *tt)
{
    size_t n = tt->nv;
    const double *src[3] = {tt->veh.M, tt->veh.C, tt->veh.K};
    double *dst[3] = {tt->Mk, tt->Ck, tt->Kk};
    for (int m = 0; m < 3; m++)
        for (size_t r = 0; r < n; r++)
            for (size_t q = 0; q < n; q++)
                dst[m][r * n + q] = tt->known[r] || tt->known[q]
                                        ? (r == q && m != 1 ? 1 : 0)
                                        : src[m][r * n + q];
    tt->mk_valid = 1;
}

/* The wheelset's D and E for the coefficients. */
static void ws_DE(const ld_tt *tt, const tt_ws *w, const double c[3], double D[16], double E[20])
{
    for (int i = 0; i < 16; i++)
        D[i] = c[0] * w->Dm[i] + c[1] * w->Dc[i] + c[2] * w->Dk[i];
    for (int a = 0; a < 4; a++)
        for (int b = 0; b < 5; b++)
            E[5 * a + b] = tt->known[w->vb + (size_t)b] ? 0
                                                         : c[1] * w->Ec[5 * a + b] + c[2] * w->Ek[5 * a + b];
}

static int sys_apply(void *ctx, double cm, double cc, double ck, const double *x, double *y)
{
    ld_tt *tt = ctx;
    const double c[3] = {cm, cc, ck};
    ld_structure_apply(tt->s, cm, cc, ck, x, y);
    if (!tt->mk_valid)
        veh_masked(tt);
    const double *xv = x + tt->nt;
    double *yv = y + tt->nt, beta = 0;
    const double *V[3] = {tt->Mk, tt->Ck, tt->Kk};
    int nv = (int)tt->nv;
    for (int i = 0; i < 3; i++)
        if (c[i] != 0) {
            cblas_dgemv(CblasRowMajor, CblasNoTrans, nv, nv, c[i], V[i], nv, xv, 1, beta, yv, 1);
            beta = 1;
        }
    if (beta == 0)
        memset(yv, 0, tt->nv * sizeof *yv);
    for (size_t i = 0; i < tt->nws; i++) {
        const tt_pos *ps = &tt->pos[i];
        if (!ps->on)
            continue;
        const tt_ws *w = &tt->ws[i];
        double D[16], E[20], g[4], yg[4];
        ws_DE(tt, w, c, D, E);
        for (int a = 0; a < 4; a++) {
            g[a] = 0;
            for (int t = 0; t < 4; t++)
                g[a] += ps->N[a][t] * x[ps->idx[a][t]];
        }
        for (int a = 0; a < 4; a++) {
            yg[a] = 0;
            for (int b = 0; b < 4; b++)
                yg[a] += D[4 * a + b] * g[b];
            for (int b = 0; b < 5; b++)
                yg[a] += E[5 * a + b] * xv[w->vb + (size_t)b];
            for (int t = 0; t < 4; t++)
                y[ps->idx[a][t]] += ps->N[a][t] * yg[a];
        }
        for (int b = 0; b < 5; b++)
            for (int a = 0; a < 4; a++)
                yv[w->vb + (size_t)b] += E[5 * a + b] * g[a];
    }
    return LD_OK;
}

/* ---- the triangular sweeps (tt_sweep) -------------------------------------------
 * With A = U^T U: z := U^-T z row by row (each finished unknown taken out of
 * the rows after it) and z := U^-1 z column by column.  A sweep is a chain:
 * each unknown waits for the one before it, so its time is the chain's
 * latency, not its arithmetic.  The groups do not couple, so the full sweeps
 * run their chains side by side (one unknown of each group in turn). */
static int pack_factor(ld_tt *tt)
{
    size_t nt = tt->nt, kd = tt->pkd, ld = kd + 1, ct = 0, rt = 0;
    const double *ab = ld_band_chol_data(tt->chol); /* U(i, j) at ab[kd + i - j + j ld] */
    for (size_t j = 0; j < nt; j++) {
        size_t f = j > kd ? j - kd : 0;
        while (f < j && ab[kd + f - j + j * ld] == 0)
            f++;
        tt->cf[j] = f;
        tt->cp[j] = ct;
        ct += j - f;
        tt->udi[j] = 1 / ab[kd + j * ld];
    }
    for (size_t j = 0; j < nt; j++) {
        size_t r = 0;
        for (size_t k = j + kd < nt - 1 ? j + kd : nt - 1; k > j; k--)
            if (tt->cf[k] <= j) {
                r = k - j;
                break;
            }
        tt->rn[j] = (unsigned)r;
        tt->rp[j] = rt;
        rt += r;
    }
    if (ct > tt->ucap || rt > tt->rcap) {
        double *uc = realloc(tt->uc, (ct ? ct : 1) * sizeof *uc);
        if (uc)
            tt->uc = uc;
        double *ur = realloc(tt->ur, (rt ? rt : 1) * sizeof *ur);
        if (ur)
            tt->ur = ur;
        if (!uc || !ur)
            return ld_error(LD_ENOMEM, "coupled: out of memory for the solver");
        tt->ucap = ct;
        tt->rcap = rt;
    }
    for (size_t j = 0; j < nt; j++) {
        for (size_t i = tt->cf[j]; i < j; i++)
            tt->uc[tt->cp[j] + i - tt->cf[j]] = ab[kd + i - j + j * ld];
        for (size_t k = j + 1; k <= j + tt->rn[j]; k++)
            tt->ur[tt->rp[j] + k - j - 1] = ab[kd + j - k + k * ld];
    }
    return LD_OK;
}

/* One unknown j of z := U^-T z over the rows before e. */
static inline void fcol(const ld_tt *tt, size_t j, size_t e, double *restrict z)
{
    double x = z[j] * tt->udi[j];
    z[j] = x;
    size_t n = tt->rn[j] < e - j - 1 ? tt->rn[j] : e - j - 1;
    const double *restrict r = tt->ur + tt->rp[j];
    double *restrict zj = z + j + 1;
#pragma omp simd
    for (size_t t = 0; t < n; t++)
        zj[t] -= r[t] * x;
}

/* One unknown j of z := U^-1 z over the rows from p. */
static inline void bcol(const ld_tt *tt, size_t j, size_t p, double *restrict z)
{
    double x = z[j] * tt->udi[j];
    z[j] = x;
    size_t f = tt->cf[j] > p ? tt->cf[j] : p;
    const double *restrict c = tt->uc + tt->cp[j] - tt->cf[j];
#pragma omp simd
    for (size_t i = f; i < j; i++)
        z[i] -= c[i] * x;
}

/* z := U_pp^-T z on rows [p, p + w) (z holds them, from z[0]): one group. */
static void sweep_fwd(const ld_tt *tt, size_t p, size_t w, double *z)
{
    double *zg = z - p;
    for (size_t j = p; j < p + w; j++)
        fcol(tt, j, p + w, zg);
}

/* The full sweeps, the groups side by side (up to 64 at a time). */
enum { SIDE = 64 };

static void sweep_fwd_all(const ld_tt *tt, double *z)
{
    for (size_t c0 = 0; c0 < tt->ncomp; c0 += SIDE) {
        size_t g = tt->ncomp - c0 < SIDE ? tt->ncomp - c0 : SIDE, pos[SIDE], end[SIDE], live = g;
        for (size_t c = 0; c < g; c++) {
            pos[c] = tt->cs[c0 + c];
            end[c] = tt->cs[c0 + c + 1];
        }
        while (live)
            for (size_t c = 0; c < g; c++)
                if (pos[c] < end[c]) {
                    fcol(tt, pos[c]++, end[c], z);
                    live -= pos[c] == end[c];
                }
    }
}

static void sweep_bwd_all(const ld_tt *tt, double *z)
{
    for (size_t c0 = 0; c0 < tt->ncomp; c0 += SIDE) {
        size_t g = tt->ncomp - c0 < SIDE ? tt->ncomp - c0 : SIDE, pos[SIDE], beg[SIDE], live = g;
        for (size_t c = 0; c < g; c++) {
            pos[c] = tt->cs[c0 + c + 1];
            beg[c] = tt->cs[c0 + c];
        }
        while (live)
            for (size_t c = 0; c < g; c++)
                if (pos[c] > beg[c]) {
                    bcol(tt, --pos[c], beg[c], z);
                    live -= pos[c] == beg[c];
                }
    }
}

/* The window of the wheel-point solves: how far a column of U^-T reaches
 * above DECAY of its peak, from a rail's vertical and lateral unknowns at
 * the structure's middle. */
static size_t measure_window(ld_tt *tt)
{
    size_t nt = tt->nt, kd = tt->pkd, reach = 0;
    size_t node = ld_structure_nnodes(tt->s) / 2;
    double x = ld_structure_node_x(tt->s, node);
    for (int dir = 0; dir < 2; dir++) {
        size_t idx[4];
        double N[4];
        ld_structure_shape(tt->s, x, LD_RAIL_RIGHT, dir, 0, idx, N);
        size_t p = tt->perm[idx[0]];
        for (int t = 1; t < 4; t++)
            if (tt->perm[idx[t]] < p)
                p = tt->perm[idx[t]];
        size_t w = nt - p;
        double *z = tt->tmpt;
        memset(z, 0, nt * sizeof *z);
        z[0] = 1;
        sweep_fwd(tt, p, w, z);
        double peak = 0;
        for (size_t i = 0; i < w; i++)
            peak = fmax(peak, fabs(z[i]));
        size_t last = 0;
        for (size_t i = 0; i < w; i++)
            if (fabs(z[i]) > DECAY * peak)
                last = i;
        if (last > reach)
            reach = last;
        memset(z, 0, nt * sizeof *z);
    }
    /* the wheel's unknowns span two nodes: add a band to the reach */
    size_t win = reach + 3 * kd + 1;
    return win < nt ? win : nt;
}

static int factor_fixed(ld_tt *tt, const double c[3])
{
    const ld_band *A[3] = {tt->Mp, tt->Cp, tt->Kp};
    tt->cvalid = 0;
    int rc = ld_band_chol_factor(tt->chol, A, c, 3);
    if (rc || (rc = pack_factor(tt)))
        return rc;
    size_t nv = tt->nv, m = TT_G * tt->nws;
    if (!tt->mk_valid)
        veh_masked(tt);
    for (size_t k = 0; k < nv * nv; k++)
        tt->F[k] = c[0] * tt->Mk[k] + c[1] * tt->Ck[k] + c[2] * tt->Kk[k];
    /* F is symmetric: its row-major array is its column-major one */
    lapack_int info = LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'L', (lapack_int)nv, tt->F,
                                          (lapack_int)nv);
    if (info != 0)
        return ld_error(LD_ENUMERIC, "coupled: vehicle matrix not positive definite (dpotrf %d)",
                        (int)info);
    memset(tt->E, 0, m * nv * sizeof *tt->E);
    for (size_t i = 0; i < tt->nws; i++) {
        double D[16], E[20];
        ws_DE(tt, &tt->ws[i], c, D, E);
        for (size_t a = 0; a < 4; a++)
            for (size_t b = 0; b < 5; b++)
                tt->E[(4 * i + a) * nv + tt->ws[i].vb + b] = E[5 * a + b];
    }
    /* X = F^-1 E^T (nv x m, column major: the rows of E are its columns), P = E X */
    memcpy(tt->X, tt->E, m * nv * sizeof *tt->X);
    info = LAPACKE_dpotrs_work(LAPACK_COL_MAJOR, 'L', (lapack_int)nv, (lapack_int)m, tt->F,
                               (lapack_int)nv, tt->X, (lapack_int)nv);
    if (info != 0)
        return ld_error(LD_ENUMERIC, "coupled: dpotrs %d", (int)info);
    cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasTrans, (int)m, (int)m, (int)nv, 1, tt->E,
                (int)nv, tt->X, (int)nv, 0, tt->P, (int)m);
    tt->win = measure_window(tt);
    /* the pool of the columns U^-T e_j, empty */
    for (size_t j = 0; j < tt->nt; j++)
        tt->zc_slot[j] = (size_t)-1;
    tt->zc_used = 0;
    if (tt->ntouch * tt->win * sizeof(double) <= POOL_MAX && tt->zc_cap < tt->win) {
        free(tt->zc);
        tt->zc_cap = 0;
        if ((tt->zc = malloc(tt->ntouch * tt->win * sizeof *tt->zc)))
            tt->zc_cap = tt->win;
    }
    /* the table of A^-1 between touched unknowns less than a window apart:
     * R partners (by their rank among the touched) each, unknown = NAN */
    size_t R = 0;
    for (size_t i = 0; i < tt->nt; i++)
        if (tt->touch[i]) {
            size_t e = tt->trank[i + tt->win < tt->nt ? i + tt->win : tt->nt] - tt->trank[i];
            if (e > R)
                R = e;
        }
    tt->ai_R = R;
    if (tt->zc && tt->zc_cap >= tt->win && tt->ai_cap < tt->ntouch * R) {
        free(tt->ai);
        tt->ai_cap = 0;
        if ((tt->ai = malloc(tt->ntouch * R * sizeof *tt->ai)))
            tt->ai_cap = tt->ntouch * R;
    }
    if (tt->ai && tt->ai_cap >= tt->ntouch * R)
        for (size_t k = 0; k < tt->ntouch * R; k++)
            tt->ai[k] = NAN;
    memcpy(tt->c, c, sizeof tt->c);
    tt->cvalid = 1;
    return LD_OK;
}

static size_t wlen(const ld_tt *tt, size_t p)
{
    return tt->win < tt->nt - p ? tt->win : tt->nt - p;
}

static double dot(const double *restrict a, const double *restrict b, size_t n)
{
    double s = 0;
#pragma omp simd reduction(+ : s)
    for (size_t i = 0; i < n; i++)
        s += a[i] * b[i];
    return s;
}

/* Column U^-T e_j of the pool over [j, j + min(win, nt - j)), computed on
 * first use. */
static const double *zcol(ld_tt *tt, size_t j)
{
    size_t sl = tt->zc_slot[j], len = wlen(tt, j);
    if (sl != (size_t)-1)
        return tt->zc + sl * tt->win;
    sl = tt->zc_used++;
    tt->zc_slot[j] = sl;
    double *z = tt->zc + sl * tt->win;
    memset(z, 0, len * sizeof *z);
    z[0] = 1;
    sweep_fwd(tt, j, len, z);
    return z;
}

/* A^-1 (i, j) of two touched unknowns: the dot of their columns U^-T e_i,
 * U^-T e_j over their common part (0 beyond a window), from the table. */
static double ainv(ld_tt *tt, size_t i, size_t j)
{
    if (i > j) {
        size_t t = i;
        i = j;
        j = t;
    }
    size_t d = j - i, li = wlen(tt, i);
    if (d >= li)
        return 0;
    double *e = tt->ai + tt->trank[i] * tt->ai_R + (tt->trank[j] - tt->trank[i]);
    if (isnan(*e)) {
        const double *ci = zcol(tt, i), *cj = zcol(tt, j);
        size_t n = li - d, lj = wlen(tt, j);
        *e = dot(ci + d, cj, n < lj ? n : lj);
    }
    return *e;
}

/* Z's columns of wheelset position ps, column a over its window [pa, pa + w)
 * (in the solver's order) at Z + a win. */
static int wheel_Z(ld_tt *tt, const tt_pos *ps, double *Z)
{
    int pool = tt->zc && tt->zc_cap >= tt->win;
    for (size_t a = 0; a < TT_G; a++)
        for (int t = 0; t < 4; t++)
            if (!tt->touch[ps->pidx[a][t]])
                pool = 0; /* not expected: every element's unknowns are marked */
    for (size_t a = 0; a < TT_G; a++) {
        size_t p = ps->pa[a], w = wlen(tt, p);
        double *Za = Z + a * tt->win;
        memset(Za, 0, w * sizeof *Za);
        if (!pool) {
            for (int t = 0; t < 4; t++)
                Za[ps->pidx[a][t] - p] += ps->N[a][t];
            sweep_fwd(tt, p, w, Za);
            continue;
        }
        for (int t = 0; t < 4; t++) {
            size_t j = ps->pidx[a][t];
            double N = ps->N[a][t];
            if (N == 0)
                continue;
            const double *restrict c = zcol(tt, j);
            size_t o = j - p, len = w - o;
            double *restrict za = Za + o;
#pragma omp simd
            for (size_t i = 0; i < len; i++)
                za[i] += N * c[i];
        }
    }
    return pool;
}

static int sys_factor(void *ctx, double cm, double cc, double ck)
{
    ld_tt *tt = ctx;
    const double c[3] = {cm, cc, ck};
    int rc;
    if (!tt->cvalid || memcmp(c, tt->c, sizeof c))
        if ((rc = factor_fixed(tt, c)))
            return rc;
    size_t nt = tt->nt;
    tt->nact = 0;
    for (size_t i = 0; i < tt->nws; i++)
        if (tt->pos[i].on)
            tt->act[tt->nact++] = i;
    size_t na = tt->nact, m = TT_G * na, M = TT_G * tt->nws;
    /* Z columns of each active wheelset; G from the table of A^-1 when every
     * wheel's unknowns are in the pool */
    int table = tt->ai && tt->ai_cap >= tt->ntouch * tt->ai_R;
    for (size_t k = 0; k < na; k++)
        if (!wheel_Z(tt, &tt->pos[tt->act[k]], tt->Z + TT_G * k * nt))
            table = 0;
    /* G = Z^T Z over the windows' overlaps (gnz: the blocks that are not
     * zero); D' = D - P; S = I + G D' */
    memset(tt->G, 0, m * m * sizeof *tt->G);
    memset(tt->gnz, 0, na * na);
    for (size_t k = 0; k < na; k++) {
        const tt_pos *pk = &tt->pos[tt->act[k]];
        const double *Zk = tt->Z + TT_G * k * nt;
        for (size_t l = k; l < na; l++) {
            const tt_pos *pl = &tt->pos[tt->act[l]];
            const double *Zl = tt->Z + TT_G * l * nt;
            for (size_t a = 0; a < TT_G; a++)
                for (size_t b = 0; b < TT_G; b++) {
                    size_t pa = pk->pa[a], pb = pl->pa[b];
                    size_t lo = pa > pb ? pa : pb;
                    size_t ha = pa + wlen(tt, pa), hb = pb + wlen(tt, pb), hi = ha < hb ? ha : hb;
                    if (lo >= hi)
                        continue;
                    tt->gnz[k * na + l] = tt->gnz[l * na + k] = 1;
                    double d = 0;
                    if (table)
                        for (int t = 0; t < 4; t++) {
                            if (pk->N[a][t] == 0)
                                continue;
                            double e = 0;
                            for (int u = 0; u < 4; u++)
                                if (pl->N[b][u] != 0)
                                    e += pl->N[b][u] * ainv(tt, pk->pidx[a][t], pl->pidx[b][u]);
                            d += pk->N[a][t] * e;
                        }
                    else
                        d = dot(Zk + a * tt->win + (lo - pa), Zl + b * tt->win + (lo - pb), hi - lo);
                    tt->G[(TT_G * k + a) * m + TT_G * l + b] = d;
                    tt->G[(TT_G * l + b) * m + TT_G * k + a] = d;
                }
        }
    }
    for (size_t k = 0; k < na; k++) {
        size_t ik = tt->act[k];
        double D[16], E[20];
        ws_DE(tt, &tt->ws[ik], c, D, E);
        for (size_t l = 0; l < na; l++) {
            size_t il = tt->act[l];
            for (size_t a = 0; a < TT_G; a++)
                for (size_t b = 0; b < TT_G; b++)
                    tt->Dp[(TT_G * k + a) * m + TT_G * l + b] =
                        (k == l ? D[4 * a + b] : 0) - tt->P[(TT_G * ik + a) * M + TT_G * il + b];
        }
    }
    if (m) {
        /* S = I + G D' by G's nonzero 4 x 4 blocks */
        memset(tt->S, 0, m * m * sizeof *tt->S);
        for (size_t k = 0; k < na; k++)
            for (size_t l = 0; l < na; l++)
                if (tt->gnz[k * na + l])
                    cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, TT_G, (int)m, TT_G, 1,
                                tt->G + TT_G * k * m + TT_G * l, (int)m, tt->Dp + TT_G * l * m,
                                (int)m, 1, tt->S + TT_G * k * m, (int)m);
        for (size_t i = 0; i < m; i++)
            tt->S[i * m + i] += 1;
        /* the row-major S is S^T column major: factor that, solve with 'T' */
        lapack_int info = LAPACKE_dgetrf_work(LAPACK_COL_MAJOR, (lapack_int)m, (lapack_int)m,
                                              tt->S, (lapack_int)m, tt->ipiv);
        if (info != 0)
            return ld_error(LD_ENUMERIC, "coupled: wheel-point system singular (dgetrf %d)",
                            (int)info);
    }
    return LD_OK;
}

static int sys_solve(void *ctx, double *b)
{
    ld_tt *tt = ctx;
    size_t nt = tt->nt, nv = tt->nv, na = tt->nact, m = TT_G * na;
    double *bt = tt->bp, *bv = b + nt;
    /* the track part in the solver's order */
    for (size_t i = 0; i < nt; i++)
        bt[tt->perm[i]] = b[i];
    /* y' = U^-T b_u, q0 = F^-1 b_q */
    sweep_fwd_all(tt, bt);
    lapack_int info = LAPACKE_dpotrs_work(LAPACK_COL_MAJOR, 'L', (lapack_int)nv, 1, tt->F,
                                          (lapack_int)nv, bv, (lapack_int)nv);
    if (info != 0)
        return ld_error(LD_ENUMERIC, "coupled: solve failed (%d)", (int)info);
    if (m) {
        /* h = E q0 over the active points, r = B y - G h with B y = Z^T y' */
        for (size_t k = 0; k < na; k++) {
            size_t i = tt->act[k];
            const tt_pos *ps = &tt->pos[i];
            for (size_t a = 0; a < TT_G; a++) {
                size_t p = ps->pa[a];
                tt->h[TT_G * k + a] = dot(tt->E + (TT_G * i + a) * nv, bv, nv);
                tt->r[TT_G * k + a] =
                    dot(tt->Z + TT_G * k * nt + a * tt->win, bt + p, wlen(tt, p));
            }
        }
        cblas_dgemv(CblasRowMajor, CblasNoTrans, (int)m, (int)m, -1, tt->G, (int)m, tt->h, 1, 1,
                    tt->r, 1);
        memcpy(tt->gv, tt->r, m * sizeof *tt->gv);
        info = LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'T', (lapack_int)m, 1, tt->S, (lapack_int)m,
                                   tt->ipiv, tt->gv, (lapack_int)m);
        if (info != 0)
            return ld_error(LD_ENUMERIC, "coupled: dgetrs %d", (int)info);
        /* lambda = D' g + h; y' -= Z lambda */
        memcpy(tt->lam, tt->h, m * sizeof *tt->lam);
        cblas_dgemv(CblasRowMajor, CblasNoTrans, (int)m, (int)m, 1, tt->Dp, (int)m, tt->gv, 1, 1,
                    tt->lam, 1);
        for (size_t k = 0; k < na; k++) {
            const tt_pos *ps = &tt->pos[tt->act[k]];
            for (size_t a = 0; a < TT_G; a++) {
                size_t p = ps->pa[a];
                cblas_daxpy((int)wlen(tt, p), -tt->lam[TT_G * k + a],
                            tt->Z + TT_G * k * nt + a * tt->win, 1, bt + p, 1);
            }
        }
        /* q = q0 - X g */
        for (size_t k = 0; k < na; k++)
            for (size_t a = 0; a < TT_G; a++)
                cblas_daxpy((int)nv, -tt->gv[TT_G * k + a],
                            tt->X + (TT_G * tt->act[k] + a) * nv, 1, bv, 1);
    }
    /* u = U^-1 (y' - Z lambda), back in the structure's order */
    sweep_bwd_all(tt, bt);
    for (size_t i = 0; i < nt; i++)
        b[i] = bt[tt->perm[i]];
    return LD_OK;
}

void tt_system(ld_tt *tt, ld_so_system *sys)
{
    sys->n = tt->n;
    sys->ctx = tt;
    sys->apply = sys_apply;
    sys->factor = sys_factor;
    sys->solve = sys_solve;
    sys->load = tt_load;
}
