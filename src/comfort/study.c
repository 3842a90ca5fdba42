/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The design engine under sweep, compare and optimize: a design is the base
 * vehicle plus overrides; per design the chain of `analyze` (trim at the
 * modal-table speed, modes, trims and FRFs at each mission's mean speed,
 * mission-mean PSDs, indices, adhesion) with what does not depend on the
 * design (mission weights, weightings, the base's trim) prepared once. */
#include <complex.h>
#include "ridecomfort/study.h"

#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ridecomfort/analysis.h"
#include "ridecomfort/comfort.h"
#include "ridecomfort/frf.h"
#include "ridecomfort/modes.h"
#include "frf_batch.h"
#include "linearize_private.h"
#include "model_renew.h"
#include "modes_private.h"
#include "mission_private.h"
#include "trapezoid.h"

enum { N_OUT = 4 };   /* saddle x, saddle z, front tyre load, rear tyre load */

/* The lattice of mission series: h is LATTICE_STEP times the smallest reach
 * of a base series (each then covers the h / 2 about its wheelbase). */
enum { LATTICE_HALF = 32 };
#define LATTICE_STEP 1.5

struct rc_study {
    const rc_vehicle_source *src;
    rc_vehicle base;
    rc_study_options opt;
    int n_missions;
    rc_mission missions[RC_STUDY_MAX_MISSIONS];
    rc_mission_weights *weights[RC_STUDY_MAX_MISSIONS];
    double *w2;                 /* n_missions × 2 × n_f: |Wx|^2, |Wz|^2 */
    int n_speeds;               /* distinct linearisation speeds, speed[0] = frf_speed */
    double speed[RC_STUDY_MAX_MISSIONS + 1];
    bool speed_has_frf[RC_STUDY_MAX_MISSIONS + 1];
    int mission_speed[RC_STUDY_MAX_MISSIONS];
    rc_state guess;             /* the base's trim at frf_speed */
    rc_trim base_trim[RC_STUDY_MAX_MISSIONS + 1];  /* the base's trims at each speed, in analyze's order */
    rc_linear base_lin[RC_STUDY_MAX_MISSIONS + 1]; /* and its linearisations */
    /* their mass matrices' factors (have_mf), which designs with the same mass
     * matrix take (damping changes): no dpotrf, whose OpenBLAS buffer lock the
     * threads contend for */
    rc_mass_factor base_mf[RC_STUDY_MAX_MISSIONS + 1];
    bool have_mf[RC_STUDY_MAX_MISSIONS + 1];
    double *wa0;                /* n_missions × n_f: the weights at the base's mission wheelbases */
    double *w0;                 /* n_missions × 2 × n_f: in planes, real then imaginary parts */
    /* series about wheelbases p0 + q h, 0 < |q| <= LATTICE_HALF, for designs beyond the base's */
    double lattice_p0, lattice_h;
    _Atomic(struct weight_set *) lattice[2 * LATTICE_HALF + 1];
};

struct rc_study_workspace {
    int nf;
    double *w;                  /* n_missions × 2 × n_f: a mission's weights (planes) when not the base's */
    double *wa;                 /* n_missions × n_f */
    double complex *scratch;    /* n_f */
    double *g;                  /* n_missions × N_OUT × n_f: mission-mean PSDs of the outputs */
    const double *wa_k[RC_STUDY_MAX_MISSIONS], *w_k[RC_STUDY_MAX_MISSIONS]; /* each mission's weights in use */
    double wheelbase[RC_STUDY_MAX_MISSIONS + 1];
    double static_load[RC_STUDY_MAX_MISSIONS + 1][2];
    rc_model *m;                /* the last design's model, made again for the next */
    rc_status run;              /* a failure of the run (weights), not of the design */
};

const char *rc_study_mode_name(int k)
{
    static const char *const names[RC_STUDY_N_MODES] = { "bounce", "pitch", "front_hop", "rear_hop" };
    return k >= 0 && k < RC_STUDY_N_MODES ? names[k] : "?";
}

const char *rc_study_status_name(rc_status st)
{
    switch (st) {
    case RC_OK: return "ok";
    case RC_ERR_INPUT: return "invalid_input";
    case RC_ERR_NOMEM: return "out_of_memory";
    case RC_ERR_IO: return "io_error";
    case RC_ERR_NO_TRIM: return "no_trim";
    case RC_ERR_SINGULAR: return "singular";
    case RC_ERR_NOT_SPD: return "mass_not_spd";
    case RC_ERR_EIGEN: return "eigen_failed";
    case RC_ERR_UNSTABLE: return "unstable";
    default: return "failed";
    }
}

rc_study_options rc_study_defaults(void)
{
    rc_analysis_options a = rc_analysis_defaults();
    rc_study_options o = { a.grid, a.frf_speed, 1 };
    return o;
}

static void weight_set_destroy(struct weight_set *set);

void rc_study_destroy(rc_study *s)
{
    if (!s) return;
    for (int k = 0; k < s->n_missions; k++) rc_mission_weights_destroy(s->weights[k]);
    for (int q = 0; q < 2 * LATTICE_HALF + 1; q++) weight_set_destroy(atomic_load(&s->lattice[q]));
    free(s->w2);
    free(s->wa0);
    free(s->w0);
    free(s);
}

int rc_study_n_missions(const rc_study *s) { return s->n_missions; }
const rc_mission *rc_study_mission_at(const rc_study *s, int k) { return &s->missions[k]; }
const rc_vehicle *rc_study_base(const rc_study *s) { return &s->base; }

/* The linearisation speeds: frf_speed (modes), then each distinct mission mean. */
static void plan_speeds(rc_study *s)
{
    s->n_speeds = 1;
    s->speed[0] = s->opt.frf_speed;
    s->speed_has_frf[0] = false;
    for (int k = 0; k < s->n_missions; k++) {
        double V = rc_speed_mean(&s->missions[k].speed);
        int j = 1; /* as analyze: missions trim again even at frf_speed */
        while (j < s->n_speeds && s->speed[j] != V) j++;
        if (j == s->n_speeds) s->speed[s->n_speeds++] = V;
        s->speed_has_frf[j] = true;
        s->mission_speed[k] = j;
    }
}

/* Why the base design failed at speed v (nothing to add to out of memory). */
static void base_failed(char *why, size_t n, double v, rc_status st, const char *message)
{
    if (st != RC_ERR_NOMEM) snprintf(why, n, "base design at %g m/s%s%s", v, message[0] ? ": " : "", message);
}

static void saddle_outputs(rc_linear *lin);

/* The base's trims and linearisations at every speed, as linear_chain makes them. */
static rc_status base_chain(rc_study *s, char *why, size_t n)
{
    rc_model *m;
    rc_status st = rc_model_create(&s->base, &m);
    for (int j = 0; j < s->n_speeds && st == RC_OK; j++) {
        rc_trim *t = &s->base_trim[j];
        st = rc_trim_solve_from(m, s->speed[j], j ? &s->base_trim[0].state : NULL, t);
        if (st != RC_OK) base_failed(why, n, s->speed[j], st, t->message);
        else {
            rc_linearize(m, t, RC_LINEARIZE_STEP, &s->base_lin[j]);
            saddle_outputs(&s->base_lin[j]);
            s->have_mf[j] = rc_mass_factor_make(&s->base_lin[j], &s->base_mf[j]) == RC_OK;
        }
    }
    rc_model_destroy(m);
    return st;
}

static rc_status weights_at(const rc_study *s, int k, double p, double *wa, double *w, double complex *scratch);

/* The weights at the base's wheelbase of each mission: what every design
 * with that wheelbase (damping changes) gets, evaluated once. */
static rc_status base_weights(rc_study *s)
{
    size_t nf = (size_t)s->opt.grid.n, nm = (size_t)(s->n_missions ? s->n_missions : 1);
    s->wa0 = malloc(nm * nf * sizeof *s->wa0);
    s->w0 = malloc(nm * 2 * nf * sizeof *s->w0);
    double complex *scratch = malloc(nf * sizeof *scratch);
    rc_status st = s->wa0 && s->w0 && scratch ? RC_OK : RC_ERR_NOMEM;
    for (int k = 0; k < s->n_missions && st == RC_OK; k++)
        st = weights_at(s, k, s->base_trim[s->mission_speed[k]].wheelbase, &s->wa0[k * nf], &s->w0[2 * k * nf],
                        scratch);
    free(scratch);
    return st;
}

/* The set-up's work in parts: every mission's weights and |W|^2 at the
 * frequencies of one range (SETUP_CHUNK of them), every part alone. */
enum { SETUP_CHUNK = 32 };

typedef struct {
    rc_study *s;
    int parts;
    atomic_int next;
    atomic_int st;              /* rc_status of a failed part */
} setup_work;

static rc_status setup_part(rc_study *s, int i0, int i1)
{
    const size_t nf = (size_t)s->opt.grid.n;
    for (int k = 0; k < s->n_missions; k++) {
        const rc_mission *m = &s->missions[k];
        for (int i = i0; i < i1; i++) {
            double wx = rc_weighting_mag(m->weight_x, i * s->opt.grid.df);
            double wz = rc_weighting_mag(m->weight_z, i * s->opt.grid.df);
            s->w2[(2 * k) * nf + (size_t)i] = wx * wx;
            s->w2[(2 * k + 1) * nf + (size_t)i] = wz * wz;
        }
    }
    return rc_mission_weights_fill_all(s->weights, s->n_missions, i0, i1);
}

static void *setup_worker(void *arg)
{
    setup_work *w = arg;
    for (int t; (t = atomic_fetch_add(&w->next, 1)) < w->parts;) {
        int i0 = t * SETUP_CHUNK, i1 = i0 + SETUP_CHUNK;
        rc_status st = setup_part(w->s, i0, i1 < w->s->opt.grid.n ? i1 : w->s->opt.grid.n);
        if (st != RC_OK) atomic_store(&w->st, (int)st);
    }
    return NULL;
}

/* Every mission's weights about the base's wheelbase, in parts on up to
 * opt.jobs threads (the same bits for any count). */
static rc_status setup_missions(rc_study *s, double wheelbase)
{
    const int chunks = (s->opt.grid.n + SETUP_CHUNK - 1) / SETUP_CHUNK;
    setup_work w = { .s = s, .parts = s->n_missions ? chunks : 0 };
    for (int k = 0; k < s->n_missions; k++) {
        rc_status st = rc_mission_weights_alloc(&s->missions[k], s->opt.grid, wheelbase, &s->weights[k]);
        if (st != RC_OK) return st;
    }
    atomic_init(&w.next, 0);
    atomic_init(&w.st, RC_OK);
    pthread_t th[RC_STUDY_MAX_MISSIONS];
    int nt = 0;
    int want = s->opt.jobs < w.parts ? s->opt.jobs : w.parts;
    if (want > RC_STUDY_MAX_MISSIONS) want = RC_STUDY_MAX_MISSIONS;
    while (nt + 1 < want && pthread_create(&th[nt], NULL, setup_worker, &w) == 0) nt++;
    setup_worker(&w);
    for (int i = 0; i < nt; i++) pthread_join(th[i], NULL);
    return (rc_status)atomic_load(&w.st);
}

/* The lattice about the base series' wheelbase p0, none of its series made. */
static void plan_lattice(rc_study *s, double p0)
{
    s->lattice_p0 = p0;
    s->lattice_h = 0;
    for (int k = 0; k < s->n_missions; k++) {
        double h = LATTICE_STEP * rc_mission_weights_reach(s->weights[k]);
        if (k == 0 || h < s->lattice_h) s->lattice_h = h;
    }
}

rc_status rc_study_create(const rc_vehicle_source *src, const rc_mission *missions, int n_missions,
                          const rc_study_options *opt, rc_study **out, char *why, size_t n)
{
    *out = NULL;
    why[0] = 0;
    if (n_missions < 0 || n_missions > RC_STUDY_MAX_MISSIONS) {
        snprintf(why, n, "expected at most %d missions, found %d", RC_STUDY_MAX_MISSIONS, n_missions);
        return RC_ERR_INPUT;
    }
    rc_study *s = calloc(1, sizeof *s);
    if (!s) return RC_ERR_NOMEM;
    for (int q = 0; q < 2 * LATTICE_HALF + 1; q++) atomic_init(&s->lattice[q], NULL);
    s->src = src;
    s->opt = *opt;
    rc_diag_list d = { 0 };
    rc_status st = rc_vehicle_source_apply(src, NULL, 0, &s->base, &d);
    rc_diag_list_clear(&d);
    size_t nf = (size_t)opt->grid.n;
    if (st == RC_OK) st = (s->w2 = malloc((size_t)(n_missions ? n_missions : 1) * 2 * nf * sizeof *s->w2)) ? RC_OK : RC_ERR_NOMEM;
    rc_model *m = NULL;
    rc_trim t;
    if (st == RC_OK) st = rc_model_create(&s->base, &m);
    if (st == RC_OK) {
        st = rc_trim_solve(m, opt->frf_speed, &t);
        if (st != RC_OK) base_failed(why, n, opt->frf_speed, st, t.message);
    }
    rc_model_destroy(m);
    if (st == RC_OK) {
        s->guess = t.state;
        for (int k = 0; k < n_missions; k++) s->missions[k] = missions[k];
        s->n_missions = n_missions;
        st = setup_missions(s, t.wheelbase);
        if (st == RC_OK) plan_lattice(s, t.wheelbase);
    }
    if (st != RC_OK) { rc_study_destroy(s); return st; }
    plan_speeds(s);
    if ((st = base_chain(s, why, n)) == RC_OK) st = base_weights(s);
    if (st != RC_OK) { rc_study_destroy(s); return st; }
    *out = s;
    return RC_OK;
}

void rc_study_workspace_destroy(rc_study_workspace *ws)
{
    if (!ws) return;
    free(ws->w); free(ws->wa); free(ws->scratch); free(ws->g);
    rc_model_destroy(ws->m);
    free(ws);
}

rc_status rc_study_workspace_create(const rc_study *s, rc_study_workspace **out)
{
    *out = NULL;
    rc_study_workspace *ws = calloc(1, sizeof *ws);
    if (!ws) return RC_ERR_NOMEM;
    size_t nf = (size_t)s->opt.grid.n, nm = (size_t)(s->n_missions ? s->n_missions : 1);
    ws->nf = (int)nf;
    ws->w = malloc(nm * 2 * nf * sizeof *ws->w);
    ws->wa = malloc(nm * nf * sizeof *ws->wa);
    ws->scratch = malloc(nf * sizeof *ws->scratch);
    ws->g = malloc(nm * N_OUT * nf * sizeof *ws->g);
    if (!ws->w || !ws->wa || !ws->scratch || !ws->g) { rc_study_workspace_destroy(ws); return RC_ERR_NOMEM; }
    *out = ws;
    return RC_OK;
}

/* A numerical failure as the design's result. */
static void fail(rc_study_result *res, rc_status st, double speed, const char *detail)
{
    res->status = st;
    snprintf(res->message, sizeof res->message, "%s at %g m/s%s%s", rc_status_str(st), speed,
             detail && detail[0] ? ": " : "", detail ? detail : "");
}

static void take_modes(const rc_modes *md, rc_study_result *res)
{
    static const rc_mode_kind kinds[RC_STUDY_N_MODES] = { RC_MODE_BOUNCE, RC_MODE_PITCH, RC_MODE_FRONT_HOP,
                                                          RC_MODE_REAR_HOP };
    for (int k = 0; k < RC_STUDY_N_MODES; k++)
        for (int i = 0; i < md->n && !res->has_mode[k]; i++)
            if (md->mode[i].kind == kinds[k] && !md->mode[i].overdamped) {
                res->has_mode[k] = true;
                res->mode_freq_hz[k] = md->mode[i].frequency_hz;
                res->mode_damping[k] = md->mode[i].damping_ratio;
            }
}

/* lin's outputs cut to the saddle's two (rows 0, 1), the only ones the
 * engine reads, so that the FRFs make no residues for the others (each
 * row's the same); lin unchanged when either is missing. */
static void saddle_outputs(rc_linear *lin)
{
    int row[2] = { -1, -1 };
    for (int o = 0; o < lin->n_out; o++) {
        if (!strcmp(lin->out_name[o], "saddle_x") && row[0] < 0) row[0] = o;
        if (!strcmp(lin->out_name[o], "saddle_z") && row[1] < 0) row[1] = o;
    }
    if (row[0] < 0 || row[1] < 0) return;
    double D[2][RC_NQ];
    for (int r = 0; r < 2; r++) memcpy(D[r], &lin->D[row[r] * RC_NQ], sizeof D[r]);
    memcpy(lin->D, D, sizeof D);
    snprintf(lin->out_name[0], sizeof lin->out_name[0], "saddle_x");
    snprintf(lin->out_name[1], sizeof lin->out_name[1], "saddle_z");
    lin->n_out = 2;
}

/* The rows of the four outputs in lin's FRFs; false when one is missing. */
static bool frf_select(const rc_linear *lin, int sel[N_OUT])
{
    sel[0] = sel[1] = -1;
    sel[2] = lin->n_out;
    sel[3] = lin->n_out + 1;
    for (int o = 0; o < lin->n_out; o++) {
        if (!strcmp(lin->out_name[o], "saddle_x")) sel[0] = o;
        if (!strcmp(lin->out_name[o], "saddle_z")) sel[1] = o;
    }
    return sel[0] >= 0 && sel[1] >= 0;
}

static void mean_psd4(int m, const double *Hc, const double *wa, const double *w, size_t n, double *g);

/* Mission k's weights at this design's wheelbase at its speed: the base's
 * when the wheelbase is the base's (damping changes), else evaluated. */
static rc_status mission_weights(const rc_study *s, rc_study_workspace *ws, int k)
{
    const size_t nf = (size_t)ws->nf;
    const int j = s->mission_speed[k];
    ws->wa_k[k] = &s->wa0[k * nf];
    ws->w_k[k] = &s->w0[2 * k * nf];
    if (ws->wheelbase[j] == s->base_trim[j].wheelbase) return RC_OK;
    rc_status st = weights_at(s, k, ws->wheelbase[j], &ws->wa[k * nf], &ws->w[2 * k * nf], ws->scratch);
    ws->wa_k[k] = &ws->wa[k * nf];
    ws->w_k[k] = &ws->w[2 * k * nf];
    return st;
}

/* The missions at one speed, fed the FRF grid a chunk at a time. */
typedef struct {
    const rc_study *s;
    rc_study_workspace *ws;
    int n, k[RC_STUDY_MAX_MISSIONS];
} psd_feed;

/* Each mission's mean PSDs of the four outputs over the chunk's frequencies. */
static void psd_chunk(void *ctx, int i0, int m, const double *Hc)
{
    const psd_feed *pf = ctx;
    rc_study_workspace *ws = pf->ws;
    const size_t nf = (size_t)ws->nf;
    for (int q = 0; q < pf->n; q++) {
        const int k = pf->k[q];
        mean_psd4(m, Hc, &ws->wa_k[k][i0], &ws->w_k[k][i0], nf, &ws->g[(size_t)k * N_OUT * nf + (size_t)i0]);
    }
}

/* The mean PSDs of every mission at speed j from its FRF f (rows sel); the
 * run's failure in ws->run. */
static bool mission_psds(const rc_study *s, rc_study_workspace *ws, int j, const rc_frf *f, const int *sel)
{
    psd_feed pf = { s, ws, 0, { 0 } };
    for (int k = 0; k < s->n_missions; k++)
        if (s->mission_speed[k] == j) {
            rc_status st = mission_weights(s, ws, k);
            if (st != RC_OK) { ws->run = st; return false; }
            pf.k[pf.n++] = k;
        }
    return pf.n == 0 || rc_frf_eval_grid_chunks(f, ws->nf, s->opt.grid.df, N_OUT, sel, psd_chunk, &pf);
}

/* The base's mass matrix factor at speed j, for a design whose mass matrix
 * is the base's (checked bit for bit where it is used), or NULL. */
static const rc_mass_factor *base_factor(const rc_study *s, int j)
{
    return s->have_mf[j] ? &s->base_mf[j] : NULL;
}

/* FRFs of the four outputs for the np speeds js[], created together (their
 * QRs interleaved, the same bits as one by one), and from them the mean
 * PSDs of the missions at those speeds; false after the first failure in
 * speed order (in res, or the run's in ws->run). */
static bool frf_outputs(const rc_study *s, rc_study_workspace *ws, const rc_linear *lin, const int *js, int np,
                        rc_study_result *res)
{
    const rc_linear *lp[RC_FRF_BATCH_MAX] = { 0 };
    const rc_mass_factor *mf[RC_FRF_BATCH_MAX] = { 0 };
    rc_frf *f[RC_FRF_BATCH_MAX];
    rc_status st[RC_FRF_BATCH_MAX];
    for (int i = 0; i < np; i++) {
        lp[i] = &lin[i];
        mf[i] = base_factor(s, js[i]);
    }
    rc_frf_create_fast_n(np, lp, mf, f, st);
    bool ok = true;
    for (int i = 0; i < np; i++) {
        int sel[N_OUT];
        rc_status e = !frf_select(&lin[i], sel) ? RC_ERR_SINGULAR : st[i];
        if (ok && e != RC_OK) {
            fail(res, e, s->speed[js[i]], NULL);
            ok = false;
        }
        if (ok && !mission_psds(s, ws, js[i], f[i], sel)) ok = false;
        rc_frf_destroy(f[i]);
    }
    return ok;
}

/* Trim and linearisation at speed j into *tt, *lin (the trim's status). */
static rc_status trim_lin(const rc_study *s, const rc_model *m, bool damping_only, int j, const rc_trim *t0,
                          rc_trim *tt, rc_linear *lin)
{
    if (damping_only) {
        /* dampers do no work at trim: the base's trim and every term but
         * the rate terms are this design's, bit for bit */
        *tt = s->base_trim[j];
        *lin = s->base_lin[j];
        rc_linearize_rates(m, tt, RC_LINEARIZE_STEP, lin);
        return RC_OK;
    }
    /* as analyze: the modal-table speed from the solver's own start, the
     * others from that trim, so every row equals analyze's digits */
    rc_status ts = rc_trim_solve_from(m, s->speed[j], j ? &t0->state : NULL, tt);
    if (ts == RC_OK) {
        rc_linearize_noncyclic(m, tt, RC_LINEARIZE_STEP, lin); /* what the FRFs and modes read */
        saddle_outputs(lin);
    }
    return ts;
}

/* Trims, modes and FRFs at every speed; false after a failure (in res), the
 * first in speed order as if each speed's FRFs were made before the next trim. */
static bool linear_chain(const rc_study *s, rc_study_workspace *ws, const rc_model *m, bool damping_only,
                         rc_study_result *res)
{
    rc_trim t0, t;
    rc_linear lin[RC_FRF_BATCH_MAX];
    int js[RC_FRF_BATCH_MAX], np = 0;
    for (int j = 0; j < s->n_speeds; j++) {
        rc_trim *tt = j ? &t : &t0;
        rc_linear *l = &lin[np];
        rc_status ts = trim_lin(s, m, damping_only, j, &t0, tt, l);
        if (ts != RC_OK) { /* reported after the earlier speeds' FRFs */
            if (frf_outputs(s, ws, lin, js, np, res)) fail(res, ts, s->speed[j], tt->message);
            return false;
        }
        if (j == 0) {
            rc_modes md;
            rc_status st = rc_modes_table_fast(m, tt, l, base_factor(s, j), &md);
            if (st != RC_OK) { fail(res, st, s->speed[j], NULL); return false; }
            take_modes(&md, res);
        }
        ws->wheelbase[j] = tt->wheelbase;
        ws->static_load[j][0] = l->static_load[0];
        ws->static_load[j][1] = l->static_load[1];
        if (s->speed_has_frf[j]) js[np++] = j;
        if ((np == RC_FRF_BATCH_MAX || (j == s->n_speeds - 1 && np > 0)) && !frf_outputs(s, ws, lin, js, np, res))
            return false;
        if (np == RC_FRF_BATCH_MAX) np = 0;
    }
    return true;
}

/* The weights of every mission about one wheelbase. */
typedef struct weight_set {
    rc_mission_weights *mw[RC_STUDY_MAX_MISSIONS];
} weight_set;

static void weight_set_destroy(weight_set *set)
{
    if (!set) return;
    for (int k = 0; k < RC_STUDY_MAX_MISSIONS; k++) rc_mission_weights_destroy(set->mw[k]);
    free(set);
}

/* Every mission's series about wheelbase p, all missions filled at once
 * (the same bits as one by one). */
static rc_status weight_set_create(const rc_study *s, double p, weight_set **out)
{
    weight_set *set = *out = calloc(1, sizeof *set);
    rc_status st = set ? RC_OK : RC_ERR_NOMEM;
    for (int k = 0; k < s->n_missions && st == RC_OK; k++)
        st = rc_mission_weights_alloc(&s->missions[k], s->opt.grid, p, &set->mw[k]);
    if (st == RC_OK) st = rc_mission_weights_fill_all(set->mw, s->n_missions, 0, s->opt.grid.n);
    if (st != RC_OK) { weight_set_destroy(set); *out = NULL; }
    return st;
}

/* The series about the lattice wheelbase nearest to p, p0 + q h: made by
 * the first design that needs them and kept (their values depend on q
 * alone, not on which design or thread made them); NULL beyond the lattice. */
static rc_status lattice_set(const rc_study *s, double p, const weight_set **out)
{
    *out = NULL;
    if (!(s->lattice_h > 0)) return RC_OK;
    double q = floor((p - s->lattice_p0) / s->lattice_h + 0.5);
    if (!(fabs(q) <= LATTICE_HALF)) return RC_OK;
    _Atomic(weight_set *) *slot = (_Atomic(weight_set *) *)&s->lattice[(int)q + LATTICE_HALF];
    weight_set *set = atomic_load_explicit(slot, memory_order_acquire);
    if (!set) {
        rc_status st = weight_set_create(s, s->lattice_p0 + q * s->lattice_h, &set);
        if (st != RC_OK) return st;
        weight_set *none = NULL;
        if (!atomic_compare_exchange_strong_explicit(slot, &none, set, memory_order_acq_rel, memory_order_acquire)) {
            weight_set_destroy(set);
            set = none;
        }
    }
    *out = set;
    return RC_OK;
}

/* Weights of mission k at wheelbase p, w in planes (real parts, then
 * imaginary): from the base's series when it covers p, else from the
 * lattice's, else computed for this design alone (through scratch, n_f);
 * no result depends on another design or on the order of designs. */
static rc_status weights_at(const rc_study *s, int k, double p, double *wa, double *w, double complex *scratch)
{
    const rc_mission_weights *mw = s->weights[k];
    if (!rc_mission_weights_covers(mw, p)) {
        const weight_set *set;
        rc_status st = lattice_set(s, p, &set);
        if (st != RC_OK) return st;
        if (!set || !rc_mission_weights_covers(set->mw[k], p)) {
            const int nf = s->opt.grid.n;
            if ((st = rc_mission_weights_exact(mw, p, wa, scratch)) != RC_OK) return st;
            for (int i = 0; i < nf; i++) {
                w[i] = creal(scratch[i]);
                w[nf + i] = cimag(scratch[i]);
            }
            return RC_OK;
        }
        mw = set->mw[k];
    }
    rc_mission_weights_eval_planes(mw, p, wa, w);
    return RC_OK;
}

/* rc_mean_psd (comfort.c) without the no-wheelbase-filtering limit of the
 * four outputs over m <= RC_FRF_CHUNK frequencies of a chunk (Hc in planes,
 * rc_frf_eval_grid_chunks) into g[o n + i], the weights w in planes (n
 * apart): written on the real and imaginary parts so that it vectorises, the
 * same operations (the complex product of -fcx-limited-range: re = a c - b
 * d, im = a d + b c), so the same bits; no FMA contraction in ISO C. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__ELF__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
static void mean_psd4(int m, const double *Hc, const double *wa, const double *w, size_t n, double *g)
{
    enum { C = RC_FRF_CHUNK };
    const double *wr = w, *wi = w + n;
    for (int o = 0; o < N_OUT; o++) {
        const double *f = &Hc[(2 * (2 * o)) * C], *r = &Hc[(2 * (2 * o + 1)) * C];
        double *psd = &g[(size_t)o * n];
        for (int i = 0; i < m; i++) {
            double fr = f[i], fi = f[C + i], rr = r[i], ri = -r[C + i]; /* conj(hr) */
            double af = fr * fr + fi * fi;
            double ar = rr * rr + ri * ri;
            double cr = fr * rr - fi * ri, ci = fr * ri + fi * rr;
            double p = (af + ar) * wa[i] + 2 * (cr * wr[i] - ci * wi[i]);
            psd[i] = p < 0 ? 0 : p; /* rounding only: the exact value is a mean of |.|^2 */
        }
    }
}

