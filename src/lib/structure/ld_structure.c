/* The structure model: keys, numbering of the unknowns, assembly of the
 * rails, supports and ends, and the rail interpolation. */
#include "ld_structure_impl.h"
#include "ld_error.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Hermite cubic basis on [0, l] at t = x/l: values (d = 0) or physical
 * derivatives (d = 1, 2) of H1, l H2, H3, l H4 (displacement, slope, ...). */
void ld_str_herm(double t, double l, int d, double H[4])
{
    if (d == 0) {
        H[0] = 1 - 3 * t * t + 2 * t * t * t;
        H[1] = l * (t - 2 * t * t + t * t * t);
        H[2] = 3 * t * t - 2 * t * t * t;
        H[3] = l * (-t * t + t * t * t);
    } else if (d == 1) {
        H[0] = (-6 * t + 6 * t * t) / l;
        H[1] = 1 - 4 * t + 3 * t * t;
        H[2] = (6 * t - 6 * t * t) / l;
        H[3] = -2 * t + 3 * t * t;
    } else {
        H[0] = (-6 + 12 * t) / (l * l);
        H[1] = (-4 + 6 * t) / l;
        H[2] = (6 - 12 * t) / (l * l);
        H[3] = (-2 + 6 * t) / l;
    }
}

ld_structure_type ld_structure_type_of(const ld_params *p)
{
    return (ld_structure_type)ld_params_choice(p, "structure.type");
}

void ld_structure_free(ld_structure *s)
{
    if (!s)
        return;
    free(s->rail0);
    free(s->sleeper0);
    free(s->slab_in);
    free(s->slab_out);
    free(s->fixed);
    ld_band_free(s->M);
    ld_band_free(s->C);
    ld_band_free(s->K);
    ld_band_chol_free(s->chol);
    free(s->zab);
    free(s->zb);
    free(s->ipiv);
    free(s);
}

int ld_str_put(ld_structure *s, int which, const size_t *idx, size_t n, const double *e)
{
    ld_band *b = which == 0 ? s->M : which == 1 ? s->C : s->K;
    for (size_t i = 0; i < n; i++) {
        if (idx[i] == LD_NONE)
            continue;
        for (size_t j = i; j < n; j++) {
            if (idx[j] == LD_NONE || e[i * n + j] == 0)
                continue;
            if (s->pass == 0) {
                size_t d = idx[i] > idx[j] ? idx[i] - idx[j] : idx[j] - idx[i];
                if (d > s->kd)
                    s->kd = d;
                continue;
            }
            /* off-diagonal pairs of a symmetric matrix: e(i,j) once */
            if (idx[i] == idx[j] && i != j) {
                if (ld_band_add(b, idx[i], idx[i], 2 * e[i * n + j]))
                    return LD_EINTERNAL;
            } else if (ld_band_add(b, idx[i], idx[j], e[i * n + j])) {
                return LD_EINTERNAL;
            }
        }
    }
    return LD_OK;
}

/* k [[1,-1],[-1,1]] between two unknowns (j may be LD_NONE: to ground). */
static int spring(ld_structure *s, int which, size_t i, size_t j, double k)
{
    if (k == 0)
        return LD_OK;
    size_t idx[2] = {i, j};
    double e[4] = {k, -k, -k, k};
    return ld_str_put(s, which, idx, 2, e);
}

/* Hermite beam element on (d1, r1, d2, r2), r = slope. */
static int beam(ld_structure *s, const size_t idx[4], double EI, double m, double h)
{
    double c = EI / (h * h * h), h2 = h * h;
    double k[16] = {12 * c,     6 * h * c,  -12 * c,    6 * h * c,  6 * h * c,  4 * h2 * c,
                    -6 * h * c, 2 * h2 * c, -12 * c,    -6 * h * c, 12 * c,     -6 * h * c,
                    6 * h * c,  2 * h2 * c, -6 * h * c, 4 * h2 * c};
    double q = m * h / 420;
    double M[16] = {156 * q,     22 * h * q, 54 * q,      -13 * h * q, 22 * h * q,  4 * h2 * q,
                    13 * h * q,  -3 * h2 * q, 54 * q,     13 * h * q,  156 * q,     -22 * h * q,
                    -13 * h * q, -3 * h2 * q, -22 * h * q, 4 * h2 * q};
    int rc = ld_str_put(s, 2, idx, 4, k);
    return rc ? rc : ld_str_put(s, 0, idx, 4, M);
}

