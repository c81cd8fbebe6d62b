/* The coupled train-track model: construction, wheel positions, loads,
 * the time loop and its samples (see ld_tt.h). */
#include "ld_tt.h"
#include "ld_error.h"
#include "ld_tt_impl.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define GRAV 9.80665

static const char *const probe_names[LD_TT_NPROBE] = {
    "probe_rail_vR", "probe_rail_vL", "probe_rail_wR", "probe_rail_wL", "probe_rail_avR",
    "probe_rail_avL", "probe_rail_awR", "probe_rail_awL", "probe_sup_vR", "probe_sup_vL",
    "probe_sup_wR", "probe_sup_wL", "probe_sup_avR", "probe_sup_avL", "probe_sup_awR",
    "probe_sup_awL", "probe_pad_vR", "probe_pad_vL", "probe_pad_wR", "probe_pad_wL"};

const char *const *ld_tt_probe_names(void)
{
    return probe_names;
}

void ld_tt_free(ld_tt *tt)
{
    if (!tt)
        return;
    tt_solve_free(tt);
    tt_vehicle_free(&tt->veh);
    free(tt->ws);
    free(tt->pos);
    free(tt->known);
    free(tt->smp);
    free(tt->body_az);
    free(tt->connf);
    free(tt->uE);
    free(tt->uX);
    ld_irreg_free(tt->irreg);
    ld_virreg_free(tt->virreg);
    ld_hunt_free(tt->hunt);
    ld_structure_free(tt->s);
    ld_train_free(tt->train);
    ld_params_free(tt->p);
    free(tt);
}

/* Rail W at the structure's end x under a unit wheelset load there
 * (1 N on each rail): the ground level of wheels off the structure. */
static int end_flexibility(ld_tt *tt, double x, double *f, double **uout)
{
    double *u = calloc(tt->nt, sizeof *u);
    if (!u)
        return ld_error(LD_ENOMEM, "coupled: out of memory");
    ld_structure_add_force(tt->s, u, x, LD_RAIL_RIGHT, LD_DIR_VERTICAL, 1);
    ld_structure_add_force(tt->s, u, x, LD_RAIL_LEFT, LD_DIR_VERTICAL, 1);
    int rc = ld_structure_static(tt->s, u);
    if (!rc)
        *f = ld_structure_rail(tt->s, u, x, LD_RAIL_RIGHT, LD_DIR_VERTICAL, 0);
    *uout = u;
    return rc;
}

static void hunt_wave(void *ctx, double t, size_t bogie, double *y, double *v, double *a)
{
    ld_hunt_eval(ctx, t, bogie, y, v, a);
}

