/* Inside the coupled train-track module (ld_tt.c: model, loads, run;
 * ld_tt_vehicle.c: the cars' linear matrices; ld_tt_solve.c: the
 * integrator's system with the low-rank wheel correction).  Not an API. */
#ifndef LD_TT_IMPL_H
#define LD_TT_IMPL_H
#include "ld_band.h"
#include "ld_integ2.h"
#include "ld_hunting.h"
#include "ld_irreg.h"
#include "ld_virreg.h"
#include "ld_tt.h"
#include <lapacke.h>

/* A car's unknowns (ld_tt.h): car body, bogie 1 (front), bogie 2, each y z
 * roll pitch yaw; then the four yaw-damper nodes (bogie j, side s at 2 j + s). */
enum {
    TT_BODY = LD_TT_CARBODY,
    TT_BOGIE = LD_TT_BOGIE1,
    TT_YD = LD_TT_YDNODE,
    TT_CAR = LD_TT_CAR_DOFS,
    TT_NB = LD_TT_BODY_DOFS /* a body's unknowns */
};
/* Wheel-point coordinates of a wheelset: rail W right, W left, V right, V
 * left under it (structure convention: W + down, V + left). */
enum { TT_G = 4 };

typedef struct {
    size_t car, bogie;   /* its car; its bogie along the train (2 car + j) */
    size_t vb;           /* vehicle index of its bogie's first unknown */
    double off;          /* path distance behind the train's leading axle, m */
    double Q0;           /* static wheel load, N */
    /* Over (bogie y z roll pitch yaw, wheelset y z roll): the primary
     * suspension's stiffness and damping, 8 x 8 row major */
    double K8[64], C8[64];
    double Mw[3];        /* wheelset mass, mass, roll inertia */
    /* In the wheel-point coordinates: D (4 x 4) of mass, damping,
     * stiffness; E (4 x 5) coupling to the bogie's unknowns */
    double Dm[16], Dc[16], Dk[16], Ec[20], Ek[20];
} tt_ws;

/* A wheelset's place at the current matrix time. */
typedef struct {
    int on;              /* on the structure */
    double x;
    size_t idx[TT_G][4];
    double N[TT_G][4];
    /* in the solver's order of the track unknowns (tt->perm): the unknowns
     * and each coordinate's window start (the first it touches) */
    size_t pidx[TT_G][4], pa[TT_G];
} tt_pos;

typedef struct {
    size_t ncars;
    double *M, *C, *K;   /* nv x nv, row major */
    size_t nv;
    double *hf, *L, *hc, *len; /* per car: floor height, half bogie distance, CG height, length */
    double *Q0;
    /* connections: per joint j (behind car j) the coupler and damper data */
    double (*conn)[8];   /* kx ky kz cx cy cz, coupler height, (unused) */
} tt_veh;

