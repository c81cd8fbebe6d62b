/* sweep: transmissibility from a sine lateral irregularity, frequency by
 * frequency (paper 001, Section 5.1, Eqs 1-3, Figs 9-15). */
#include "cli.h"
#include "ld_bogie.h"
#include "ld_bogie_sim.h"
#include "ld_creep.h"
#include "ld_error.h"
#include "ld_harmonic.h"
#include "ld_irreg.h"
#include "ld_structure.h"
#include "ld_sweep.h"
#include "ld_track.h"
#include "ld_tt_contact.h"
#include "ld_train.h"
#include "ld_tsv.h"
#include "ld_vehicle.h"
#include "ld_vehicle_fr.h"
#include "ld_wrgeom.h"

#include <complex.h>
#include <errno.h>
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

enum { OPT_MODEL = 256, OPT_FREQS, OPT_SAVE, OPT_HFREQS, OPT_DIAG, OPT_LINEAR, OPT_CAR };
enum { MODEL_FULL, MODEL_BOGIE };

static const struct option longopts[] = {
    {"model", required_argument, NULL, OPT_MODEL},
    {"freqs", required_argument, NULL, OPT_FREQS},
    {"save-histories", required_argument, NULL, OPT_SAVE},
    {"history-freqs", required_argument, NULL, OPT_HFREQS},
    {"diagnostics", no_argument, NULL, OPT_DIAG},
    {"linear", no_argument, NULL, OPT_LINEAR},
    {"car", required_argument, NULL, OPT_CAR},
    {NULL, 0, NULL, 0},
};

static const cli_prog info = {
    .name = "sweep",
    .synopsis = "  sweep [-p FILE]... [-s KEY=VALUE]... [--model full|bogie] [--freqs f1,f2,...]\n"
                "        [--save-histories DIR [--history-freqs f1,...]] [--diagnostics] [-o FILE]\n"
                "  sweep [params] --linear [--freqs f1,f2,...]",
    .description =
        "Transmissibility from a sine lateral track irregularity to the vehicle's lateral\n"
        "response, one time-domain run per frequency (Hidai et al., paper 001, Section 5.1).\n"
        "irregularity.type is sine whatever the parameter files say, its frequency that of\n"
        "each row; its peak-to-peak amplitude is sweep.amplitude_gap times the flange gap\n"
        "(full model; 0.75 as in the paper) or irregularity.amplitude_pp.  Each run\n"
        "settles for sweep.settle_s (whole periods), then measures windows of whole\n"
        "periods (sweep.periods, at least sweep.window_s long) until two successive windows\n"
        "agree within sweep.tolerance in every channel's peak-to-peak value and complex\n"
        "first harmonic; the last window is reported.\n"
        "\n"
        "Columns: freq_hz; wsN_ratio = peak-to-peak lateral displacement of wheelset N\n"
        "over the peak-to-peak irregularity under the leading axle (paper Eq 1); ws1_gain =\n"
        "the same for the first harmonics (single-frequency DFT); ws1_phase_deg = phase of\n"
        "the wheelset's first harmonic relative to the input's, degrees in (-180, 180],\n"
        "negative = lags, as in linbogie (paper Fig 14 plots the delay, -ws1_phase_deg);\n"
        "ws1_thd = rms of everything but the mean and the\n"
        "fundamental over the fundamental's rms; bogieN_acc_ratio, bodyN_acc_ratio =\n"
        "peak-to-peak lateral acceleration of bogie frame N, of the car-body floor above\n"
        "bogie N, over the peak-to-peak irregularity, s^-2 (paper Eqs 2, 3).\n"
        "  --model full (default): the nonlinear vehicle (ld_vehicle.h) — freq_hz,\n"
        "        ws1_ratio..ws4_ratio, ws1_gain, ws1_phase_deg, ws1_thd, bogie1_acc_ratio,\n"
        "        bogie2_acc_ratio, body1_acc_ratio, body2_acc_ratio.\n"
        "  --model bogie: the single-bogie model of linbogie (secondary suspension fixed\n"
        "        to the ground) integrated in time with GSL rk8pd: freq_hz, ws1_ratio,\n"
        "        ws2_ratio, ws1_gain, ws1_phase_deg, ws1_thd, bogie1_acc_ratio.  The creep\n"
        "        law is contact.creep_law: linear, or the linear model's forces (contact.f11,\n"
        "        f22) saturated by she, exponential or polach at the static wheel load (body,\n"
        "        bogie and wheelset masses) and contact.friction (not fastsim).\n"
        "The irregularity is evaluated at each axle's own position, so the axles' inputs\n"
        "are delayed exactly by their spacing over V.\n"        "On a curve each run starts from the steady-curving equilibrium with every axle on\n"
        "the circular part, which is lengthened (track.curve_length) to hold the longest\n"
        "run; the sine starts under the leading axle at t = 0 (irregularity.start).\n"
        "--linear: instead of running in time, the frequency response of the full model's\n"
        "numerical linearisation about straight running (ld_vehicle_fr.h; straight track\n"
        "only): freq_hz, ws1_gain, ws1_phase_deg, ws2_gain, ws3_gain, ws4_gain.\n"
        "A train (train.cars with more than one car, full model): every car of the train is\n"
        "measured, each against the irregularity under its own leading axle; the columns\n"
        "above are car K's (--car K, default 1), then the same columns but freq_hz once more\n"
        "for every car k with the prefix car<k>_.  Every car's channels must converge; the\n"
        "settling time is lengthened by the time the sine takes to reach the last car.\n"
        "--linear on a train: the train's linearisation (banded, ld_train.h), columns as\n"
        "below for car K.\n"
        "The last column, converged, is 1 when the last two windows agreed within\n"
        "sweep.tolerance, 0 when sweep.max_windows were measured without (the row is the\n"
        "last window's; each such frequency is also named on stderr).\n"
        "--diagnostics inserts windows (measured), periods (per window), settle_periods\n"
        "and change (relative, last two windows) before converged.\n"
        "Frequencies run in parallel (OpenMP; OMP_NUM_THREADS); the output does not\n"
        "depend on the number of threads.",
    .description_more =
        "\nOn a flexible structure (structure.type ballasted or slab, structure.coupling =\n"
        "contact; one car of the full model, straight track): the vehicle with its own\n"
        "wheel-rail contact on the flexible rails (ld_tt_contact.h), same case files and\n"
        "columns.  The structure is a moving window of structure.length that travels with\n"
        "the car by whole periods (a sleeper bay, or a slab of structure.fasteners_per_slab\n"
        "spacings; ld_tt_window.h), so a 0.2 Hz run's kilometres cost no more than its\n"
        "time; it must hold the car and two periods at each end.  The track takes steps\n"
        "of integrator.track_dt (about 1 s of CPU per simulated second on the default\n"
        "ballasted track); the samples are interpolated between them.",
    .options =
        "  --model full|bogie    vehicle model (default full)\n"
        "  --freqs f1,f2,...     frequencies in Hz (default 0.2-2 step 0.2, 2.5-10 step 0.5)\n"
        "  --save-histories DIR  write the time history of the --history-freqs runs to\n"
        "                        DIR/sweep_<model>_<f>hz.tsv (every sample, settling included)\n"
        "  --history-freqs LIST  frequencies whose histories are saved (default 1,2; each\n"
        "                        must be one of the swept frequencies)\n"
        "  --diagnostics         append the convergence columns\n"
        "  --linear              the linearisation's frequency response (full model)\n"
        "  --car K               a train's car whose channels are the unprefixed columns\n"
        "                        (default 1)\n",
    .shortopts = "",
    .longopts = longopts,
};