/* Two-node rod (axial, torsion): stiffness k/h, mass m h / 6 [[2,1],[1,2]]. */
static int rod(ld_structure *s, size_t i, size_t j, double EA, double m, double h)
{
    size_t idx[2] = {i, j};
    double k[4] = {EA / h, -EA / h, -EA / h, EA / h};
    double M[4] = {m * h / 3, m * h / 6, m * h / 6, m * h / 3};
    int rc = ld_str_put(s, 2, idx, 2, k);
    return rc ? rc : ld_str_put(s, 0, idx, 2, M);
}

static size_t rdof(const ld_structure *s, size_t node, int rail, int c)
{
    size_t i = s->rail0[node] + (size_t)(RAIL_DOFS * rail + c);
    return s->fixed[i] ? LD_NONE : i;
}

/* Series combination of two complex supports at low frequency: stiffness
 * and the damping of d/d(i w) at w = 0. */
static void series(double k1, double c1, double k2, double c2, double *k, double *c)
{
    *k = k1 * k2 / (k1 + k2);
    *c = (c1 * k2 * k2 + c2 * k1 * k1) / ((k1 + k2) * (k1 + k2));
}

/* Semi-infinite beam (EI) on a Winkler foundation (kf, cf per length)
 * beyond the end node: energy EI b^3 (w^2 + (w + sign w'/b)^2), Hetenyi. */
static int beam_end(ld_structure *s, size_t iw, size_t ir, double sign, double EI, double kf,
                    double cf)
{
    double b = pow(kf / (4 * EI), 0.25);
    double k11 = 4 * EI * b * b * b, k12 = sign * 2 * EI * b * b, k22 = 2 * EI * b;
    size_t idx[2] = {iw, ir};
    double K[4] = {k11, k12, k12, k22};
    /* d/dk of k^(3/4), k^(1/2), k^(1/4) times c */
    double r = cf / kf;
    double C[4] = {0.75 * r * k11, 0.5 * r * k12, 0.5 * r * k12, 0.25 * r * k22};
    int rc = ld_str_put(s, 2, idx, 2, K);
    return rc ? rc : ld_str_put(s, 1, idx, 2, C);
}

static int ends(ld_structure *s)
{
    if (s->ends != 0)
        return LD_OK;
    double kv, cv, kl, cl;
    if (s->type == LD_STRUCT_BALLASTED) {
        series(s->kpv, s->cpv, s->kbv, s->cbv, &kv, &cv);
        series(s->kpl, s->cpl, s->kbl / 2, s->cbl / 2, &kl, &cl);
    } else {
        double area = s->a * s->sW / 2;
        series(s->kpv, s->cpv, s->kcv * area, s->ccv * area, &kv, &cv);
        series(s->kpl, s->cpl, s->kcl * area, s->ccl * area, &kl, &cl);
    }
    int rc = LD_OK;
    for (int e = 0; e < 2 && !rc; e++) {
        size_t node = e ? s->nnode - 1 : 0;
        double sign = e ? 1 : -1;
        for (int r = 0; r < 2 && !rc; r++) {
            rc = beam_end(s, rdof(s, node, r, RW), rdof(s, node, r, RSW), sign, s->E * s->Iv,
                          kv / s->a, cv / s->a);
            if (!rc)
                rc = beam_end(s, rdof(s, node, r, RV), rdof(s, node, r, RSV), sign, s->E * s->Il,
                              kl / s->a, cl / s->a);
            if (!rc)
                rc = spring(s, 2, rdof(s, node, r, RU), LD_NONE, sqrt(s->E * s->A * s->kpx / s->a));
            if (!rc)
                rc = spring(s, 2, rdof(s, node, r, RTX), LD_NONE, sqrt(s->G * s->J * s->kpt / s->a));
        }
    }
    return rc;
}