ld_tt *ld_tt_from_params(const ld_params *p)
{
    ld_tt *tt = calloc(1, sizeof *tt);
    if (!tt) {
        ld_error(LD_ENOMEM, "coupled: out of memory");
        return NULL;
    }
    int rc = LD_OK;
    if (!(tt->p = ld_params_dup(p))) {
        rc = ld_error(LD_ENOMEM, "coupled: out of memory");
        goto fail;
    }
    if (ld_params_num(p, "track.radius") != 0 || ld_params_num(p, "track.cant") != 0) {
        rc = ld_params_error(p, "track.radius",
                             "structure.coupling = seed runs on straight track only (track.radius "
                             "= 0, track.cant = 0): its set-in-right-position coupling has no creep "
                             "or flange forces to steer a train round a curve; use "
                             "structure.coupling = contact");
        goto fail;
    }
    tt->coupling = ld_params_choice(p, "structure.coupling");
    if (tt->coupling != 0) {
        rc = ld_params_error(p, "structure.coupling",
                             "structure.coupling = contact runs through ld_ttc (ld_tt_contact.h), not ld_tt");
        goto fail;
    }
    if (!(tt->train = ld_train_alloc(p, NULL)) || !(tt->s = ld_structure_from_params(p))) {
        rc = LD_EINPUT;
        goto fail;
    }
    if ((rc = ld_so_scheme_from_params(p, &tt->scheme)))
        goto fail;
    tt->V = ld_train_speed(tt->train);
    tt->dt = ld_params_num(p, "integrator.track_dt");
    tt->L = ld_structure_length(tt->s);
    tt->end_zone = ld_params_num(p, "structure.end_zone");
    if (2 * tt->end_zone >= tt->L) {
        rc = ld_params_error(p, "structure.end_zone",
                             "2 x %g m leaves nothing of the structure (length %g m) to --summary",
                             tt->end_zone, tt->L);
        goto fail;
    }
    tt->b0 = ld_params_num(p, "track.rail_spacing") / 2;
    tt->nt = ld_structure_ndof(tt->s);
    tt->kd = ld_band_kd(ld_structure_stiffness(tt->s));
    if (!(tt->irreg = ld_irreg_from_params(p, tt->L + ld_train_tail(tt->train) + 200))) {
        rc = LD_EINPUT;
        goto fail;
    }
    if (!(tt->virreg = ld_virreg_from_params(p, tt->L + ld_train_tail(tt->train) + 200)) ||
        !(tt->hunt = ld_hunt_from_params(p))) {
        rc = LD_EINPUT;
        goto fail;
    }
    if ((rc = tt_vehicle_build(tt)))
        goto fail;
    tt->nv = tt->veh.nv;
    tt->n = tt->nt + tt->nv;
    size_t nc = tt->veh.ncars;
    tt->pos = calloc(tt->nws, sizeof *tt->pos);
    tt->known = calloc(tt->nv, 1);
    tt->smp = calloc(nc, sizeof *tt->smp);
    tt->body_az = calloc(2 * nc, sizeof *tt->body_az);
    tt->connf = calloc(3 * nc, sizeof *tt->connf);
    if (!tt->pos || !tt->known || !tt->smp || !tt->body_az || !tt->connf) {
        rc = ld_error(LD_ENOMEM, "coupled: out of memory");
        goto fail;
    }
    if ((rc = tt_solve_alloc(tt)))
        goto fail;
    if ((rc = end_flexibility(tt, 0, &tt->fE, &tt->uE)) ||
        (rc = end_flexibility(tt, tt->L, &tt->fX, &tt->uX)))
        goto fail;
    /* the probe: the support node nearest structure.probe_x (-1: the middle) */
    if ((rc = ld_tt_probe_at(p, tt->s, &tt->probe_node, &tt->probe_x)))
        goto fail;
    if (ld_hunt_active(tt->hunt)) {
        /* the bogie centres behind the first, for the wave's delay */
        size_t nb = 2 * nc;
        double *xb = calloc(nb, sizeof *xb);
        if (!xb) {
            rc = ld_error(LD_ENOMEM, "coupled: out of memory");
            goto fail;
        }
        for (size_t b = 0; b < nb; b++)
            xb[b] = 0.5 * (tt->ws[2 * b].off + tt->ws[2 * b + 1].off) -
                    0.5 * (tt->ws[0].off + tt->ws[1].off);
        rc = ld_hunt_set_layout(tt->hunt, nb, xb);
        free(xb);
        if (rc)
            goto fail;
        ld_tt_prescribe_bogies(tt, hunt_wave, tt->hunt);
    }
    return tt;
fail:
    (void)rc;
    ld_tt_free(tt);
    return NULL;
}

const ld_train *ld_tt_train(const ld_tt *tt) { return tt->train; }
const ld_structure *ld_tt_structure(const ld_tt *tt) { return tt->s; }
size_t ld_tt_nunknowns(const ld_tt *tt) { return tt->n; }
size_t ld_tt_nwheelsets(const ld_tt *tt) { return tt->nws; }
double ld_tt_dt(const ld_tt *tt) { return tt->dt; }
double ld_tt_speed(const ld_tt *tt) { return tt->V; }
double ld_tt_probe_x(const ld_tt *tt) { return tt->probe_x; }
double ld_tt_wheel_load(const ld_tt *tt, size_t car) { return tt->veh.Q0[car]; }
double ld_tt_end_zone(const ld_tt *tt) { return tt->end_zone; }
size_t ld_tt_car_offset(const ld_tt *tt, size_t car) { return tt->nt + TT_CAR * car; }