typedef struct {
    int model, diag, linear;
    size_t car; /* 1-based */
    double *freqs, *hfreqs;
    size_t nfreqs, nhfreqs;
    const char *histdir;
} options;

static int on_option(cli *c, int opt, const char *arg, void *user)
{
    options *o = user;
    switch (opt) {
    case OPT_MODEL:
        if (strcmp(arg, "full") == 0)
            o->model = MODEL_FULL;
        else if (strcmp(arg, "bogie") == 0)
            o->model = MODEL_BOGIE;
        else {
            cli_error(c, "--model: '%s' is not full or bogie", arg);
            return 1;
        }
        return 0;
    case OPT_FREQS: return cli_list(c, "--freqs", arg, &o->freqs, &o->nfreqs);
    case OPT_HFREQS: return cli_list(c, "--history-freqs", arg, &o->hfreqs, &o->nhfreqs);
    case OPT_SAVE: o->histdir = arg; return 0;
    case OPT_DIAG: o->diag = 1; return 0;
    case OPT_LINEAR: o->linear = 1; return 0;
    case OPT_CAR: {
        char *end;
        long k = strtol(arg, &end, 10);
        if (end == arg || *end || k < 1 || k > 64) {
            cli_error(c, "--car: '%s' is not a car number 1-64", arg);
            return 1;
        }
        o->car = (size_t)k;
        return 0;
    }
    default: return 1;
    }
}

/* The paper's frequencies: 0.2 to 2 Hz by 0.2, then 2.5 to 10 Hz by 0.5. */
static int default_freqs(options *o)
{
    o->nfreqs = 10 + 16;
    o->freqs = malloc(o->nfreqs * sizeof *o->freqs);
    if (!o->freqs)
        return 1;
    for (size_t i = 0; i < 10; i++)
        o->freqs[i] = 0.2 * (double)(i + 1);
    for (size_t i = 0; i < 16; i++)
        o->freqs[10 + i] = 2.5 + 0.5 * (double)i;
    return 0;
}

static int check_options(cli *c, options *o)
{
    int bad = 0;
    for (size_t i = 0; i < o->nfreqs; i++)
        if (!(o->freqs[i] > 0) || o->freqs[i] > 200) {
            cli_error(c, "--freqs: %g is not a frequency in (0, 200] Hz", o->freqs[i]);
            bad = 1;
        }
    if (o->linear && (o->model != MODEL_FULL || o->histdir || o->diag)) {
        cli_error(c, "--linear is for the full model, without --save-histories or --diagnostics");
        bad = 1;
    }
    if (!o->histdir && o->nhfreqs) {
        cli_error(c, "--history-freqs needs --save-histories DIR");
        bad = 1;
    }
    for (size_t j = 0; j < o->nhfreqs; j++) {
        size_t i = 0;
        while (i < o->nfreqs && fabs(o->freqs[i] - o->hfreqs[j]) > 1e-9 * o->hfreqs[j])
            i++;
        if (i == o->nfreqs) {
            cli_error(c, "--history-freqs: %g Hz is not one of the swept frequencies", o->hfreqs[j]);
            bad = 1;
        }
    }
    if (o->histdir) {
        struct stat st;
        if (stat(o->histdir, &st) != 0 || !S_ISDIR(st.st_mode)) {
            cli_error(c, "--save-histories %s: not a directory", o->histdir);
            bad = 1;
        }
    }
    return bad;
}

/* ---- a model, as the sweep sees it ------------------------------------------
 * Measurement channels: 0 the irregularity under the leading axle, then nws
 * wheelset displacements, then nacc accelerations.  A table row is freq_hz,
 * the nws displacement ratios, ws1's gain, phase and distortion, the nacc
 * acceleration ratios. */
enum { MAXCH = 9 * 64, MAXCOL = 12 + 11 * 64 };

typedef struct sweep_model sweep_model;
struct sweep_model {
    const char *name;
    size_t nws, nacc;
    const char *const *cols;  /* table columns */
    const char *const *hcols; /* history columns: t, s, the channels, any more */
    size_t nhcol;
    /* Per-thread workspace, and one frequency's run feeding meas (and the
     * history, when hist != NULL). */
    void *(*ws_alloc)(const sweep_model *M);
    void (*ws_free)(void *ws);
    int (*run)(const sweep_model *M, void *ws, size_t i, ld_sweep *meas, FILE *hist);
    const void *data;
    size_t ncars, car; /* a train: its cars (each nws + nacc + 1 channels), the table's car */
};

static size_t ncars(const sweep_model *M) { return M->ncars ? M->ncars : 1; }
static size_t nchannels(const sweep_model *M) { return (1 + M->nws + M->nacc) * ncars(M); }
static size_t ncolumns(const sweep_model *M)
{
    size_t one = 1 + M->nws + 3 + M->nacc;
    return M->ncars > 1 ? one + (one - 1) * M->ncars : one;
}

/* One car's columns but freq_hz from its channels s (input first). */
static size_t car_row(const sweep_model *M, const ld_harmonic_stats *s, double *v)
{
    double in = s[0].pp;
    size_t k = 0;
    for (size_t j = 0; j < M->nws; j++)
        v[k++] = s[1 + j].pp / in;
    v[k++] = s[1].amp / s[0].amp;
    /* The phase of ws1's first harmonic relative to the input's: a lag is
     * negative, as in a Bode plot (and linbogie); in (-180, 180]. */
    double ph = -ld_harmonic_delay(&s[0], &s[1]) * 180 / M_PI;
    v[k++] = ph <= -180 ? ph + 360 : ph;
    v[k++] = s[1].thd;
    for (size_t j = 0; j < M->nacc; j++)
        v[k++] = s[1 + M->nws + j].pp / in;
    return k;
}

static void table_row(const sweep_model *M, const ld_sweep *meas, double f, double *v)
{
    ld_harmonic_stats s[MAXCH];
    size_t per = 1 + M->nws + M->nacc, k = 0;
    for (size_t i = 0; i < nchannels(M); i++)
        ld_sweep_get(meas, i, &s[i]);
    v[k++] = f;
    k += car_row(M, s + (M->ncars > 1 ? M->car * per : 0), v + k);
    for (size_t c = 0; M->ncars > 1 && c < M->ncars; c++)
        k += car_row(M, s + c * per, v + k);
}