static int supports(ld_structure *s, size_t k)
{
    int rc = LD_OK;
    size_t sl = s->sleeper0[k];
    for (int r = 0; r < 2 && !rc; r++) {
        size_t w = rdof(s, k, r, RW), v = rdof(s, k, r, RV);
        if (!rc)
            rc = spring(s, 2, rdof(s, k, r, RU), LD_NONE, s->kpx);
        if (!rc)
            rc = spring(s, 2, rdof(s, k, r, RTX), LD_NONE, s->kpt);
        if (s->type == LD_STRUCT_BALLASTED) {
            size_t ws = sl + 1 + (size_t)r, vs = sl;
            rc = rc ? rc : spring(s, 2, w, ws, s->kpv);
            rc = rc ? rc : spring(s, 1, w, ws, s->cpv);
            rc = rc ? rc : spring(s, 2, v, vs, s->kpl);
            rc = rc ? rc : spring(s, 1, v, vs, s->cpl);
            rc = rc ? rc : spring(s, 2, ws, LD_NONE, s->kbv);
            rc = rc ? rc : spring(s, 1, ws, LD_NONE, s->cbv);
        } else {
            /* the fastener between the rail and the slab under the seat */
            double g[4], e[25], ce[25];
            size_t gi[4], idx[5];
            ld_str_slab_seat(s, r, g, gi);
            idx[0] = w;
            double vec[5] = {1, -g[0], -g[1], -g[2], -g[3]};
            for (int i = 0; i < 4; i++)
                idx[i + 1] = s->slab_out[k] + gi[i];
            for (int i = 0; i < 5; i++)
                for (int j = 0; j < 5; j++) {
                    e[5 * i + j] = s->kpv * vec[i] * vec[j];
                    ce[5 * i + j] = s->cpv * vec[i] * vec[j];
                }
            rc = rc ? rc : ld_str_put(s, 2, idx, 5, e);
            rc = rc ? rc : ld_str_put(s, 1, idx, 5, ce);
            rc = rc ? rc : spring(s, 2, v, s->slab_out[k] + SV, s->kpl);
            rc = rc ? rc : spring(s, 1, v, s->slab_out[k] + SV, s->cpl);
        }
    }
    if (!rc && s->type == LD_STRUCT_BALLASTED) {
        rc = spring(s, 2, sl, LD_NONE, s->kbl);
        rc = rc ? rc : spring(s, 1, sl, LD_NONE, s->cbl);
        /* rigid sleeper: heave (wR + wL)/2 and roll (wL - wR)/gauge */
        size_t vi[1] = {sl}, wi[2] = {sl + 1, sl + 2};
        double mv[1] = {s->ms}, q = s->ms / 4, p = s->Is / (s->gauge * s->gauge);
        double mw[4] = {q + p, q - p, q - p, q + p};
        rc = rc ? rc : ld_str_put(s, 0, vi, 1, mv);
        rc = rc ? rc : ld_str_put(s, 0, wi, 2, mw);
    }
    return rc;
}

static int assemble(ld_structure *s)
{
    int rc = LD_OK;
    double h = s->h, mIp = s->mr * s->Ip / s->A;
    for (size_t k = 0; k + 1 < s->nnode && !rc; k++) {
        for (int r = 0; r < 2 && !rc; r++) {
            size_t iv[4] = {rdof(s, k, r, RW), rdof(s, k, r, RSW), rdof(s, k + 1, r, RW),
                            rdof(s, k + 1, r, RSW)};
            size_t il[4] = {rdof(s, k, r, RV), rdof(s, k, r, RSV), rdof(s, k + 1, r, RV),
                            rdof(s, k + 1, r, RSV)};
            rc = beam(s, iv, s->E * s->Iv, s->mr, h);
            rc = rc ? rc : beam(s, il, s->E * s->Il, s->mr, h);
            rc = rc ? rc : rod(s, rdof(s, k, r, RU), rdof(s, k + 1, r, RU), s->E * s->A, s->mr, h);
            rc = rc ? rc : rod(s, rdof(s, k, r, RTX), rdof(s, k + 1, r, RTX), s->G * s->J, mIp, h);
        }
        if (!rc && s->type == LD_STRUCT_SLAB)
            rc = ld_str_slab_element(s, k);
    }
    for (size_t k = 0; k < s->nnode && !rc; k++)
        if (k % s->eps == 0)
            rc = supports(s, k);
    return rc ? rc : ends(s);
}