void ld_tt_prescribe_bogies(ld_tt *tt, ld_tt_bogie_fn fn, void *ctx)
{
    tt->pfn = fn;
    tt->pctx = ctx;
    for (size_t c = 0; c < tt->veh.ncars; c++)
        for (size_t j = 0; j < 2; j++)
            tt->known[TT_CAR * c + TT_BOGIE + TT_NB * j] = fn != NULL;
    tt->cvalid = 0;
    tt->mk_valid = 0;
}

/* ---- positions, irregularities, loads ----------------------------------------- */

void tt_place(ld_tt *tt, double s_lead)
{
    for (size_t i = 0; i < tt->nws; i++) {
        tt_pos *ps = &tt->pos[i];
        ps->x = s_lead - tt->ws[i].off;
        ps->on = ps->x >= 0 && ps->x <= tt->L;
        if (!ps->on)
            continue;
        const int rail[4] = {LD_RAIL_RIGHT, LD_RAIL_LEFT, LD_RAIL_RIGHT, LD_RAIL_LEFT};
        const int dir[4] = {LD_DIR_VERTICAL, LD_DIR_VERTICAL, LD_DIR_LATERAL, LD_DIR_LATERAL};
        for (int a = 0; a < 4; a++) {
            ld_structure_shape(tt->s, ps->x, rail[a], dir[a], 0, ps->idx[a], ps->N[a]);
            size_t p = (size_t)-1;
            for (int t = 0; t < 4; t++) {
                ps->pidx[a][t] = tt->perm[ps->idx[a][t]];
                if (ps->pidx[a][t] < p)
                    p = ps->pidx[a][t];
            }
            ps->pa[a] = p;
        }
    }
}

/* The lateral irregularity w (m) at x and its first two path derivatives
 * (the second by a central difference of the first). */
static void lat_irreg(const ld_tt *tt, double x, double *w, double *w1, double *w2)
{
    const double h = 1e-3;
    double a, b, da, db;
    ld_irreg_eval(tt->irreg, x, w, w1);
    ld_irreg_eval(tt->irreg, x + h, &a, &da);
    ld_irreg_eval(tt->irreg, x - h, &b, &db);
    *w2 = (da - db) / (2 * h);
}

/* The vertical irregularity (+ down) of rail r at x and its first two
 * path derivatives. */
static void vert_irreg(const ld_tt *tt, double x, int r, double *z, double *z1, double *z2)
{
    const double h = 1e-3;
    double a, b, da, db;
    ld_virreg_eval(tt->virreg, x, r, z, z1);
    ld_virreg_eval(tt->virreg, x + h, r, &a, &da);
    ld_virreg_eval(tt->virreg, x - h, r, &b, &db);
    *z2 = (da - db) / (2 * h);
}

void tt_irreg(const ld_tt *tt, double x, double w[3], double wd[3], double wdd[3])
{
    double y, y1, y2, z[2], z1[2], z2[2], V = tt->V;
    lat_irreg(tt, x, &y, &y1, &y2);
    for (int r = 0; r < 2; r++)
        vert_irreg(tt, x, r ? LD_RAIL_LEFT : LD_RAIL_RIGHT, &z[r], &z1[r], &z2[r]);
    /* wheelset lateral y, heave (+ up) -(zR + zL)/2, roll (zR - zL)/(2 b0) */
    w[0] = y;
    wd[0] = V * y1;
    wdd[0] = V * V * y2;
    w[1] = -0.5 * (z[0] + z[1]);
    wd[1] = -0.5 * V * (z1[0] + z1[1]);
    wdd[1] = -0.5 * V * V * (z2[0] + z2[1]);
    w[2] = 0.5 * (z[0] - z[1]) / tt->b0;
    wd[2] = 0.5 * V * (z1[0] - z1[1]) / tt->b0;
    wdd[2] = 0.5 * V * V * (z2[0] - z2[1]) / tt->b0;
}