/* The terms of rc_weighted_rms(n, df, psd, RC_W_NONE, fmax) of the two
 * tyre loads' PSDs p0, p1 for intervals c0..c1-1 into t[k][0..1] (|W| = 1
 * exactly: y = psd; intervals from cut on cut at fmax, none from end on). */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__ELF__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
static void rms_terms(double df, double fmax, int cut, int end, const double *p0, const double *p1, int c0, int c1,
                      double t[][2])
{
    for (int i = c0; i < c1 && i < cut; i++) { /* whole intervals: h = df, t = 1 exactly */
        t[i - c0][0] = 0.5 * df * (2 * p0[i - 1] + (p0[i] - p0[i - 1]));
        t[i - c0][1] = 0.5 * df * (2 * p1[i - 1] + (p1[i] - p1[i - 1]));
    }
    for (int i = c0 > cut ? c0 : cut; i < c1 && i < end; i++) {
        double f0 = i * df - df, h = fmax - f0, tt = h / df;
        t[i - c0][0] = 0.5 * h * (2 * p0[i - 1] + tt * (p0[i] - p0[i - 1]));
        t[i - c0][1] = 0.5 * h * (2 * p1[i - 1] + tt * (p1[i] - p1[i - 1]));
    }
}

/* Up to MISSION_GROUP missions' sums side by side: per mission the four of
 * its indices (trapezoid.h) and the two of its adhesion, each in the order
 * of the intervals, so that their chains of additions overlap. A sum past
 * its own last interval adds +0: a sum from +0 is never -0, so s + 0 = s
 * exactly, the same bits as each sum alone. */