/* Node by node: rails, then the sleeper or the slab(s). */
static void number(ld_structure *s)
{
    size_t n = 0, P = s->nf * s->eps, off = s->eps / 2;
    for (size_t k = 0; k < s->nnode; k++) {
        s->rail0[k] = n;
        n += 2 * RAIL_DOFS;
        s->sleeper0[k] = s->slab_in[k] = s->slab_out[k] = LD_NONE;
        if (s->type == LD_STRUCT_BALLASTED && k % s->eps == 0) {
            s->sleeper0[k] = n;
            n += SLEEPER_DOFS;
        }
        if (s->type == LD_STRUCT_SLAB) {
            int joint = k > 0 && k + 1 < s->nnode && (k + P - off) % P == 0;
            if (k > 0) {
                s->slab_in[k] = n;
                n += SLAB_DOFS;
            }
            if (k + 1 < s->nnode) {
                if (joint || k == 0) {
                    s->slab_out[k] = n;
                    n += SLAB_DOFS;
                } else {
                    s->slab_out[k] = s->slab_in[k];
                }
            }
            if (k + 1 == s->nnode)
                s->slab_out[k] = s->slab_in[k];
        }
    }
    s->ndof = n;
}

static double num(const ld_params *p, const char *key)
{
    return ld_params_num(p, key);
}

/* The matrices' nonzeros kept compressed for the products. */
static int compress(ld_structure *s)
{
    int rc = ld_band_compress(s->M);
    if (!rc)
        rc = ld_band_compress(s->C);
    if (!rc)
        rc = ld_band_compress(s->K);
    return rc;
}