/* The wheel points' ground level off the structure. */
static void ground(const ld_tt *tt, const tt_ws *w, double x, double g[TT_G])
{
    double f = x < 0 ? tt->fE : tt->fX;
    g[0] = g[1] = f * w->Q0;
    g[2] = g[3] = 0;
}

/* x8 = (bogie q, wheelset w) from the wheel points and the irregularity. */
static void wheelset_of(const ld_tt *tt, const double g[TT_G], const double wi[3], double w[3])
{
    w[0] = 0.5 * (g[2] + g[3]) + wi[0];
    w[1] = -0.5 * (g[0] + g[1]) + wi[1];
    w[2] = 0.5 * (g[0] - g[1]) / tt->b0 + wi[2];
}

/* g-forces of wheelset forces F (y, z, roll): T^T F. */
static void to_g(const ld_tt *tt, const double F[3], double fg[TT_G])
{
    fg[0] = -0.5 * F[1] + 0.5 * F[2] / tt->b0;
    fg[1] = -0.5 * F[1] - 0.5 * F[2] / tt->b0;
    fg[2] = fg[3] = 0.5 * F[0];
}

/* The prescribed motion of bogie b at t (zero without a prescription). */
static void known_at(const ld_tt *tt, double t, size_t b, double *y, double *v, double *a)
{
    *y = *v = *a = 0;
    if (tt->pfn)
        tt->pfn(tt->pctx, t, b, y, v, a);
    if (tt->quasi)
        *v = *a = 0;
}