/* ---- the single-bogie model ---------------------------------------------- */
static const char *const bogie_cols[] = {"freq_hz", "ws1_ratio", "ws2_ratio", "ws1_gain",
                                         "ws1_phase_deg", "ws1_thd", "bogie1_acc_ratio"};
static const char *const bogie_hcols[] = {"t", "s", "w1", "ws1_y", "ws2_y", "bogie1_ay"};

/* A saturating creep law on the bogie model: the linear forces f11 xi,
 * f22 eta scaled by the law's F / F_lin at u = F_lin / (mu N), N the
 * vehicle's static wheel load (the bogie model has no vertical dynamics). */
typedef struct {
    ld_creep_law law;
    double mu, N, f11, f22;
} bogie_law;

static int bogie_saturating(double xi, double eta, double *fx, double *fy, const void *ctx)
{
    const bogie_law *L = ctx;
    double fxl = L->f11 * xi, fyl = L->f22 * eta, F = hypot(fxl, fyl);
    double k = F > 0 ? ld_creep_saturation(L->law, F / (L->mu * L->N)) : 1;
    *fx = k * fxl;
    *fy = k * fyl;
    return 0;
}

typedef struct {
    ld_bogie m;
    ld_irreg **irregs;
    int saturating;
    bogie_law law;
} bogie_data;

static double irreg_w(double s, const void *ctx)
{
    double w, dw;
    ld_irreg_eval(ctx, s, &w, &dw);
    return w;
}

static void *bogie_ws_alloc(const sweep_model *M)
{
    const bogie_data *D = M->data;
    ld_bogie_sim *S = ld_bogie_sim_alloc(&D->m, 1e-10, 1e-13);
    if (S && D->saturating)
        ld_bogie_sim_set_creep(S, bogie_saturating, &D->law);
    return S;
}

static void bogie_ws_free(void *ws) { ld_bogie_sim_free(ws); }

/* The frame centre starts at rest at s = 0, the sine from irregularity.start. */
static int bogie_run(const sweep_model *M, void *ws, size_t i, ld_sweep *meas, FILE *hist)
{
    enum { V0 = 6, YT = 4 };
    const bogie_data *D = M->data;
    ld_bogie_sim *S = ws;
    ld_bogie_sim_set_input(S, irreg_w, D->irregs[i]);
    int rc = ld_bogie_sim_reset(S, 0);
    double dt = ld_sweep_dt(meas);
    for (size_t k = 0; !rc; k++) {
        double t = (double)k * dt, dx[LD_BOGIE_N], row[6], w2;
        rc = ld_bogie_sim_advance(S, t);
        if (!rc)
            rc = ld_bogie_sim_derivative(S, dx);
        if (rc)
            break;
        const double *x = ld_bogie_sim_state(S);
        row[0] = t;
        row[1] = D->m.V * t;
        ld_bogie_sim_inputs(S, &row[2], &w2);
        row[3] = x[0];
        row[4] = x[2];
        row[5] = dx[V0 + YT];
        if (hist)
            ld_tsv_row(hist, row, 6);
        if (ld_sweep_add(meas, row + 2))
            break;
    }
    return rc;
}

/* ---- histories ------------------------------------------------------------ */
static int wants_history(const options *o, double f)
{
    for (size_t j = 0; j < o->nhfreqs; j++)
        if (fabs(o->hfreqs[j] - f) <= 1e-9 * f)
            return 1;
    return 0;
}

enum { PATHLEN = 4096 };

/* The history of one frequency goes to a temporary renamed when complete
 * (and removed on SIGINT/SIGTERM), as -o does. */
static FILE *history_open(const options *o, const sweep_model *M, const ld_params *p, double f,
                          char *path)
{
    int n = snprintf(path, PATHLEN, "%s/sweep_%s_%ghz.tsv", o->histdir, M->name, f);
    if (n < 0 || n >= PATHLEN) {
        ld_error(LD_EINPUT, "--save-histories: path too long");
        return NULL;
    }
    FILE *h = cli_file_open(path);
    if (!h) {
        char msg[300];
        snprintf(msg, sizeof msg, "%s", ld_error_message());
        ld_error(LD_EIO, "--save-histories: %s", msg);
        return NULL;
    }
    char note[96];
    ld_tsv_header(h, "sweep", p);
    snprintf(note, sizeof note, "time history at %g Hz, %s model", f, M->name);
    ld_tsv_comment(h, note);
    ld_tsv_columns(h, M->hcols, M->nhcol);
    return h;
}

static int history_close(FILE *h, int ok)
{
    int rc = cli_file_close(h, ok);
    if (rc) {
        char msg[300];
        snprintf(msg, sizeof msg, "%s", ld_error_message());
        return ld_error(LD_EIO, "--save-histories: %s", msg);
    }
    return LD_OK;
}

/* ---- the sweep -------------------------------------------------------------- */
typedef struct {
    double v[MAXCOL];
    size_t windows, periods, settle;
    double change;
    int converged;
    int rc;
    char msg[320];
} result;

static int run_one(const sweep_model *M, void *ws, ld_sweep *meas, const options *o,
                   const ld_params *p, size_t i, result *r)
{
    double f = o->freqs[i];
    char path[PATHLEN];
    FILE *h = NULL;
    int rc = ld_sweep_start(meas, f);
    if (!rc && o->histdir && wants_history(o, f) && !(h = history_open(o, M, p, f, path)))
        rc = LD_EIO;
    if (!rc)
        rc = M->run(M, ws, i, meas, h);
    if (!rc && !ld_sweep_windows(meas))
        rc = ld_error(LD_EINTERNAL, "the run ended before the measurement");
    if (h) {
        int hrc = history_close(h, !rc);
        rc = rc ? rc : hrc;
    }
    if (rc)
        return rc;
    table_row(M, meas, f, r->v);
    r->windows = ld_sweep_windows(meas);
    r->periods = ld_sweep_window_periods(meas);
    r->settle = ld_sweep_settle_periods(meas);
    r->change = ld_sweep_change(meas);
    r->converged = ld_sweep_converged(meas);
    return LD_OK;
}