ld_structure *ld_structure_from_params(const ld_params *p)
{
    ld_structure_type type = ld_structure_type_of(p);
    if (type == LD_STRUCT_RIGID) {
        ld_params_error(p, "structure.type", "rigid track has no structure to "
                                             "model (set ballasted or slab)");
        return NULL;
    }
    double L = num(p, "structure.length"), a = num(p, "structure.support_spacing");
    size_t eps = (size_t)num(p, "structure.elements_per_span");
    double ns = floor(L / a + 0.5);
    if (ns < 2 || fabs(ns * a - L) > 1e-9 * L) {
        ld_params_error(p, "structure.length",
                        "%g m is not a whole number (>= 2) of spans of %g m", L, a);
        return NULL;
    }
    if (type == LD_STRUCT_SLAB && eps % 2) {
        ld_params_error(p, "structure.elements_per_span",
                        "slab track needs an even number (slab "
                        "joints are at mid-span), got %zu", eps);
        return NULL;
    }
    ld_structure *s = calloc(1, sizeof *s);
    if (!s) {
        ld_error(LD_ENOMEM, "structure: out of memory");
        return NULL;
    }
    s->type = type;
    s->ends = ld_params_choice(p, "structure.ends");
    s->nspan = (size_t)ns;
    s->eps = eps;
    s->nnode = s->nspan * eps + 1;
    s->a = a;
    s->h = a / (double)eps;
    s->L = ns * a;
    s->gauge = num(p, "track.rail_spacing");
    s->E = num(p, "structure.rail_E");
    s->G = num(p, "structure.rail_G");
    s->mr = num(p, "structure.rail_mass");
    s->A = num(p, "structure.rail_area");
    s->Iv = num(p, "structure.rail_Iv");
    s->Il = num(p, "structure.rail_Il");
    s->J = num(p, "structure.rail_J");
    s->Ip = num(p, "structure.rail_Ip");
    s->kpv = num(p, "structure.pad_kv");
    s->cpv = num(p, "structure.pad_cv");
    s->kpl = num(p, "structure.pad_kl");
    s->cpl = num(p, "structure.pad_cl");
    s->kpx = num(p, "structure.pad_kx");
    s->kpt = num(p, "structure.pad_kt");
    s->ms = num(p, "structure.sleeper_mass");
    s->Is = num(p, "structure.sleeper_roll_inertia");
    s->kbv = num(p, "structure.ballast_kv");
    s->cbv = num(p, "structure.ballast_cv");
    s->kbl = num(p, "structure.ballast_kl");
    s->cbl = num(p, "structure.ballast_cl");
    s->sE = num(p, "structure.slab_E");
    s->snu = num(p, "structure.slab_nu");
    s->srho = num(p, "structure.slab_density");
    s->sW = num(p, "structure.slab_width");
    s->st = num(p, "structure.slab_thickness");
    s->nf = (size_t)num(p, "structure.fasteners_per_slab");
    s->kcv = num(p, "structure.cam_E") / num(p, "structure.cam_thickness");
    s->ccv = num(p, "structure.cam_cv");
    s->kcl = num(p, "structure.cam_kl");
    s->ccl = num(p, "structure.cam_cl");
    if (type == LD_STRUCT_SLAB && !(s->gauge < s->sW)) {
        ld_params_error(p, "structure.slab_width",
                        "%g m does not reach the rail seats (track.rail_spacing "
                        "%g m)", s->sW, s->gauge);
        ld_structure_free(s);
        return NULL;
    }
    size_t nn = s->nnode;
    s->rail0 = malloc(nn * sizeof *s->rail0);
    s->sleeper0 = malloc(nn * sizeof *s->sleeper0);
    s->slab_in = malloc(nn * sizeof *s->slab_in);
    s->slab_out = malloc(nn * sizeof *s->slab_out);
    if (!s->rail0 || !s->sleeper0 || !s->slab_in || !s->slab_out)
        goto nomem;
    number(s);
    s->fixed = calloc(s->ndof, 1);
    if (!s->fixed)
        goto nomem;
    if (s->ends == 2)
        for (int e = 0; e < 2; e++)
            for (size_t i = 0; i < 2 * RAIL_DOFS; i++)
                s->fixed[s->rail0[e ? nn - 1 : 0] + i] = 1;
    s->pass = 0;
    s->kd = 0;
    if (assemble(s))
        goto fail;
    s->M = ld_band_alloc(s->ndof, s->kd);
    s->C = ld_band_alloc(s->ndof, s->kd);
    s->K = ld_band_alloc(s->ndof, s->kd);
    s->chol = ld_band_chol_alloc(s->ndof, s->kd);
    if (!s->M || !s->C || !s->K || !s->chol)
        goto nomem;
    s->pass = 1;
    if (assemble(s))
        goto fail;
    /* fixed unknowns decoupled: u stays 0 under any load kept off them */
    for (size_t i = 0; i < s->ndof; i++)
        if (s->fixed[i]) {
            ld_band_constrain(s->M, i, 1);
            ld_band_constrain(s->C, i, 0);
            ld_band_constrain(s->K, i, 1e30);
        }
    if (compress(s))
        goto fail;
    return s;
nomem:
    ld_error(LD_ENOMEM, "structure: out of memory (%zu unknowns)", s->ndof);
fail:
    ld_structure_free(s);
    return NULL;
}

size_t ld_structure_ndof(const ld_structure *s)
{
    return s->ndof;
}
size_t ld_structure_nnodes(const ld_structure *s)
{
    return s->nnode;
}
double ld_structure_node_x(const ld_structure *s, size_t node)
{
    return node + 1 == s->nnode ? s->L : (double)node * s->h;
}
double ld_structure_length(const ld_structure *s)
{
    return s->L;
}
double ld_structure_spacing(const ld_structure *s)
{
    return s->a;
}
int ld_structure_is_support(const ld_structure *s, size_t node)
{
    return node < s->nnode && node % s->eps == 0;
}
const ld_band *ld_structure_mass(const ld_structure *s)
{
    return s->M;
}
const ld_band *ld_structure_damping(const ld_structure *s)
{
    return s->C;
}
const ld_band *ld_structure_stiffness(const ld_structure *s)
{
    return s->K;
}