int tt_load(void *ctx, double t, double *f)
{
    ld_tt *tt = ctx;
    size_t nt = tt->nt, nv = tt->nv;
    double *fv = f + nt, s_lead = tt->s0 + tt->V * t;
    memset(f, 0, tt->n * sizeof *f);
    /* known unknowns: a + u of the prescription; their coupling to the rest */
    if (tt->pfn)
        for (size_t b = 0; b < 2 * tt->veh.ncars; b++) {
            double y, v, a;
            known_at(tt, t, b, &y, &v, &a);
            size_t k = TT_CAR * (b / 2) + TT_BOGIE + TT_NB * (b % 2);
            fv[k] = a + y;
            for (size_t r = 0; r < nv; r++)
                if (!tt->known[r])
                    fv[r] -= tt->veh.M[r * nv + k] * a + tt->veh.C[r * nv + k] * v +
                             tt->veh.K[r * nv + k] * y;
        }
    for (size_t i = 0; i < tt->nws; i++) {
        const tt_ws *w = &tt->ws[i];
        double x = s_lead - w->off, wi[3], wd[3], wdd[3];
        tt_irreg(tt, x, wi, wd, wdd);
        if (tt->quasi)
            for (int j = 0; j < 3; j++)
                wd[j] = wdd[j] = 0;
        int on = x >= 0 && x <= tt->L;
        double wt[3];
        if (on) {
            memcpy(wt, wi, sizeof wt);
        } else {
            double g[TT_G];
            ground(tt, w, x, g);
            wheelset_of(tt, g, wi, wt);
        }
        /* the bogie's unknowns: the primaries' pull of the irregularity */
        for (size_t b = 0; b < 5; b++) {
            if (tt->known[w->vb + b])
                continue;
            double s = 0;
            for (size_t j = 0; j < 3; j++)
                s += w->K8[b * 8 + 5 + j] * wt[j] + w->C8[b * 8 + 5 + j] * wd[j];
            fv[w->vb + b] -= s;
        }
        if (!on) {
            /* a wheel beyond an end loads the end as it would load the
             * semi-infinite track there: its static load times the
             * structure's own influence line from that end at its distance */
            double d = x < 0 ? -x : x - tt->L, xe = x < 0 ? 0 : tt->L;
            if (d < tt->L) {
                const double *ue = x < 0 ? tt->uE : tt->uX;
                double fe = x < 0 ? tt->fE : tt->fX;
                double eta = ld_structure_rail(tt->s, ue, x < 0 ? d : tt->L - d, LD_RAIL_RIGHT,
                                               LD_DIR_VERTICAL, 0) / fe;
                ld_structure_add_force(tt->s, f, xe, LD_RAIL_RIGHT, LD_DIR_VERTICAL, w->Q0 * eta);
                ld_structure_add_force(tt->s, f, xe, LD_RAIL_LEFT, LD_DIR_VERTICAL, w->Q0 * eta);
            }
            continue;
        }
        double F[3], fg[TT_G];
        for (size_t j = 0; j < 3; j++) {
            F[j] = w->Mw[j] * wdd[j];
            for (size_t q = 0; q < 3; q++)
                F[j] += w->K8[(5 + j) * 8 + 5 + q] * wi[q] + w->C8[(5 + j) * 8 + 5 + q] * wd[q];
        }
        to_g(tt, F, fg);
        fg[0] = w->Q0 - fg[0];
        fg[1] = w->Q0 - fg[1];
        fg[2] = -fg[2];
        fg[3] = -fg[3];
        if (tt->known[w->vb]) {
            double y, v, a;
            known_at(tt, t, w->bogie, &y, &v, &a);
            for (int c = 0; c < TT_G; c++)
                fg[c] -= w->Ek[5 * c] * y + w->Ec[5 * c] * v;
        }
        const int rail[4] = {LD_RAIL_RIGHT, LD_RAIL_LEFT, LD_RAIL_RIGHT, LD_RAIL_LEFT};
        const int dir[4] = {LD_DIR_VERTICAL, LD_DIR_VERTICAL, LD_DIR_LATERAL, LD_DIR_LATERAL};
        if (tt->so && !tt->quasi) {
            /* the convective parts of the wheel's rates (the wheel moves along the
             * deflected rail): g' = V W_x, g'' = 2 V W_xt + V^2 W_xx, from the
             * state at the last step carried to t */
            const double *u = ld_so_u(tt->so), *v = ld_so_v(tt->so), *ac = ld_so_a(tt->so);
            double tau = t - ld_so_time(tt->so), cv[TT_G], ca[TT_G], V = tt->V;
            for (int c = 0; c < TT_G; c++) {
                size_t idx[4];
                double N1[4], N2[4], u1 = 0, v1 = 0, u2 = 0;
                ld_structure_shape(tt->s, x, rail[c], dir[c], 1, idx, N1);
                ld_structure_shape(tt->s, x, rail[c], dir[c], 2, idx, N2);
                for (int q = 0; q < 4; q++) {
                    size_t j = idx[q];
                    double up = u[j] + tau * v[j] + 0.5 * tau * tau * ac[j], vp = v[j] + tau * ac[j];
                    u1 += N1[q] * up;
                    v1 += N1[q] * vp;
                    u2 += N2[q] * up;
                }
                cv[c] = V * u1;
                ca[c] = 2 * V * v1 + V * V * u2;
            }
            for (int c = 0; c < TT_G; c++)
                for (int q = 0; q < TT_G; q++)
                    fg[c] -= w->Dm[4 * c + q] * ca[q] + w->Dc[4 * c + q] * cv[q];
            for (size_t b = 0; b < 5; b++)
                if (!tt->known[w->vb + b])
                    for (int c = 0; c < TT_G; c++)
                        fv[w->vb + b] -= w->Ec[5 * c + (int)b] * cv[c];
        }
        for (int c = 0; c < TT_G; c++)
            ld_structure_add_force(tt->s, f, x, rail[c], dir[c], fg[c]);
    }
    return LD_OK;
}

/* The wheel points under wheelset i at x, their rates and accelerations
 * with the convective parts (V W_x; 2 V W_xt + V^2 W_xx); on the ground
 * when the wheelset is not on the structure (on = 0). */