static void run_all(const sweep_model *M, const options *o, const ld_params *p,
                    const ld_sweep_opts *so, result *res)
{
#pragma omp parallel
    {
        /* Workspaces once per thread; each frequency's result depends only on
         * its own run, so the table is the same for any thread count. */
        void *ws = M->ws_alloc(M);
        ld_sweep *meas = ld_sweep_alloc(nchannels(M), so);
        char amsg[200];
        int arc = ws && meas ? LD_OK : LD_ENOMEM;
        snprintf(amsg, sizeof amsg, "%s", ld_error_message());
#pragma omp for schedule(dynamic, 1)
        for (size_t i = 0; i < o->nfreqs; i++) {
            result *r = &res[i];
            r->rc = arc ? arc : run_one(M, ws, meas, o, p, i, r);
            if (r->rc && snprintf(r->msg, sizeof r->msg, "%g Hz: %s", o->freqs[i],
                                  arc ? amsg : ld_error_message()) < 0)
                r->msg[0] = '\0';
        }
        if (ws)
            M->ws_free(ws);
        ld_sweep_free(meas);
    }
}

/* One stderr line per frequency that did not converge (its row is the last
 * window's, flagged converged = 0). */
static void warn_unconverged(const cli *c, const options *o, const ld_sweep_opts *so, const result *res)
{
    for (size_t i = 0; i < o->nfreqs; i++)
        if (!res[i].converged)
            cli_warn(c, "%g Hz: not converged: windows still change by %.3g %% after %zu (sweep.tolerance "
                     "%.3g %%, sweep.max_windows %zu); the row is the last window's, converged = 0",
                     o->freqs[i], 100 * res[i].change, res[i].windows, 100 * so->tol, so->max_windows);
}

static void write_table(FILE *f, const options *o, const sweep_model *M, const result *res)
{
    static const char *const diag_cols[] = {"windows", "periods", "settle_periods", "change"};
    const char *names[MAXCOL + 5];
    size_t ncol = ncolumns(M), n = ncol, nconv = 0;
    double tsim = 0;
    for (size_t i = 0; i < o->nfreqs; i++) {
        tsim += (double)(res[i].settle + res[i].windows * res[i].periods) / o->freqs[i];
        nconv += (size_t)res[i].converged;
    }
    char note[160];
    snprintf(note, sizeof note, "simulated %.6g s in all (%zu runs); %zu of %zu converged", tsim,
             o->nfreqs, nconv, o->nfreqs);
    ld_tsv_comment(f, note);
    for (size_t j = 0; j < ncol; j++)
        names[j] = M->cols[j];
    if (o->diag)
        for (size_t j = 0; j < 4; j++)
            names[n++] = diag_cols[j];
    names[n++] = "converged";
    ld_tsv_columns(f, names, n);
    for (size_t i = 0; i < o->nfreqs; i++) {
        double row[MAXCOL + 5];
        memcpy(row, res[i].v, ncol * sizeof *row);
        if (o->diag) {
            row[ncol] = (double)res[i].windows;
            row[ncol + 1] = (double)res[i].periods;
            row[ncol + 2] = (double)res[i].settle;
            row[ncol + 3] = res[i].change;
        }
        row[n - 1] = res[i].converged;
        ld_tsv_row(f, row, n);
    }
}

/* The longest run of the sweep, s: settling and every window. */
static double longest_run(const options *o, const ld_sweep_opts *so)
{
    double t = 0;
    for (size_t i = 0; i < o->nfreqs; i++) {
        double f = o->freqs[i];
        double ti = (double)ld_sweep_max_samples(so, f) / (f * (double)ld_sweep_samples_per_period(so, f));
        if (ti > t)
            t = ti;
    }
    return t;
}

/* One sine irregularity per frequency, covering [0, length].  Built before
 * the threads start: the parameter set is changed on the way and restored. */
static int make_irregs(ld_params *p, const options *o, double length, ld_irreg **irregs)
{
    double f0 = ld_params_num(p, "irregularity.frequency_hz");
    int rc = LD_OK;
    for (size_t i = 0; i < o->nfreqs && !rc; i++) {
        rc = ld_params_set_num(p, "irregularity.frequency_hz", o->freqs[i]);
        if (!rc && !(irregs[i] = ld_irreg_from_params(p, length)))
            rc = LD_EINPUT;
    }
    if (!rc)
        rc = ld_params_set_num(p, "irregularity.frequency_hz", f0);
    return rc;
}

static void free_irregs(ld_irreg **irregs, size_t n)
{
    for (size_t i = 0; irregs && i < n; i++)
        ld_irreg_free(irregs[i]);
    free(irregs);
}

/* ---- the programs' two set-ups -------------------------------------------- */
static int sweep_bogie(cli *c, const options *o, const ld_sweep_opts *so, result *res, FILE **out)
{
    bogie_data D = {.irregs = calloc(o->nfreqs, sizeof *D.irregs)};
    sweep_model M = {"bogie", 2, 1, bogie_cols, bogie_hcols, 6, bogie_ws_alloc, bogie_ws_free,
                     bogie_run, &D, 0, 0};
    int rc = D.irregs ? ld_bogie_from_params(c->params, &D.m) : ld_error(LD_ENOMEM, "out of memory");
    const ld_params *p = c->params;
    /* contact.creep_law's choices are in the order of ld_creep_law. */
    D.law = (bogie_law){(ld_creep_law)ld_params_choice(p, "contact.creep_law"),
                        ld_params_num(p, "contact.friction"),
                        9.80665 * (ld_params_num(p, "body.mass") / 8 + ld_params_num(p, "bogie.mass") / 4 +
                                   ld_params_num(p, "wheelset.mass") / 2),
                        D.m.f11, D.m.f22};
    D.saturating = D.law.law != LD_CREEP_LINEAR;
    /* FASTSIM needs the contact patch, which the bogie model does not have. */
    if (!rc && D.law.law == LD_CREEP_FASTSIM)
        rc = ld_params_error(p, "contact.creep_law",
                             "--model bogie takes linear or a scaling law (she, exponential, polach)");
    /* The frame centre starts at s = 0; the leading axle runs to a + V t. */
    if (!rc)
        rc = make_irregs(c->params, o, D.m.a + D.m.V * longest_run(o, so) + 10, D.irregs);
    if (!rc) {
        run_all(&M, o, c->params, so, res);
        for (size_t i = 0; i < o->nfreqs && !rc; i++)
            if (res[i].rc)
                rc = ld_error(res[i].rc, "%s", res[i].msg);
    }
    if (!rc)
        warn_unconverged(c, o, so, res);
    if (!rc && (*out = cli_output_open(c))) {
        ld_tsv_header(*out, info.name, c->params);
        char note[200];
        snprintf(note, sizeof note, "single-bogie model, creep law %s (f11, f22 of the linear "
                 "model; static wheel load %.5g N); sine %.4g mm peak to peak",
                 ld_creep_law_name(D.law.law), D.law.N, 1e3 * ld_params_num(p, "irregularity.amplitude_pp"));
        ld_tsv_comment(*out, note);
        ld_tsv_comment(*out, "irregularity.type = sine, irregularity.frequency_hz = freq_hz of each row");
        write_table(*out, o, &M, res);
    }
    free_irregs(D.irregs, o->nfreqs);
    return rc;
}

