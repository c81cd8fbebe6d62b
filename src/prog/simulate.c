/* simulate: the nonlinear full vehicle on curved track with lateral
 * irregularity (paper 001, Sections 2-4): time history, steady curving,
 * the list of states, and the linear hunting mode. */
#include "cli.h"
#include "cli_carrow.h"
#include "cli_tt.h"
#include "cli_ttc.h"
#include "ld_error.h"
#include "ld_ss.h"
#include "ld_structure.h"
#include "ld_train.h"
#include "ld_tsv.h"
#include "ld_vehicle.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

enum { OPT_STEADY = 256, OPT_DESCRIBE, OPT_HUNTING, OPT_STATS, OPT_QUIET, OPT_SUMMARY };

static const struct option longopts[] = {
    {"steady", no_argument, NULL, OPT_STEADY},
    {"describe", no_argument, NULL, OPT_DESCRIBE},
    {"hunting", no_argument, NULL, OPT_HUNTING},
    {"stats", no_argument, NULL, OPT_STATS},
    {"quiet", no_argument, NULL, OPT_QUIET},
    {"summary", no_argument, NULL, OPT_SUMMARY},
    {NULL, 0, NULL, 0},
};

static const cli_prog info = {
    .name = "simulate",
    .synopsis = "  simulate [-p FILE]... [-s KEY=VALUE]... [--stats] [-o FILE]\n"
                "  simulate [params] --steady\n"
                "  simulate [params] --describe\n"
                "  simulate [params] --hunting\n"
                "  simulate [params with structure.type ballasted|slab] [--summary]",
    .description =
        "The full vehicle of paper 001 (Section 2): a car body in two halves (twist) and two\n"
        "bogie frames (lateral, vertical, roll, pitch, yaw), four wheelsets (lateral, yaw;\n"
        "bounce and roll follow the contact table), a lateral spring-damper per rail, yaw\n"
        "dampers as Maxwell elements: 60 states (--describe).  Primary\n"
        "and secondary suspension, anti-roll bar, progressive lateral bump stops; rigid\n"
        "contact geometry from the contact table, normal forces from the wheelsets' vertical\n"
        "and roll equilibrium, creep forces saturated by contact.creep_law.  Track-following\n"
        "frames with centrifugal and cant-gravity terms.  Sign convention: y to the left;\n"
        "a left-hand curve (track.radius > 0) moves the wheelsets to y < 0 (outward).\n"
        "\n"
        "Default: the time history at output.rate_hz from t = 0 (leading axle at s = 0, at\n"
        "rest and centred) for run.duration (0: until the last axle leaves the track).\n"
        "Columns: t (s), s (m, leading axle), curvature (1/m), cant (m), w1 (m, irregularity\n"
        "under the leading axle), ws1_y..ws4_y (m, wheelset lateral displacement relative to\n"
        "the design track centre line), bogie1_ay, bogie2_ay (m/s^2, bogie frame), body1_ay,\n"
        "body2_ay (m/s^2, car-body floor above the front/rear bogie), then per wheelset k and\n"
        "wheel L/R: Y<k><L|R> (N, lateral force on the rail, + towards the field side),\n"
        "Q<k><L|R> (N, vertical), YQ<k><L|R> (Y/Q), dQQ<k><L|R> (unloading ratio (Q0-Q)/Q0);\n"
        "H1..H4 (N, Prud'homme's track-shifting force: the lateral forces of axle k's wheels\n"
        "on the rails summed in the track plane, + left); body_y, bogie1_y, bogie2_y (m, to\n"
        "the design centre line, + left), body_roll, bogie1_roll, bogie2_roll (rad, to the\n"
        "track plane, + left side up); per wheel Tx<k><L|R> (N, longitudinal creep force of the rail on the wheel,\n"
        "+ forward), Ty<k><L|R> (N, lateral creep force on the wheel along the contact\n"
        "tangent, + to the left on a flat tread), rail<k><L|R> (m, rail-head lateral\n"
        "deflection, + towards the field side), delta<k><L|R> (rad, contact angle in use,\n"
        "the more loaded point's, + on the flange side); flags (OR over all wheels: 1 a wheel lifted, Q = 0; 2 in flange\n"
        "contact (d >= 45 deg), Y/Q above Nadal's (tan d - mu)/(1 + mu tan d), mu\n"
        "contact.friction; 4 an axle's |H| above\n"
        "Prud'homme's 10 kN + P/3, P the static axle load in kN, instantaneous).  When a\n"
        "flag comes on, one line on stderr names t, s and the wheel; the run goes on.\n"
        "Accelerations are what an accelerometer fixed to the frame or floor reads: the\n"
        "specific force along its own lateral axis, so the uncompensated centrifugal part\n"
        "V^2/R - g sin(cant) and the gravity component g*roll of the body roll are included.\n"
        "--steady: the quasi-static equilibrium on the track's circular arc (straight running\n"
        "on straight track), one row per wheelset: wheelset, y_m, y_norm (y/flange gap),\n"
        "attack_mrad, Y_left, Y_right, Q_left, Q_right (N, as above), YQ_left, YQ_right,\n"
        "dQQ_left, dQQ_right ((Q0-Q)/Q0), H (N, + left), flags (as above: lift is a result).\n"
        "--describe: index, name, unit, meaning of every state; '# ' lines: the paper's\n"
        "DOF fixed here.\n"
        "--hunting: the numerical linearisation about straight running: speed_kmh, re, im,\n"
        "freq_hz, damping of the hunting mode, and critical_speed_kmh (50-3000 km/h scan).\n"
        "\n"
        "A train (train.cars with more than one car): every car in its own slice of the\n"
        "state, joined by couplers and inter-car dampers (coupler.*, intercar.*).  Car 1 has\n"
        "the columns above; car k >= 2 the same ones with the prefix car<k>_ (car2_s is its\n"
        "leading axle, car2_w1 the irregularity under it, ...), then conn<j>_Fx, _Fy, _Fz (N):\n"
        "the connection behind car j, force on the rear body at the joint (the front body\n"
        "gets its opposite).  --steady: the same rows with a first column car; --hunting:\n"
        "the whole train's linearisation, plus yaw_re, yaw_im, yaw_damping, yaw_share: the\n"
        "oscillatory mode with the largest share of car-body yaw (ld_train.h); --describe:\n"
        "car<k>.<name> for k >= 2.  run.duration 0 runs until the last car's last axle\n"
        "leaves the track.\n"
        "Exit 3 on derailment (flange climbed beyond the contact table), integrator failure\n"
        "or NaN, naming the time and position; no output file is left then.",
    .description_more =
                "On a flexible track (structure.type ballasted or slab) the time history is the\n"
        "coupled train-track system of seeds 000/002 (ld_tt.h): the bodies' linear form, the\n"
        "wheels \"set in right position\" on the rails (structure.coupling seed), Wilson-theta\n"
        "(integrator.second_order) at integrator.track_dt; the track is straight.  Columns:\n"
        "the train table above (car 1 without prefix, also for one car; Y is half the\n"
        "wheelset's lateral force, + towards the field side), then per car body1_az,\n"
        "body2_az (m/s^2, floor vertical acceleration above the front/rear bogie, + up),\n"
        "then the probe at the support nearest structure.probe_x: probe_rail_vR/L (m,\n"
        "rail lateral, + left), probe_rail_wR/L (m, vertical, + down), probe_rail_avR/L,\n"
        "probe_rail_awR/L (m/s^2), probe_sup_vR/L, probe_sup_wR/L (m, sleeper or slab\n"
        "under the rail seat), probe_sup_avR/L, probe_sup_awR/L (m/s^2), probe_pad_vR/L,\n"
        "probe_pad_wR/L (N, pad/fastener spring force, lateral in +V, vertical compression).\n"
        "--summary: instead of the history one row of maxima (seeds' Table 1): columns\n"
        "lat_rail_disp_mm, vert_rail_disp_mm, lat_slp_disp_mm, vert_slp_disp_mm (probe),\n"
        "lat_wr_force_kN, vert_wr_force_kN, derail_factor (|Y|/Q), load_reduction (dQ/Q)\n"
        "over the wheels on the structure farther than structure.end_zone from its\n"
        "ends, lat_body_acc, vert_body_acc (m/s^2),\n"
        "sperling_lat, sperling_vert (Wz of the floor records) over all cars.\n"
        "structure.coupling = contact: one car or a train with its own nonlinear wheel-rail\n"
        "contact on the flexible rails (ld_tt_contact.h: the vehicle with wheelset bounce\n"
        "and roll, Hertz normal contact and creep against the moving rail heads,\n"
        "co-simulated with the track at the exchange step integrator.track_dt), on\n"
        "straight track or curves (track.*: the car follows the curve, the structure lies\n"
        "along the path, x = s).  The lateral irregularity acts as on rigid track,\n"
        "virreg.* on the rail heads.  The\n"
        "leading axle starts at x = structure.start (default -3 m, before the structure)\n"
        "with the track statically deflected; at rest and centred on straight track, in\n"
        "the rigid-track steady curving where the track there is curved or canted.  Wheels\n"
        "beyond the structure's ends run on rigid ground; run.duration 0 runs until the\n"
        "last axle has left the structure.  Columns: the rigid-track columns above (a\n"
        "train: the train table's, every car's and conn<j>_Fx, _Fy, _Fz, the connections\n"
        "exchanged at the exchange step), then body1_az, body2_az (car<k>_ from car 2) and\n"
        "the probe columns; --summary the same maxima table over every car; --stats CPU\n"
        "time, exchange steps, vehicle RHS evaluations.\n",
    .options = "  --steady              steady curving instead of a time history\n"
               "  --describe            list the states\n"
               "  --hunting             hunting eigenvalue and linear critical speed\n"
               "  --stats               integrator statistics and real-time factor on stderr\n"
               "  --summary             flexible track: the maxima table instead of the history\n"
               "  --quiet               no progress line (shown on stderr, at most once a\n"
               "                        second, while stderr is a terminal)\n",
    .shortopts = "",
    .longopts = longopts,
    .sections = "run wheelset bogie primary secondary yaw_damper contact body track integrator output "
                "irregularity train car coupler intercar structure virreg hunting",
};