void ld_structure_shape(const ld_structure *s, double x, int rail, int dir, int deriv,
                        size_t idx[4], double N[4])
{
    double h = s->h, q = x / h;
    size_t e = q <= 0 ? 0 : (size_t)q;
    if (e + 1 >= s->nnode)
        e = s->nnode - 2;
    double t = q - (double)e; /* 0..1 in element e */
    int cd = dir == LD_DIR_VERTICAL ? RW : RV, cr = dir == LD_DIR_VERTICAL ? RSW : RSV;
    size_t b0 = s->rail0[e] + (size_t)(RAIL_DOFS * rail), b1 = s->rail0[e + 1] + (size_t)(RAIL_DOFS * rail);
    idx[0] = b0 + (size_t)cd;
    idx[1] = b0 + (size_t)cr;
    idx[2] = b1 + (size_t)cd;
    idx[3] = b1 + (size_t)cr;
    ld_str_herm(t, h, deriv, N);
    for (int i = 0; i < 4; i++)
        if (s->fixed[idx[i]])
            N[i] = 0;
}

double ld_structure_rail(const ld_structure *s, const double *u, double x, int rail, int dir,
                         int deriv)
{
    size_t idx[4];
    double N[4], w = 0;
    ld_structure_shape(s, x, rail, dir, deriv, idx, N);
    for (int i = 0; i < 4; i++)
        w += N[i] * u[idx[i]];
    return w;
}

double ld_structure_moment(const ld_structure *s, const double *u, double x, int rail, int dir)
{
    double EI = s->E * (dir == LD_DIR_VERTICAL ? s->Iv : s->Il);
    return -EI * ld_structure_rail(s, u, x, rail, dir, 2);
}

void ld_structure_add_force(const ld_structure *s, double *f, double x, int rail, int dir, double F)
{
    size_t idx[4];
    double N[4];
    ld_structure_shape(s, x, rail, dir, 0, idx, N);
    for (int i = 0; i < 4; i++)
        f[idx[i]] += F * N[i];
}

double ld_structure_support_disp(const ld_structure *s, const double *u, size_t node, int rail,
                                 int dir)
{
    if (!ld_structure_is_support(s, node))
        return NAN;
    if (dir == LD_DIR_VERTICAL) {
        if (s->type == LD_STRUCT_BALLASTED)
            return u[s->sleeper0[node] + 1 + (size_t)rail];
        double g[4], below = 0;
        size_t gi[4];
        ld_str_slab_seat(s, rail, g, gi);
        for (int i = 0; i < 4; i++)
            below += g[i] * u[s->slab_out[node] + gi[i]];
        return below;
    }
    return s->type == LD_STRUCT_BALLASTED ? u[s->sleeper0[node]] : u[s->slab_out[node] + SV];
}

double ld_structure_pad_force(const ld_structure *s, const double *u, size_t node, int rail, int dir)
{
    if (!ld_structure_is_support(s, node))
        return NAN;
    size_t b = s->rail0[node] + (size_t)(RAIL_DOFS * rail);
    double below = ld_structure_support_disp(s, u, node, rail, dir);
    if (dir == LD_DIR_VERTICAL)
        return s->kpv * (u[b + RW] - below);
    return s->kpl * (u[b + RV] - below);
}

int ld_structure_add_point(ld_structure *s, double x, int rail, int dir, double m, double c,
                           double k)
{
    size_t idx[4];
    double N[4], e[16];
    ld_structure_shape(s, x, rail, dir, 0, idx, N);
    const double val[3] = {m, c, k};
    for (int w = 0; w < 3; w++) {
        if (val[w] == 0)
            continue;
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++)
                e[4 * i + j] = val[w] * N[i] * N[j];
        if (ld_str_put(s, w, idx, 4, e))
            return LD_EINTERNAL;
    }
    s->fc_valid = 0;
    return compress(s);
}