enum { MISSION_GROUP = 4 };

typedef struct {
    double idx[MISSION_GROUP][RC_INDEX_CHUNK][4], rms[MISSION_GROUP][RC_INDEX_CHUNK][2];
} group_terms;

/* The adhesion sums' intervals: over the whole grid (fmax its last
 * frequency), none from end on, cut from cut on. */
typedef struct {
    double df, fmax;
    int end, cut;
} rms_plan;

/* Mission q0 + q's terms of intervals c0..c1-1 (zero past its own). */
static void group_chunk(const rc_study_workspace *ws, const rc_index_plan *pl, const rms_plan *rp, int q0, int gn,
                        int c0, int c1, group_terms *t)
{
    const size_t nf = (size_t)ws->nf;
    const double df = rp->df, fmax = rp->fmax;
    const int end = rp->end, cut = rp->cut;
    for (int q = 0; q < gn; q++) {
        const double *g = &ws->g[(size_t)(q0 + q) * N_OUT * nf];
        const int e = c1 < pl[q].end ? c1 : pl[q].end > c0 ? pl[q].end : c0;
        if (e > c0) rc_index_terms(&pl[q], c0, e, t->idx[q]);
        memset(t->idx[q][e - c0], 0, (size_t)(c1 - e) * sizeof t->idx[q][0]);
        if (c1 > end) memset(t->rms[q], 0, sizeof t->rms[q]); /* before the terms up to end */
        rms_terms(df, fmax, cut, end, &g[2 * nf], &g[3 * nf], c0, c1, t->rms[q]);
    }
}