typedef struct {
    int mode, stats, quiet, summary;
} options;

static int on_option(cli *c, int opt, const char *arg, void *user)
{
    options *o = user;
    (void)arg;
    if (opt == OPT_STATS || opt == OPT_QUIET || opt == OPT_SUMMARY) {
        *(opt == OPT_STATS ? &o->stats : opt == OPT_QUIET ? &o->quiet : &o->summary) = 1;
        return 0;
    }
    if (o->mode && o->mode != opt) {
        cli_error(c, "--steady, --describe and --hunting exclude each other");
        return 1;
    }
    o->mode = opt;
    return 0;
}

enum { NCAR = CLI_CAR_NCOL, NCOL = 1 + NCAR };

static void columns(FILE *f)
{
    cli_colname names[NCOL];
    const char *cols[NCOL];
    snprintf(names[0], sizeof *names, "t");
    cli_car_names("", names + 1);
    for (size_t i = 0; i < NCOL; i++)
        cols[i] = names[i];
    ld_tsv_columns(f, cols, NCOL);
}

typedef struct {
    FILE *f;
    double t_end, wall0, last;
    int progress;
    unsigned (*was)[4][2]; /* per car: the flags of the previous sample */
    double *row;           /* the columns of a train's row */
} history;

static double wall(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Fraction done and the time left at the mean rate so far, at most once a
 * second, overwriting itself. */
static void progress(history *h, double t)
{
    double now = wall();
    if (now - h->last >= 1 && t > 0) {
        double left = (now - h->wall0) * (h->t_end - t) / t;
        fprintf(stderr, "\rsimulate: %3.0f %% (t = %.1f of %.1f s), about %.0f s left   ",
                100 * t / h->t_end, t, h->t_end, left);
        h->last = now;
    }
}

static int on_sample(const ld_vehicle_sample *s, void *user)
{
    history *h = user;
    double row[NCOL] = {s->t};
    cli_car_row(s, row + 1);
    ld_tsv_row(h->f, row, NCOL);
    cli_car_report_flags(s, "", h->was[0]);
    if (h->progress)
        progress(h, s->t);
    return 0;
}

/* The run of a history: run.duration, or until the last axle (tail behind
 * the leading one) has left the track at speed V. */
static int history_opts(const ld_params *p, double tail, double V, ld_vehicle_run_opts *o)
{
    *o = (ld_vehicle_run_opts){.rate_hz = ld_params_num(p, "output.rate_hz"), .s0 = 0};
    o->t_end = ld_params_num(p, "run.duration");
    if (o->t_end == 0) {
        ld_track *tr = ld_track_from_params(p);
        if (!tr)
            return LD_EINPUT;
        o->t_end = (ld_track_length(tr) + tail) / V;
        ld_track_free(tr);
    }
    return LD_OK;
}

/* --stats: one stderr line after the run; what ("" or "N cars, ") first. */
static void history_end(const history *h, const char *what, const ld_vehicle_run_opts *o,
                        const ld_vehicle_stats *st, int rc, int stats)
{
    if (h->progress)
        fprintf(stderr, "\r%72s\r", "");
    if (!rc && stats)
        fprintf(stderr,
                "simulate: %s%.3f s simulated in %.4f s CPU (%.0fx real time); %lu steps, %lu "
                "rejected, %lu RHS evaluations, step %.3g to %.3g s\n",
                what, o->t_end, st->cpu_s, o->t_end / st->cpu_s, st->steps, st->failed, st->rhs,
                st->h_min, st->h_max);
}

static int write_history(FILE *f, const ld_vehicle *m, const ld_params *p, int stats, int quiet)
{
    ld_vehicle_run_opts o;
    if (history_opts(p, ld_vehicle_axle_offset(m, 3), ld_vehicle_speed(m), &o))
        return LD_EINPUT;
    char note[160];
    snprintf(note, sizeof note, "flange gap %.6g m; static wheel load from the vehicle masses",
             ld_vehicle_flange_gap(m));
    ld_tsv_comment(f, note);
    columns(f);
    unsigned was[1][4][2] = {{{0}}};
    history h = {f, o.t_end, wall(), 0, !quiet && isatty(2), was, NULL};
    h.last = h.wall0;
    ld_vehicle_stats st;
    int rc = ld_vehicle_run(m, &o, on_sample, &h, &st);
    history_end(&h, "", &o, &st, rc, stats);
    return rc;
}

/* The steady-curving columns of a wheelset (the train's have the car
 * first). */
static const char *const steady_cols[] = {"car",      "wheelset", "y_m",       "y_norm",
                                          "attack_mrad", "Y_left", "Y_right",  "Q_left",
                                          "Q_right",  "YQ_left",  "YQ_right",  "dQQ_left",
                                          "dQQ_right", "H",        "flags"};
enum { NSTEADY = sizeof steady_cols / sizeof steady_cols[0] - 1 };

static void steady_row(const ld_vehicle_ws_steady *w, int k, double *row)
{
    double r[NSTEADY] = {k + 1,     w->y,      w->y_norm,  w->attack * 1e3, w->Y[0],
                         w->Y[1],   w->Q[0],   w->Q[1],    w->YQ[0],        w->YQ[1],
                         w->dQQ[0], w->dQQ[1], w->H,     (double)(w->flags[0] | w->flags[1])};
    memcpy(row, r, sizeof r);
}

static int write_steady(FILE *f, const ld_vehicle *m)
{
    ld_vehicle_ws_steady ws[4];
    int rc = ld_vehicle_steady_on_track(m, NULL, ws);
    if (rc)
        return rc;
    for (int k = 0; k < 4; k++)
        for (int i = 0; i < 2; i++)
            if (ws[k].flags[i] & LD_VEHICLE_LIFT)
                fprintf(stderr,
                        "simulate: steady curving: wheel %d%c lifted (Q = 0), a result; the "
                        "wheelset's roll moment %.3g kN m is left unbalanced (its lift is not "
                        "modelled: roll follows the contact table)\n",
                        k + 1, i ? 'R' : 'L', 1e-3 * ws[k].lift_moment);
    char note[128];
    snprintf(note, sizeof note, "flange gap %.6g m", ld_vehicle_flange_gap(m));
    ld_tsv_comment(f, note);
    ld_tsv_columns(f, steady_cols + 1, NSTEADY);
    for (int k = 0; k < 4; k++) {
        double row[NSTEADY];
        steady_row(&ws[k], k, row);
        ld_tsv_row(f, row, NSTEADY);
    }
    return LD_OK;
}

static void write_describe(FILE *f, const ld_vehicle *m)
{
    fprintf(f, "index\tname\tunit\tmeaning\n");
    for (size_t i = 0; i < ld_vehicle_nstate(m); i++)
        fprintf(f, "%zu\t%s\t%s\t%s\n", i, ld_vehicle_state_name(m, i),
                ld_vehicle_state_unit(m, i), ld_vehicle_state_doc(m, i));
    size_t nc = 0;
    while (ld_vehicle_constraint(m, nc, NULL))
        nc++;
    fprintf(f, "# degrees of freedom: the paper's 43 (seed 001, Section 2.1) = %zu coordinates "
               "above + %zu constraints below\n",
            43 - nc, nc);
    const char *why, *n;
    for (size_t i = 0; (n = ld_vehicle_constraint(m, i, &why)); i++)
        fprintf(f, "# %s\t%s\n", n, why);
}

static int write_hunting(FILE *f, const ld_vehicle *m)
{
    double V = ld_vehicle_speed(m), re, im, vc;
    int rc = ld_vehicle_hunting(m, V, &re, &im);
    if (!rc)
        rc = ld_vehicle_critical_speed(m, 50 / 3.6, 3000 / 3.6, 150, &vc);
    if (rc)
        return rc;
    static const char *const cols[] = {"speed_kmh", "re", "im", "freq_hz", "damping",
                                       "critical_speed_kmh"};
    ld_tsv_columns(f, cols, 6);
    double row[6] = {V * 3.6, re, im, im / (2 * M_PI), -re / hypot(re, im), vc * 3.6};
    ld_tsv_row(f, row, 6);
    return LD_OK;
}

/* ---- trains (more than one car) ------------------------------------------ */

static int on_train_sample(const ld_train_sample *s, void *user)
{
    history *h = user;
    size_t n = 0;
    h->row[n++] = s->t;
    for (size_t k = 0; k < s->ncars; k++, n += NCAR) {
        char car[32] = "";
        cli_car_row(&s->car[k], h->row + n);
        if (k)
            snprintf(car, sizeof car, "car %zu, ", k + 1);
        cli_car_report_flags(&s->car[k], car, h->was[k]);
    }
    for (size_t j = 0; j + 1 < s->ncars; j++)
        for (int i = 0; i < 3; i++)
            h->row[n++] = s->conn[3 * j + (size_t)i];
    ld_tsv_row(h->f, h->row, n);
    if (h->progress)
        progress(h, s->t);
    return 0;
}


static int train_history(FILE *f, const ld_train *t, const ld_params *p, int stats, int quiet)
{
    ld_vehicle_run_opts o;
    if (history_opts(p, ld_train_tail(t), ld_train_speed(t), &o))
        return LD_EINPUT;
    size_t nc = ld_train_ncars(t), ncol = 0;
    char note[200];
    snprintf(note, sizeof note, "train of %zu cars; flange gap of car 1 %.6g m; static wheel "
             "loads from each car's masses", nc, ld_vehicle_flange_gap(ld_train_car(t, 0)));
    ld_tsv_comment(f, note);
    for (size_t k = 1; k < nc; k++) {
        snprintf(note, sizeof note, "car %zu: leading axle %.3f m behind car 1's", k + 1,
                 ld_train_car_offset(t, k));
        ld_tsv_comment(f, note);
    }
    history h = {f, o.t_end, wall(), 0, !quiet && isatty(2), calloc(nc, sizeof *h.was), NULL};
    h.last = h.wall0;
    int rc = h.was ? cli_train_columns(f, nc, 1, NULL, 0, &ncol) : ld_error(LD_ENOMEM, "out of memory");
    if (!rc && !(h.row = malloc(ncol * sizeof *h.row)))
        rc = ld_error(LD_ENOMEM, "out of memory");
    ld_vehicle_stats st = {0, 0, 0, 0, 0, 0};
    if (!rc)
        rc = ld_train_run(t, &o, on_train_sample, &h, &st);
    snprintf(note, sizeof note, "%zu cars, ", nc);
    history_end(&h, note, &o, &st, rc, stats);
    free(h.row);
    free(h.was);
    return rc;
}

static int train_steady(FILE *f, const ld_train *t)
{
    size_t nc = ld_train_ncars(t);
    ld_vehicle_ws_steady *ws = calloc(4 * nc, sizeof *ws);
    int rc = ws ? ld_train_steady_on_track(t, NULL, ws) : ld_error(LD_ENOMEM, "out of memory");
    if (!rc) {
        char note[128];
        snprintf(note, sizeof note, "flange gap of car 1 %.6g m",
                 ld_vehicle_flange_gap(ld_train_car(t, 0)));
        ld_tsv_comment(f, note);
        ld_tsv_columns(f, steady_cols, 1 + NSTEADY);
        for (size_t k = 0; k < nc; k++)
            for (int a = 0; a < 4; a++) {
                double row[1 + NSTEADY] = {(double)(k + 1)};
                steady_row(&ws[4 * k + (size_t)a], a, row + 1);
                ld_tsv_row(f, row, 1 + NSTEADY);
            }
    }
    free(ws);
    return rc;
}

static void train_describe(FILE *f, const ld_train *t)
{
    fprintf(f, "index\tname\tunit\tmeaning\n");
    for (size_t k = 0; k < ld_train_ncars(t); k++) {
        const ld_vehicle *m = ld_train_car(t, k);
        size_t o = ld_train_state_offset(t, k);
        for (size_t i = 0; i < ld_vehicle_nstate(m); i++) {
            if (k)
                fprintf(f, "%zu\tcar%zu.%s\t%s\t%s\n", o + i, k + 1, ld_vehicle_state_name(m, i),
                        ld_vehicle_state_unit(m, i), ld_vehicle_state_doc(m, i));
            else
                fprintf(f, "%zu\t%s\t%s\t%s\n", i, ld_vehicle_state_name(m, i),
                        ld_vehicle_state_unit(m, i), ld_vehicle_state_doc(m, i));
        }
    }
}

static int train_A(double V, double *A, const void *ctx)
{
    const ld_train *t = ctx;
    size_t n = ld_train_nstate(t), kb = ld_train_band(t), ldab = 3 * kb + 1;
    double *ab = malloc(ldab * n * sizeof *ab);
    int rc = ab ? ld_train_jacobian_band(t, V, NULL, ab) : ld_error(LD_ENOMEM, "out of memory");
    for (size_t i = 0; i < n && !rc; i++)
        for (size_t j = 0; j < n; j++)
            A[i * n + j] = (i > j ? i - j : j - i) <= kb ? ab[2 * kb + i - j + j * ldab] : 0;
    free(ab);
    return rc;
}

static int train_hunting(FILE *f, const ld_train *t)
{
    double V = ld_train_speed(t), vc;
    ld_train_modes md;
    int rc = ld_train_modes_at(t, V, &md);
    if (!rc)
        rc = ld_ss_critical_speed(train_A, t, ld_train_nstate(t), 50 / 3.6, 3000 / 3.6, 150, &vc);
    if (rc)
        return rc;
    static const char *const cols[] = {"speed_kmh",          "re",     "im",     "freq_hz",
                                       "damping",            "critical_speed_kmh", "yaw_re",
                                       "yaw_im",             "yaw_damping",        "yaw_share"};
    ld_tsv_columns(f, cols, 10);
    double row[10] = {V * 3.6,
                     md.hunt_re,
                     md.hunt_im,
                     md.hunt_im / (2 * M_PI),
                     -md.hunt_re / hypot(md.hunt_re, md.hunt_im),
                     vc * 3.6,
                     md.yaw_re,
                     md.yaw_im,
                     -md.yaw_re / hypot(md.yaw_re, md.yaw_im),
                     md.yaw_share};
    ld_tsv_row(f, row, 10);
    return LD_OK;
}

int main(int argc, char **argv)
{
    options o = {0, 0, 0, 0};
    cli c;
    FILE *f = NULL, *mem = NULL;
    char *buf = NULL;
    size_t len = 0;
    const ld_vehicle *m = NULL;
    const ld_params *p1 = NULL;
    ld_train *t = NULL;
    int status = cli_parse(&c, &info, argc, argv, on_option, &o);
    if (status >= 0)
        goto cleanup;
    status = 2;
    int coupled = !o.mode && ld_structure_type_of(c.params) != LD_STRUCT_RIGID;
    if (o.summary && !coupled) {
        cli_error(&c, "--summary needs a flexible track (structure.type ballasted or slab) and no "
                      "--steady, --describe, --hunting");
        goto cleanup;
    }
    /* More than one car: the train; one car (the parameter set's vehicle or
     * one vehicle file) keeps the single vehicle's path. */
    t = ld_train_alloc(c.params, NULL);
    if (t && ld_train_ncars(t) == 1) {
        m = ld_train_car(t, 0);
        p1 = ld_train_car_params(t, 0);
    }
    if (!t) {
        status = cli_fail(&c, LD_EINPUT);
        goto cleanup;
    }
    int contact = coupled && ld_params_choice(c.params, "structure.coupling") == 1;
    /* The output file (its temporary) is opened first.  A regular file is
     * a temporary renamed only when complete, written directly (through a
     * large buffer); for standard output, a pipe or a device the table is
     * produced in memory and copied only when complete, so a failed run
     * leaves no partial output, not even on a pipe. */
    f = cli_output_open(&c);
    if (!f)
        goto cleanup;
    struct stat st;
    int direct = f != stdout && fstat(fileno(f), &st) == 0 && S_ISREG(st.st_mode);
    if (direct)
        setvbuf(f, NULL, _IOFBF, 1 << 20);
    mem = direct ? f : open_memstream(&buf, &len);
    if (!mem) {
        cli_error(&c, "out of memory");
        status = 1;
        goto cleanup;
    }
    int rc = LD_OK;
    if (contact) {
        ld_tsv_header(mem, info.name, p1);
        rc = m ? cli_ttc_simulate(mem, p1, m, NULL, o.summary, o.stats)
               : cli_ttc_simulate(mem, c.params, NULL, t, o.summary, o.stats);
    } else if (coupled) {
        ld_tsv_header(mem, info.name, c.params);
        rc = cli_tt_simulate(mem, c.params, o.summary, o.stats);
    } else if (o.mode == OPT_DESCRIBE) {
        if (!m)
            train_describe(mem, t);
        else
            write_describe(mem, m);
    } else if (!m) {
        ld_tsv_header(mem, info.name, c.params);
        rc = o.mode == OPT_STEADY    ? train_steady(mem, t)
             : o.mode == OPT_HUNTING ? train_hunting(mem, t)
                                     : train_history(mem, t, c.params, o.stats, o.quiet);
    } else {
        ld_tsv_header(mem, info.name, p1);
        rc = o.mode == OPT_STEADY    ? write_steady(mem, m)
             : o.mode == OPT_HUNTING ? write_hunting(mem, m)
                                     : write_history(mem, m, p1, o.stats, o.quiet);
    }
    if (!direct)
        fclose(mem);
    mem = NULL;
    if (rc) {
        cli_output_close(&c, f, 0);
        f = NULL;
        status = cli_fail(&c, rc);
        goto cleanup;
    }
    if (!direct)
        fwrite(buf, 1, len, f);
    status = cli_output_close(&c, f, 1);
    f = NULL;
cleanup:
    if (f)
        cli_output_close(&c, f, 0);
    if (mem)
        fclose(mem);
    free(buf);
    ld_train_free(t);
    cli_free(&c);
    return status;
}