/* ---- the full vehicle ------------------------------------------------------ */
static const char *const full_cols[] = {
    "freq_hz",  "ws1_ratio",        "ws2_ratio",        "ws3_ratio",       "ws4_ratio",
    "ws1_gain", "ws1_phase_deg",    "ws1_thd",          "bogie1_acc_ratio", "bogie2_acc_ratio",
    "body1_acc_ratio", "body2_acc_ratio"};
static const char *const full_hcols[] = {
    "t",     "s",         "w1",        "ws1_y",    "ws2_y",    "ws3_y",   "ws4_y",
    "bogie1_ay", "bogie2_ay", "body1_ay", "body2_ay", "w1_norm", "ws1_norm"};

typedef struct {
    ld_vehicle **models; /* one per frequency (each with its own sine) */
    const double *x0;    /* steady curving (or centred straight running) */
    double s0;           /* leading axle at t = 0 */
    const ld_sweep_opts *so;
    const double *freqs;
    double gap;          /* flange gap: histories also give w1 and ws1_y over it */
    const ld_params *p;  /* a flexible structure's keys (flex_run) */
} full_data;

typedef struct {
    ld_sweep *meas;
    FILE *hist;
    double gap;
} full_feed;

static int full_sample(const ld_vehicle_sample *smp, void *user)
{
    full_feed *F = user;
    double row[13] = {smp->t,           smp->s,           smp->w1,          smp->ws_y[0],
                      smp->ws_y[1],     smp->ws_y[2],     smp->ws_y[3],     smp->bogie_ay[0],
                      smp->bogie_ay[1], smp->body_ay[0],  smp->body_ay[1],  smp->w1 / F->gap,
                      smp->ws_y[0] / F->gap};
    if (F->hist)
        ld_tsv_row(F->hist, row, 13);
    return ld_sweep_add(F->meas, row + 2); /* 1 stops the run: measured */
}

static void *full_ws_alloc(const sweep_model *M)
{
    (void)M;
    static char none; /* the vehicle run owns its integrator */
    return &none;
}

static void full_ws_free(void *ws) { (void)ws; }

static int full_run(const sweep_model *M, void *ws, size_t i, ld_sweep *meas, FILE *hist)
{
    (void)ws;
    const full_data *D = M->data;
    double rate = 1 / ld_sweep_dt(meas);
    size_t n = ld_sweep_max_samples(D->so, D->freqs[i]);
    ld_vehicle_run_opts ro = {.t_end = (double)(n + 1) / rate, .rate_hz = rate, .s0 = D->s0,
                              .x0 = D->x0};
    full_feed F = {meas, hist, D->gap};
    return ld_vehicle_run(D->models[i], &ro, full_sample, &F, NULL);
}

/* ---- the full vehicle on a flexible structure ----------------------------------
 * The contact coupling (ld_tt_contact.h) with a moving window
 * (ld_tt_window.h): structure.length is the window's length.  The exchange
 * step H = integrator.track_dt rarely divides the sweep's sample interval,
 * so the samples are interpolated linearly between the exchange steps
 * around them (error (w H)^2 / 8 of the amplitude: 5e-6 at 10 Hz, 1e-4 s). */
typedef struct {
    ld_structure *s;
    ld_ttc *c;
    double *x0;
} flex_run_ws;

static void flex_free(flex_run_ws *w)
{
    ld_ttc_free(w->c);
    ld_structure_free(w->s);
    free(w->x0);
}

/* One exchange step's sample as a history row (t, s, the channels, the norms). */
static int flex_row(ld_ttc *c, double gap, double row[13])
{
    ld_vehicle_sample smp;
    int rc = ld_ttc_sample(c, &smp, NULL);
    double r[13] = {smp.t,           smp.s,           smp.w1,          smp.ws_y[0],
                    smp.ws_y[1],     smp.ws_y[2],     smp.ws_y[3],     smp.bogie_ay[0],
                    smp.bogie_ay[1], smp.body_ay[0],  smp.body_ay[1],  smp.w1 / gap,
                    smp.ws_y[0] / gap};
    memcpy(row, r, sizeof r);
    return rc;
}

static int flex_run(const sweep_model *M, void *ws, size_t i, ld_sweep *meas, FILE *hist)
{
    (void)ws;
    const full_data *D = M->data;
    const ld_vehicle *m = D->models[i];
    double dt = ld_sweep_dt(meas);
    size_t nmax = ld_sweep_max_samples(D->so, D->freqs[i]) + 1;
    flex_run_ws w = {0};
    int rc = (w.s = ld_structure_from_params(D->p)) && (w.c = ld_ttc_alloc(D->p, m, w.s)) ? LD_OK
                                                                                        : LD_EINPUT;
    if (!rc && !(w.x0 = calloc(ld_ttc_nstate(w.c), sizeof *w.x0)))
        rc = ld_error(LD_ENOMEM, "out of memory");
    if (!rc) {
        memcpy(w.x0, D->x0, ld_vehicle_nstate(m) * sizeof *w.x0);
        rc = ld_ttc_set_window(w.c, 1);
    }
    if (!rc)
        rc = ld_ttc_init(w.c, D->s0, w.x0, 1);
    double a[13], b[13];
    if (!rc)
        rc = flex_row(w.c, D->gap, b);
    memcpy(a, b, sizeof a);
    for (size_t k = 0; !rc && k < nmax; k++) {
        double t = (double)k * dt, row[13];
        /* the exchange steps around t: a at or before, b after (or at) */
        while (!rc && b[0] < t - 1e-9 * dt) {
            memcpy(a, b, sizeof a);
            if (!(rc = ld_ttc_step(w.c)))
                rc = flex_row(w.c, D->gap, b);
        }
        if (rc)
            break;
        double q = b[0] > a[0] ? (t - a[0]) / (b[0] - a[0]) : 1;
        for (int j = 0; j < 13; j++)
            row[j] = a[j] + q * (b[j] - a[j]);
        row[0] = t;
        if (hist)
            ld_tsv_row(hist, row, 13);
        if (ld_sweep_add(meas, row + 2))
            break;
    }
    flex_free(&w);
    return rc;
}

/* Where the runs go.  On a curve every run starts from steady curving on the
 * circular part, every axle on it, and must stay there: the circular part
 * is lengthened (radius and cant as given) to hold the longest run the
 * procedure may need, and the sine starts under the leading axle at t = 0
 * (irregularity.start).  On straight track the track is lengthened. */