static void points(const ld_tt *tt, const tt_ws *w, int on, double x, const double *u,
                   const double *v, const double *a, double g[TT_G], double gd[TT_G],
                   double gdd[TT_G])
{
    if (!on) {
        ground(tt, w, x, g);
        memset(gd, 0, TT_G * sizeof *gd);
        memset(gdd, 0, TT_G * sizeof *gdd);
        return;
    }
    const int rail[4] = {LD_RAIL_RIGHT, LD_RAIL_LEFT, LD_RAIL_RIGHT, LD_RAIL_LEFT};
    const int dir[4] = {LD_DIR_VERTICAL, LD_DIR_VERTICAL, LD_DIR_LATERAL, LD_DIR_LATERAL};
    double V = tt->quasi ? 0 : tt->V;
    for (int c = 0; c < TT_G; c++) {
        const ld_structure *s = tt->s;
        g[c] = ld_structure_rail(s, u, x, rail[c], dir[c], 0);
        gd[c] = ld_structure_rail(s, v, x, rail[c], dir[c], 0) +
                V * ld_structure_rail(s, u, x, rail[c], dir[c], 1);
        gdd[c] = ld_structure_rail(s, a, x, rail[c], dir[c], 0) +
                 2 * V * ld_structure_rail(s, v, x, rail[c], dir[c], 1) +
                 V * V * ld_structure_rail(s, u, x, rail[c], dir[c], 2);
    }
}

/* ---- static equilibrium, samples, the run ----------------------------------- */

static int solve_static(ld_tt *tt, double s0, double *u)
{
    ld_so_system sys;
    tt_system(tt, &sys);
    tt->s0 = s0;
    tt_place(tt, s0);
    tt->quasi = 1;
    int rc = tt_load(tt, 0, u);
    tt->quasi = 0;
    if (!rc)
        rc = sys.factor(tt, 0, 0, 1);
    if (!rc)
        rc = sys.solve(tt, u);
    return rc;
}

/* Wheel forces on the rails of wheelset i (T^T of the wheelset's force on
 * them: static load, primaries, inertia): Q right, Q left (+ down), lateral
 * right, left (+ left). */
static void wheel_forces(const ld_tt *tt, size_t i, double t, const double *u, const double *v,
                         const double *a, double lam[TT_G], double wpos[3])
{
    const tt_ws *w = &tt->ws[i];
    double x = tt->s0 + tt->V * t - w->off, g[TT_G], gd[TT_G], gdd[TT_G];
    double wi[3], wid[3], widd[3], ww[3], wd[3], wdd[3];
    /* on the structure as in the matrices of the step that gave u, v, a
     * (placed at the collocation time t + (theta - 1) dt of Wilson-theta):
     * a wheel just past an end is still or already on it there, and the
     * rail's motion at the end without the wheel's mass is not the wheel's */
    int on = tt->pos[i].on;
    double xr = on ? fmin(fmax(x, 0), tt->L) : x;
    points(tt, w, on, xr, u, v, a, g, gd, gdd);
    tt_irreg(tt, x, wi, wid, widd);
    wheelset_of(tt, g, wi, ww);
    wheelset_of(tt, gd, wid, wd);
    wheelset_of(tt, gdd, widd, wdd);
    const double *qb = u + tt->nt + w->vb, *qbd = v + tt->nt + w->vb;
    double F[3];
    for (size_t j = 0; j < 3; j++) {
        double s = 0;
        for (size_t b = 0; b < 5; b++)
            s += w->K8[(5 + j) * 8 + b] * qb[b] + w->C8[(5 + j) * 8 + b] * qbd[b];
        for (size_t q = 0; q < 3; q++)
            s += w->K8[(5 + j) * 8 + 5 + q] * ww[q] + w->C8[(5 + j) * 8 + 5 + q] * wd[q];
        F[j] = -s - w->Mw[j] * wdd[j];
    }
    F[1] -= 2 * w->Q0;
    to_g(tt, F, lam);
    memcpy(wpos, ww, sizeof ww);
}

int ld_tt_static(ld_tt *tt, double s0, double *u, double *Q)
{
    int rc = solve_static(tt, s0, u);
    if (rc || !Q)
        return rc;
    double *z = tt->tmpt; /* zero rates */
    memset(z, 0, tt->nt * sizeof *z);
    double *zz = calloc(tt->n, sizeof *zz);
    if (!zz)
        return ld_error(LD_ENOMEM, "coupled: out of memory");
    tt->quasi = 1;
    for (size_t i = 0; i < tt->nws; i++) {
        double lam[TT_G], wp[3];
        wheel_forces(tt, i, 0, u, zz, zz, lam, wp);
        Q[2 * i] = lam[1];
        Q[2 * i + 1] = lam[0];
    }
    tt->quasi = 0;
    free(zz);
    return LD_OK;
}