struct ld_tt {
    ld_params *p;
    ld_train *train;
    ld_structure *s;
    ld_irreg *irreg;    /* lateral */
    ld_virreg *virreg;  /* vertical */
    ld_hunt *hunt;      /* the hunting wave (hunting.*), NULL when none */
    int coupling;       /* 0 seed, 1 contact */
    double V, dt, b0, L;
    double end_zone;    /* structure.end_zone, m */
    size_t nt, kd, nv, n, nws;
    tt_veh veh;
    tt_ws *ws;
    tt_pos *pos;        /* at the matrix time */
    double fE, fX;      /* rail W at the ends under a unit wheelset load there, m/N */
    double *uE, *uX;    /* the static solutions of those loads (influence lines) */
    const ld_so *so;    /* the running integrator (state for the convective terms) */
    double s0;          /* leading axle at t = 0 */
    int quasi;          /* loads without the rate terms (static solve) */
    /* prescribed bogie lateral motion */
    ld_tt_bogie_fn pfn;
    void *pctx;
    unsigned char *known; /* per vehicle unknown */
    /* probe */
    size_t probe_node;
    double probe_x;
    /* the integrator's system: the factored combination */
    ld_so_scheme scheme;
    double c[3];
    int cvalid;
    /* the solver's order of the track unknowns: the decoupled groups of the
     * structure (connected components of M, C, K: vertical, lateral, axial,
     * torsion) one after the other, each in the structure's order; perm[i]
     * is unknown i's place, the bands Mp, Cp, Kp the matrices in that order
     * (band pkd) */
    size_t *perm, pkd;
    ld_band *Mp, *Cp, *Kp;
    double *bp;          /* nt: a track vector in that order */
    size_t ncomp, *cs;   /* the groups: [cs[c], cs[c + 1]) in that order */
    ld_band_chol *chol;
    /* the factor U (A = U^T U, dpbtrf) packed for the sweeps (tt_sweep_*):
     * row j's entries U(j, j+1 .. j+rn[j]) from ur + rp[j] (zeros where the
     * envelope has a gap), column j's U(cf[j] .. j-1, j) from uc + cp[j] -
     * cf[j], the diagonal's reciprocals */
    double *ur, *uc, *udi;
    unsigned *rn;
    size_t *rp, *cp, *cf, ucap, rcap;
    size_t win;          /* truncation window of the wheel-point solves */
    double *F, *X, *P;   /* nv x nv effective vehicle matrix (factor), X = F^-1 E^T (nv x 4 nws),
                            P = E X (4 nws x 4 nws) */
    double *E;           /* 4 nws x nv, the (masked) effective coupling */
    double *Z;           /* 4 nws columns of win */
    size_t *act;         /* active wheelsets */
    size_t nact;
    double *G, *S, *Dp, *r, *h, *lam, *gv, *tmpv, *tmpt, *yv;
    lapack_int *ipiv;
    unsigned char *gnz;  /* per pair of active wheelsets: their windows overlap (G block) */
    /* the vehicle matrices with the known unknowns decoupled (veh_masked) */
    double *Mk, *Ck, *Kk;
    int mk_valid;
    /* the columns U^-T e_j of the track factor for the track unknowns j a wheel
     * can touch, each over [j, j + win): computed when first needed after a
     * factorisation, kept in a pool of ntouch columns (NULL: too large, Z
     * solved directly) */
    size_t ntouch, zc_used;
    size_t *zc_slot;     /* per track unknown: its column in the pool, or (size_t)-1 */
    unsigned char *touch; /* per track unknown: a wheel can touch it */
    double *zc;          /* ntouch x win */
    size_t zc_cap;       /* columns of win the pool holds */
    size_t *trank;       /* per track unknown: its rank among the touched */
    double *ai;          /* A^-1 (i, j), touched i <= j < i + win: ntouch x ai_R, NAN unknown */
    size_t ai_R, ai_cap;
    /* sample buffers */
    ld_vehicle_sample *smp;
    double *body_az, *connf, probe[LD_TT_NPROBE];
};

/* The cars' matrices from their parameter sets (ld_tt_vehicle.c). */
int tt_vehicle_build(ld_tt *tt);
void tt_vehicle_free(tt_veh *v);

/* Wheelset positions at time tm (leading axle at s0 + V tm). */
void tt_place(ld_tt *tt, double s_lead);
/* The wheel-point state of wheelset i: g, its rates (from u, v, a of the
 * track, NULL allowed), irregularity included separately. */
void tt_wheel_points(const ld_tt *tt, size_t i, double x, const double *u, double g[TT_G]);

/* The integrator's view of the coupled system (ld_tt_solve.c). */
void tt_system(ld_tt *tt, ld_so_system *sys);
int tt_load(void *ctx, double t, double *f);
int tt_solve_alloc(ld_tt *tt);
void tt_solve_free(ld_tt *tt);

/* Wheelset irregularity in its own coordinates (y, z up, roll) at path
 * position x: displacement, rate, acceleration. */
void tt_irreg(const ld_tt *tt, double x, double w[3], double wd[3], double wdd[3]);

#endif