static int place_runs(ld_params *p, double V, double tail, double trun, double *s0)
{
    const double margin = 20; /* m, clear of the transitions' ends */
    double need = tail + V * trun + 2 * margin;
    double len = ld_params_num(p, "track.length");
    int rc = LD_OK;
    if (ld_params_num(p, "track.radius") != 0) {
        double start = ld_params_num(p, "track.curve_start");
        double trans = ld_params_num(p, "track.transition_length");
        double clen = ld_params_num(p, "track.curve_length");
        if (clen - 2 * trans < need)
            rc = ld_params_set_num(p, "track.curve_length", clen = need + 2 * trans);
        *s0 = start + trans + tail + margin;
        if (!rc && len < start + clen + margin)
            rc = ld_params_set_num(p, "track.length", start + clen + margin);
    } else {
        *s0 = tail + margin;
        if (len < *s0 + V * trun + margin)
            rc = ld_params_set_num(p, "track.length", *s0 + V * trun + margin);
    }
    if (!rc)
        rc = ld_params_set_num(p, "irregularity.start", *s0);
    return rc;
}

/* A flexible structure's set-up: the contact coupling, straight track, a
 * window that holds the car with a period to spare at each end; *period and
 * *ndof of the window for the table's note. */
static int flex_check(const ld_params *p, double tail, double *period, size_t *ndof)
{
    if (strcmp(ld_params_text(p, "structure.coupling"), "contact") != 0)
        return ld_params_error(p, "structure.coupling", "sweep on a flexible structure takes "
                               "contact (the vehicle's own wheel-rail contact on the rails)");
    if (ld_params_num(p, "track.radius") != 0)
        return ld_params_error(p, "track.radius", "sweep on a flexible structure (structure.type "
                               "%s) needs straight track (radius 0)", ld_params_text(p, "structure.type"));
    ld_structure *s = ld_structure_from_params(p);
    if (!s)
        return LD_EINPUT;
    double L = ld_structure_length(s);
    *period = ld_structure_period(s);
    *ndof = ld_structure_ndof(s);
    ld_structure_free(s);
    if (L < tail + 4 * *period)
        return ld_params_error(p, "structure.length", "%g m: the moving window must hold the car "
                               "(%g m between its end axles) and two periods (%g m) at each end",
                               L, tail, *period);
    return LD_OK;
}

static int sweep_full(cli *c, const options *o, const ld_sweep_opts *so, result *res, FILE **out)
{
    ld_params *p = c->params;
    int flex = ld_structure_type_of(p) != LD_STRUCT_RIGID;
    full_data D = {.so = so, .freqs = o->freqs, .p = p};
    sweep_model M = {"full", 4, 4, full_cols, full_hcols, 13, full_ws_alloc, full_ws_free,
                     flex ? flex_run : full_run, &D, 0, 0};
    double period = 0;
    size_t ndof = 0;
    ld_irreg **irregs = calloc(o->nfreqs, sizeof *irregs);
    ld_vehicle **models = calloc(o->nfreqs, sizeof *models);
    ld_vehicle_ws_steady st[4];
    double *x0 = NULL;
    ld_track *track = NULL;
    ld_wr_table *wr = NULL;
    int rc = irregs && models ? LD_OK : ld_error(LD_ENOMEM, "out of memory");
    if (!rc && !(wr = ld_wr_table_from_params(p)))
        rc = LD_EINPUT;
    double frac = ld_params_num(p, "sweep.amplitude_gap");
    if (!rc && frac > 0)
        rc = ld_params_set_num(p, "irregularity.amplitude_pp", frac * ld_wr_table_flange_gap(wr));
    if (!rc) {
        ld_vehicle_parts parts = {.wr = wr};
        ld_vehicle *probe = ld_vehicle_alloc(p, &parts);
        rc = probe ? place_runs(p, ld_vehicle_speed(probe), ld_vehicle_axle_offset(probe, 3),
                                longest_run(o, so), &D.s0)
                   : LD_EINPUT;
        if (!rc && flex)
            rc = flex_check(p, ld_vehicle_axle_offset(probe, 3), &period, &ndof);
        ld_vehicle_free(probe);
    }
    if (!rc && !(track = ld_track_from_params(p)))
        rc = LD_EINPUT;
    if (!rc)
        rc = make_irregs(p, o, ld_track_length(track), irregs);
    for (size_t i = 0; i < o->nfreqs && !rc; i++) {
        ld_vehicle_parts parts = {wr, track, irregs[i]};
        if (!(models[i] = ld_vehicle_alloc_like(p, &parts, i ? models[0] : NULL)))
            rc = LD_EINPUT;
    }
    if (!rc && !(x0 = malloc(ld_vehicle_nstate(models[0]) * sizeof *x0)))
        rc = ld_error(LD_ENOMEM, "out of memory");
    if (!rc)
        rc = ld_vehicle_steady_on_track(models[0], x0, st);
    D.models = models;
    D.x0 = x0;
    if (!rc)
        D.gap = ld_vehicle_flange_gap(models[0]);
    if (!rc) {
        run_all(&M, o, p, so, res);
        for (size_t i = 0; i < o->nfreqs && !rc; i++)
            if (res[i].rc)
                rc = ld_error(res[i].rc, "%s", res[i].msg);
    }
    if (!rc)
        warn_unconverged(c, o, so, res);
    if (!rc && (*out = cli_output_open(c))) {
        char note[200];
        ld_tsv_header(*out, info.name, p);
        ld_tsv_comment(*out, "full vehicle; irregularity.type = sine, irregularity.frequency_hz = "
                             "freq_hz of each row");
        snprintf(note, sizeof note, "sine %.4g mm peak to peak = %.3f x the flange gap %.4g mm",
                 1e3 * ld_params_num(p, "irregularity.amplitude_pp"),
                 ld_params_num(p, "irregularity.amplitude_pp") / D.gap, 1e3 * D.gap);
        ld_tsv_comment(*out, note);
        snprintf(note, sizeof note,
                 "runs start at s = %.1f m (leading axle) from steady curving: y/gap = %.3f %.3f "
                 "%.3f %.3f", D.s0, st[0].y_norm, st[1].y_norm, st[2].y_norm, st[3].y_norm);
        ld_tsv_comment(*out, note);
        if (flex) {
            snprintf(note, sizeof note, "structure.type %s, coupling contact: a moving window of "
                     "%g m (%zu unknowns) shifted by %g m, exchange step %g s",
                     ld_params_text(p, "structure.type"), ld_params_num(p, "structure.length"),
                     ndof, period, ld_params_num(p, "integrator.track_dt"));
            ld_tsv_comment(*out, note);
        }
        write_table(*out, o, &M, res);
    }
    for (size_t i = 0; models && i < o->nfreqs; i++)
        ld_vehicle_free(models[i]);
    free(models);
    free_irregs(irregs, o->nfreqs);
    ld_track_free(track);
    ld_wr_table_free(wr);
    free(x0);
    return rc;
}

/* ---- a train ------------------------------------------------------------------ */
typedef struct {
    ld_train **trains; /* one per frequency */
    const double *x0;
    double s0;
    const ld_sweep_opts *so;
    const double *freqs;
    size_t car;        /* 0-based: the car whose history is saved */
} train_data;