static void fill_sample(ld_tt *tt, double t, const double *u, const double *v, const double *a,
                        ld_tt_sample *smp)
{
    size_t nt = tt->nt, nc = tt->veh.ncars;
    double s_lead = tt->s0 + tt->V * t;
    for (size_t c = 0; c < nc; c++) {
        ld_vehicle_sample *S = &tt->smp[c];
        memset(S, 0, sizeof *S);
        S->t = t;
        S->s = s_lead - tt->ws[4 * c].off;
        double wi[3], wd[3], wdd[3];
        tt_irreg(tt, S->s, wi, wd, wdd);
        S->w1 = wi[0];
        for (size_t k = 0; k < 4; k++) {
            size_t i = 4 * c + k;
            double lam[TT_G], wp[3];
            wheel_forces(tt, i, t, u, v, a, lam, wp);
            S->ws_y[k] = wp[0];
            /* wheel 0 left, 1 right; Y + towards the field side */
            S->Q[k][0] = lam[1];
            S->Q[k][1] = lam[0];
            S->Y[k][0] = lam[3];
            S->Y[k][1] = -lam[2];
            S->H[k] = lam[2] + lam[3];
            for (int side = 0; side < 2; side++) {
                S->YQ[k][side] = S->Y[k][side] / S->Q[k][side];
                S->dQQ[k][side] = (tt->ws[i].Q0 - S->Q[k][side]) / tt->ws[i].Q0;
                if (S->Q[k][side] <= 0)
                    S->flags[k][side] |= LD_VEHICLE_LIFT;
            }
        }
        const double *q = u + nt + TT_CAR * c, *qdd = a + nt + TT_CAR * c;
        double L = tt->veh.L[c], hf = tt->veh.hf[c], hc = tt->veh.hc[c];
        for (int j = 0; j < 2; j++) {
            double xj = j ? -L : L;
            const double *b = q + TT_BOGIE + TT_NB * j, *bdd = qdd + TT_BOGIE + TT_NB * j;
            const double *B = q + TT_BODY, *Bdd = qdd + TT_BODY;
            S->bogie_ay[j] = bdd[LD_TT_Y] + GRAV * b[LD_TT_ROLL];
            S->body_ay[j] = Bdd[LD_TT_Y] + Bdd[LD_TT_YAW] * xj - Bdd[LD_TT_ROLL] * (hf - hc) +
                            GRAV * B[LD_TT_ROLL];
            tt->body_az[2 * c + (size_t)j] = Bdd[LD_TT_Z] - Bdd[LD_TT_PITCH] * xj;
            S->rel_y[1 + j] = b[LD_TT_Y];
            S->rel_roll[1 + j] = b[LD_TT_ROLL];
        }
        S->rel_y[0] = q[TT_BODY + LD_TT_Y];
        S->rel_roll[0] = q[TT_BODY + LD_TT_ROLL];
    }
    /* connections: force on the rear body at the coupler */
    for (size_t j = 0; j + 1 < nc; j++) {
        const double *cd = tt->veh.conn[j];
        const double *qf = u + nt + TT_CAR * j, *qr = qf + TT_CAR;
        const double *vf = v + nt + TT_CAR * j, *vr = vf + TT_CAR;
        double rzf = cd[6] - tt->veh.hc[j], rzr = cd[6] - tt->veh.hc[j + 1];
        double xf = -tt->veh.len[j] / 2, xr = tt->veh.len[j + 1] / 2;
        /* point displacement (x, y, z) of a body at arm (rx, 0, rz) */
        double df[3] = {qf[3] * rzf, qf[0] + qf[4] * xf - qf[2] * rzf, qf[1] - qf[3] * xf};
        double dr[3] = {qr[3] * rzr, qr[0] + qr[4] * xr - qr[2] * rzr, qr[1] - qr[3] * xr};
        double wf[3] = {vf[3] * rzf, vf[0] + vf[4] * xf - vf[2] * rzf, vf[1] - vf[3] * xf};
        double wr[3] = {vr[3] * rzr, vr[0] + vr[4] * xr - vr[2] * rzr, vr[1] - vr[3] * xr};
        for (int d = 0; d < 3; d++)
            tt->connf[3 * j + (size_t)d] = cd[d] * (df[d] - dr[d]) + cd[3 + d] * (wf[d] - wr[d]);
    }
    /* the probe */
    ld_tt_probe_eval(tt->s, tt->probe_node, tt->probe_x, u, a, tt->probe);
    smp->t = t;
    smp->ncars = nc;
    smp->car = tt->smp;
    smp->body_az = tt->body_az;
    smp->conn = tt->connf;
    smp->probe = tt->probe;
    smp->u = u;
    smp->v = v;
    smp->a = a;
}