static void group_results(const rc_study *s, const rc_study_workspace *ws, int q0, int gn, rc_study_result *res)
{
    const size_t nf = (size_t)ws->nf;
    rc_index_plan pl[MISSION_GROUP];
    double acc[MISSION_GROUP][4] = { { 0 } }, accr[MISSION_GROUP][2] = { { 0 } };
    rms_plan rp = { s->opt.grid.df, (ws->nf - 1) * s->opt.grid.df, 0, 0 };
    rp.end = rc_trapezoid_first(ws->nf, rp.df, rp.fmax, false);
    rp.cut = rc_trapezoid_first(rp.end, rp.df, rp.fmax, true);
    int last = rp.end;
    for (int q = 0; q < gn; q++) {
        const int k = q0 + q;
        const double *g = &ws->g[(size_t)k * N_OUT * nf];
        rc_index_plan_init(&pl[q], &s->missions[k], ws->nf, s->opt.grid.df, &s->w2[2 * k * nf],
                           &s->w2[(2 * k + 1) * nf], &g[0], &g[nf]);
        if (pl[q].end > last) last = pl[q].end;
    }
    group_terms t;
    memset(&t.idx[gn], 0, (size_t)(MISSION_GROUP - gn) * sizeof t.idx[0]); /* lanes of no mission */
    memset(&t.rms[gn], 0, (size_t)(MISSION_GROUP - gn) * sizeof t.rms[0]);
    for (int c0 = 1; c0 < last; c0 += RC_INDEX_CHUNK) {
        const int c1 = last - c0 < RC_INDEX_CHUNK ? last : c0 + RC_INDEX_CHUNK;
        group_chunk(ws, pl, &rp, q0, gn, c0, c1, &t);
        for (int k = 0; k < c1 - c0; k++)
            for (int q = 0; q < MISSION_GROUP; q++) {
                for (int c = 0; c < 4; c++) acc[q][c] += t.idx[q][k][c];
                for (int c = 0; c < 2; c++) accr[q][c] += t.rms[q][k][c];
            }
    }
    for (int q = 0; q < gn; q++) {
        const int k = q0 + q, j = s->mission_speed[k];
        rc_study_mission *out = &res->mission[k];
        rc_indices idx = rc_indices_from_sums(&s->missions[k], acc[q]);
        out->index_I = idx.index_I;
        out->index_I0 = idx.index_I0;
        out->index_Q = idx.index_Q;
        out->index_Q0 = idx.index_Q0;
        for (int w = 0; w < 2; w++) out->adhesion[w] = sqrt(accr[q][w]) / ws->static_load[j][w];
    }
}