typedef struct {
    ld_sweep *meas;
    FILE *hist;
    double *row;       /* 9 channels per car */
    size_t car;
} train_feed;

static int train_sample(const ld_train_sample *smp, void *user)
{
    train_feed *F = user;
    size_t n = 0;
    for (size_t k = 0; k < smp->ncars; k++) {
        const ld_vehicle_sample *c = &smp->car[k];
        F->row[n++] = c->w1;
        for (int i = 0; i < 4; i++)
            F->row[n++] = c->ws_y[i];
        for (int j = 0; j < 2; j++)
            F->row[n++] = c->bogie_ay[j];
        for (int j = 0; j < 2; j++)
            F->row[n++] = c->body_ay[j];
    }
    if (F->hist) {
        const ld_vehicle_sample *c = &smp->car[F->car];
        double h[11] = {smp->t, c->s};
        memcpy(h + 2, F->row + 9 * F->car, 9 * sizeof *h);
        ld_tsv_row(F->hist, h, 11);
    }
    return ld_sweep_add(F->meas, F->row);
}

static int train_run(const sweep_model *M, void *ws, size_t i, ld_sweep *meas, FILE *hist)
{
    (void)ws;
    const train_data *D = M->data;
    double rate = 1 / ld_sweep_dt(meas);
    size_t n = ld_sweep_max_samples(D->so, D->freqs[i]);
    ld_vehicle_run_opts ro = {.t_end = (double)(n + 1) / rate, .rate_hz = rate, .s0 = D->s0,
                              .x0 = D->x0};
    train_feed F = {meas, hist, malloc(nchannels(M) * sizeof(double)), D->car};
    int rc = F.row ? ld_train_run(D->trains[i], &ro, train_sample, &F, NULL)
                   : ld_error(LD_ENOMEM, "out of memory");
    free(F.row);
    return rc;
}

/* Column names: car K's as the single car's, then car<k>_ for every car. */
static char (*train_colnames(size_t ncars, const char **cols))[32]
{
    size_t per = 11, n = 1 + per * (ncars + 1);
    char(*names)[32] = calloc(n, sizeof *names);
    if (!names)
        return NULL;
    for (size_t j = 0; j < 1 + per; j++)
        snprintf(names[j], sizeof *names, "%s", full_cols[j]);
    for (size_t k = 0; k < ncars; k++)
        for (size_t j = 0; j < per; j++)
            snprintf(names[1 + per * (k + 1) + j], sizeof *names, "car%zu_%s", k + 1,
                     full_cols[1 + j]);
    for (size_t j = 0; j < n; j++)
        cols[j] = names[j];
    return names;
}

static const char *const train_hcols[] = {"t",         "s",         "w1",       "ws1_y",
                                          "ws2_y",     "ws3_y",     "ws4_y",    "bogie1_ay",
                                          "bogie2_ay", "body1_ay",  "body2_ay"};

static int sweep_train(cli *c, const options *o, const ld_sweep_opts *so0, result *res,
                       FILE **out, const ld_train *probe)
{
    ld_params *p = c->params;
    size_t nc = ld_train_ncars(probe), car = o->car ? o->car - 1 : 0;
    if (car >= nc)
        return ld_error(LD_EINPUT, "--car %zu: the train has %zu cars", car + 1, nc);
    /* the sine reaches the last car off/V after the first */
    ld_sweep_opts so = *so0;
    so.settle_s += ld_train_car_offset(probe, nc - 1) / ld_train_speed(probe);
    train_data D = {.so = &so, .freqs = o->freqs, .car = car};
    const char *cols[MAXCOL];
    char(*names)[32] = train_colnames(nc, cols);
    sweep_model M = {"train", 4, 4, cols, train_hcols, 11, full_ws_alloc, full_ws_free,
                     train_run, &D, nc, car};
    ld_irreg **irregs = calloc(o->nfreqs, sizeof *irregs);
    ld_train **trains = calloc(o->nfreqs, sizeof *trains);
    ld_vehicle_ws_steady *st = calloc(4 * nc, sizeof *st);
    double *x0 = NULL;
    ld_track *track = NULL;
    int rc = irregs && trains && st && names ? LD_OK : ld_error(LD_ENOMEM, "out of memory");
    double frac = ld_params_num(p, "sweep.amplitude_gap");
    double gap = ld_vehicle_flange_gap(ld_train_car(probe, 0));
    if (!rc && frac > 0)
        rc = ld_params_set_num(p, "irregularity.amplitude_pp", frac * gap);
    if (!rc)
        rc = place_runs(p, ld_train_speed(probe), ld_train_tail(probe), longest_run(o, &so), &D.s0);
    if (!rc && !(track = ld_track_from_params(p)))
        rc = LD_EINPUT;
    if (!rc)
        rc = make_irregs(p, o, ld_track_length(track), irregs);
    for (size_t i = 0; i < o->nfreqs && !rc; i++) {
        ld_vehicle_parts parts = {NULL, track, irregs[i]};
        if (!(trains[i] = ld_train_alloc(p, &parts)))
            rc = LD_EINPUT;
    }
    if (!rc && !(x0 = malloc(ld_train_nstate(trains[0]) * sizeof *x0)))
        rc = ld_error(LD_ENOMEM, "out of memory");
    if (!rc)
        rc = ld_train_steady_on_track(trains[0], x0, st);
    D.trains = trains;
    D.x0 = x0;
    if (!rc) {
        run_all(&M, o, p, &so, res);
        for (size_t i = 0; i < o->nfreqs && !rc; i++)
            if (res[i].rc)
                rc = ld_error(res[i].rc, "%s", res[i].msg);
    }
    if (!rc)
        warn_unconverged(c, o, &so, res);
    if (!rc && (*out = cli_output_open(c))) {
        char note[200];
        ld_tsv_header(*out, info.name, p);
        snprintf(note, sizeof note, "train of %zu cars, unprefixed columns car %zu; "
                 "irregularity.type = sine, irregularity.frequency_hz = freq_hz of each row",
                 nc, car + 1);
        ld_tsv_comment(*out, note);
        snprintf(note, sizeof note, "sine %.4g mm peak to peak = %.3f x car 1's flange gap %.4g mm",
                 1e3 * ld_params_num(p, "irregularity.amplitude_pp"),
                 ld_params_num(p, "irregularity.amplitude_pp") / gap, 1e3 * gap);
        ld_tsv_comment(*out, note);
        snprintf(note, sizeof note, "runs start at s = %.1f m (car 1's leading axle) from the "
                 "train's steady curving; settling %.3g s", D.s0, so.settle_s);
        ld_tsv_comment(*out, note);
        write_table(*out, o, &M, res);
    }
    for (size_t i = 0; trains && i < o->nfreqs; i++)
        ld_train_free(trains[i]);
    free(trains);
    free_irregs(irregs, o->nfreqs);
    ld_track_free(track);
    free(x0);
    free(st);
    free(names);
    return rc;
}