static void set_known(const ld_tt *tt, ld_so *w, double t)
{
    if (!tt->pfn)
        return;
    for (size_t b = 0; b < 2 * tt->veh.ncars; b++) {
        double y, v, a;
        known_at(tt, t, b, &y, &v, &a);
        ld_so_set(w, tt->nt + TT_CAR * (b / 2) + TT_BOGIE + TT_NB * (b % 2), y, v, a);
    }
}

int ld_tt_run(ld_tt *tt, const ld_tt_run_opts *o, ld_tt_sample_fn fn, void *user,
              ld_tt_stats *st)
{
    clock_t c0 = clock();
    ld_so_system sys;
    tt_system(tt, &sys);
    double *u0 = calloc(tt->n, sizeof *u0), *v0 = calloc(tt->n, sizeof *v0);
    ld_so *w = NULL;
    int rc = LD_OK;
    if (!u0 || !v0 || !(w = ld_so_alloc(&sys, &tt->scheme))) {
        rc = ld_error(LD_ENOMEM, "coupled: out of memory");
        goto done;
    }
    if ((rc = solve_static(tt, o->s0, u0)))
        goto done;
    if (tt->pfn)
        for (size_t b = 0; b < 2 * tt->veh.ncars; b++) {
            double y, v, a;
            known_at(tt, 0, b, &y, &v, &a);
            v0[tt->nt + TT_CAR * (b / 2) + TT_BOGIE + TT_NB * (b % 2)] = v;
        }
    tt_place(tt, o->s0);
    tt->so = w;
    if ((rc = ld_so_init(w, 0, u0, v0)))
        goto done;
    set_known(tt, w, 0);
    double dt = tt->dt;
    unsigned long nsteps = (unsigned long)ceil(o->t_end / dt - 1e-9), every = 1;
    if (o->rate_hz > 0 && o->rate_hz * dt < 1)
        every = (unsigned long)lround(1 / (o->rate_hz * dt));
    double lag = tt->scheme.method == LD_SO_WILSON ? tt->scheme.theta : 1;
    ld_tt_sample smp;
    fill_sample(tt, 0, ld_so_u(w), ld_so_v(w), ld_so_a(w), &smp);
    int cb = fn ? fn(&smp, user) : 0;
    unsigned long k = 0;
    while (cb == 0 && k < nsteps) {
        double t = (double)k * dt;
        tt_place(tt, o->s0 + tt->V * (t + lag * dt));
        ld_so_invalidate(w);
        if ((rc = ld_so_step(w, dt)))
            goto done;
        k++;
        set_known(tt, w, (double)k * dt);
        if (k % every == 0 || k == nsteps) {
            fill_sample(tt, (double)k * dt, ld_so_u(w), ld_so_v(w), ld_so_a(w), &smp);
            cb = fn ? fn(&smp, user) : 0;
        }
    }
    if (cb < 0)
        rc = -cb;
    if (st) {
        st->steps = k;
        st->n = tt->n;
    }
done:
    tt->so = NULL;
    if (st)
        st->cpu_s = (double)(clock() - c0) / CLOCKS_PER_SEC;
    ld_so_free(w);
    free(u0);
    free(v0);
    return rc;
}