/* Every mission's indices and adhesion from its mean PSDs (mission_psds). */
static void mission_results(const rc_study *s, const rc_study_workspace *ws, rc_study_result *res)
{
    for (int q0 = 0; q0 < s->n_missions; q0 += MISSION_GROUP)
        group_results(s, ws, q0, s->n_missions - q0 < MISSION_GROUP ? s->n_missions - q0 : MISSION_GROUP, res);
}

/* Whether v is the base with other damping coefficients only (suspension
 * dampers, tyre radial damping): forces that vanish at trim, where every
 * rate is zero but surge and wheel spin, which move no damper. */
static bool damping_only(const rc_vehicle *base, const rc_vehicle *v)
{
    rc_vehicle b = *base;
    b.front.damping = v->front.damping;
    b.rear.damping = v->rear.damping;
    b.front_tyre.radial_damping = v->front_tyre.radial_damping;
    b.rear_tyre.radial_damping = v->rear_tyre.radial_damping;
    return memcmp(&b, v, sizeof b) == 0;
}

rc_status rc_study_eval_vehicle(const rc_study *s, rc_study_workspace *ws, const rc_vehicle *v,
                                rc_study_result *res)
{
    memset(res, 0, sizeof *res);
    rc_status st = ws->m ? rc_model_renew(ws->m, v) : rc_model_create(v, &ws->m);
    if (st != RC_OK) {
        rc_model_destroy(ws->m);
        ws->m = NULL;
        return st;
    }
    const rc_model *m = ws->m;
    ws->run = RC_OK;
    if (linear_chain(s, ws, m, damping_only(&s->base, v), res))
        mission_results(s, ws, res);
    else if (ws->run != RC_OK)
        st = ws->run;
    else if (res->status == RC_ERR_NOMEM)
        st = RC_ERR_NOMEM; /* the run's failure, not the design's */
    return st;
}

rc_status rc_study_eval(const rc_study *s, rc_study_workspace *ws, const rc_override *ov, int n,
                        rc_study_result *res, rc_diag_list *diags)
{
    rc_vehicle v;
    rc_status st = rc_vehicle_source_apply(s->src, ov, n, &v, diags);
    if (st != RC_OK) return st;
    return rc_study_eval_vehicle(s, ws, &v, res);
}