/* --linear: the linearisation about straight running, for the check of
 * the time runs at small amplitude; eval gives the four wheelsets' lateral
 * response at f (Hz). */
typedef int (*fr_eval_fn)(void *w, double f_hz, double complex H[4]);

static int straight_only(cli *c)
{
    if (ld_params_num(c->params, "track.radius") != 0)
        return ld_params_error(c->params, "track.radius",
                               "--linear linearises about straight running: needs radius 0");
    return LD_OK;
}

static int linear_table(cli *c, const options *o, FILE **out, const char *note, fr_eval_fn eval,
                        void *w)
{
    static const char *const cols[] = {"freq_hz", "ws1_gain", "ws1_phase_deg", "ws2_gain",
                                       "ws3_gain", "ws4_gain"};
    if (!(*out = cli_output_open(c)))
        return LD_OK;
    ld_tsv_header(*out, info.name, c->params);
    ld_tsv_comment(*out, note);
    ld_tsv_columns(*out, cols, 6);
    int rc = LD_OK;
    for (size_t i = 0; i < o->nfreqs && !rc; i++) {
        double complex H[4];
        rc = eval(w, o->freqs[i], H);
        double row[6] = {o->freqs[i], cabs(H[0]), carg(H[0]) * 180 / M_PI, cabs(H[1]),
                         cabs(H[2]), cabs(H[3])};
        if (!rc)
            ld_tsv_row(*out, row, 6);
    }
    return rc;
}

static const char *const ws_states[] = {"ws1.y", "ws2.y", "ws3.y", "ws4.y"};

static int train_fr_eval(void *w, double f_hz, double complex H[4])
{
    return ld_train_fr_eval(w, f_hz, H);
}

/* A train's (banded), car K's wheelsets. */
static int linear_train(cli *c, const options *o, FILE **out, const ld_train *t)
{
    size_t car = o->car ? o->car - 1 : 0, cars[4];
    if (car >= ld_train_ncars(t))
        return ld_error(LD_EINPUT, "--car %zu: the train has %zu cars", car + 1,
                        ld_train_ncars(t));
    int rc = straight_only(c);
    if (rc)
        return rc;
    for (int i = 0; i < 4; i++)
        cars[i] = car;
    ld_train_fr *w = ld_train_fr_alloc(t, ws_states, cars, 4);
    rc = w ? LD_OK : LD_ENUMERIC;
    char note[160];
    snprintf(note, sizeof note, "train of %zu cars, car %zu; linearisation about straight "
             "running (banded)", ld_train_ncars(t), car + 1);
    if (!rc)
        rc = linear_table(c, o, out, note, train_fr_eval, w);
    ld_train_fr_free(w);
    return rc;
}

static int vehicle_fr_eval(void *w, double f_hz, double complex H[4])
{
    return ld_vehicle_fr_eval(w, f_hz, H);
}

/* The single vehicle's. */
static int linear_full(cli *c, const options *o, FILE **out)
{
    int rc = straight_only(c);
    if (rc)
        return rc;
    ld_vehicle *m = ld_vehicle_alloc(c->params, NULL);
    ld_vehicle_fr *w = m ? ld_vehicle_fr_alloc(m, c->params, ws_states, 4) : NULL;
    rc = w ? LD_OK : LD_EINPUT;
    char note[160];
    if (!rc) {
        snprintf(note, sizeof note, "linearisation about straight running; translation identity "
                                    "residual %.2g", ld_vehicle_fr_identity_residual(w));
        rc = linear_table(c, o, out, note, vehicle_fr_eval, w);
    }
    ld_vehicle_fr_free(w);
    ld_vehicle_free(m);
    return rc;
}

int main(int argc, char **argv)
{
    options o = {.model = MODEL_FULL};
    cli c;
    FILE *f = NULL;
    result *res = NULL;
    int status = cli_parse(&c, &info, argc, argv, on_option, &o);
    if (status >= 0)
        goto cleanup;
    status = 2;
    if (!o.freqs && default_freqs(&o)) {
        cli_error(&c, "out of memory");
        status = 1;
        goto cleanup;
    }
    if (o.histdir && !o.nhfreqs && cli_list(&c, "--history-freqs", "1,2", &o.hfreqs, &o.nhfreqs))
        goto cleanup;
    if (check_options(&c, &o))
        goto cleanup;
    ld_sweep_opts so;
    ld_sweep_opts_from_params(c.params, &so);
    res = calloc(o.nfreqs, sizeof *res);
    int rc = res ? ld_params_set(c.params, "irregularity.type=sine")
                 : ld_error(LD_ENOMEM, "out of memory");
    gsl_set_error_handler_off(); /* failures come back as codes, before any thread starts */
    /* A train of more than one car takes the train's paths; a one-car train
     * from a vehicle file is that vehicle. */
    ld_train *train = NULL;
    if (!rc && o.model == MODEL_FULL && strcmp(ld_params_text(c.params, "train.cars"), "1") != 0) {
        if (!(train = ld_train_alloc(c.params, NULL)))
            rc = LD_EINPUT;
        else if (ld_train_ncars(train) == 1) {
            ld_params *one = ld_params_dup(ld_train_car_params(train, 0));
            rc = one ? LD_OK : ld_error(LD_ENOMEM, "out of memory");
            if (one) {
                ld_params_free(c.params);
                c.params = one;
            }
            ld_train_free(train);
            train = NULL;
        }
    }
    if (!rc && o.car > 1 && !train)
        rc = ld_error(LD_EINPUT, "--car %zu: one car only (train.cars)", o.car);
    if (!rc && ld_structure_type_of(c.params) != LD_STRUCT_RIGID &&
        (train || o.linear || o.model != MODEL_FULL))
        rc = ld_params_error(c.params, "structure.type", "sweep on a flexible structure runs one "
                             "car of the full model in time (not %s)", train ? "a train"
                             : o.linear ? "--linear" : "--model bogie");
    if (!rc)
        rc = train ? (o.linear ? linear_train(&c, &o, &f, train)
                               : sweep_train(&c, &o, &so, res, &f, train))
             : o.linear ? linear_full(&c, &o, &f)
             : o.model == MODEL_BOGIE ? sweep_bogie(&c, &o, &so, res, &f)
                                      : sweep_full(&c, &o, &so, res, &f);
    ld_train_free(train);
    if (rc) {
        if (f)
            cli_output_close(&c, f, 0);
        f = NULL;
        status = cli_fail(&c, rc);
        goto cleanup;
    }
    if (!f)
        goto cleanup; /* cli_output_open has said why */
    status = cli_output_close(&c, f, 1);
    f = NULL;
cleanup:
    free(res);
    free(o.freqs);
    free(o.hfreqs);
    cli_free(&c);
    return status;
}
