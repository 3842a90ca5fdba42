/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The paper's targets measured on a vehicle through the public API: Table 1
 * (modes at 20 m/s), Fig. 2 (FRF peaks and magnitudes), Fig. 4 (correlated
 * FRF magnitudes), Table 3 (I0, Q0 of the four missions) and the Fig. 12
 * trends on the main-road mission. Shared by the fit and by the test that
 * checks vehicles/scooter150.yaml. */
#include "targets.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* Cossalter et al. (2006), Table 1: bounce, pitch, rear hop, front hop */
const double rc_paper_mode_hz[4] = { 2.74, 3.53, 7.10, 13.78 };
const double rc_paper_mode_zeta[4] = { 0.30, 0.33, 0.70, 0.39 };
/* Table 3: uniform, mean-speed, main road, urban */
const double rc_paper_I0[4] = { 315.0, 316.8, 345.4, 280.1 };
const double rc_paper_Q0[4] = { 16.6, 16.3, 19.0, 13.8 };
/* Fig. 2c: peaks of |H_z,f| */
const double rc_paper_hzf_peaks[2] = { 3.2, 15.7 };
/* Fig. 12 sample points (the paper's plotted ranges) */
const double rc_fig12_kr[RC_FIG12_NKR] = { 10000, 12000, 14000, 16000, 18000, 20000 };

static const rc_mode_kind kinds[4] = { RC_MODE_BOUNCE, RC_MODE_PITCH, RC_MODE_REAR_HOP, RC_MODE_FRONT_HOP };

rc_status rc_targets_setup(rc_targets_ctx *c, const char *src_dir, const rc_vehicle *v)
{
    static const char *const names[4] = { "uniform", "mean-speed", "main-road", "urban" };
    rc_diag_list d = { 0 };
    char path[1024];
    memset(c, 0, sizeof *c);
    for (int k = 0; k < 4; k++) {
        snprintf(path, sizeof path, "%s/vehicles/missions/%s.yaml", src_dir, names[k]);
        if (rc_config_load_mission(path, &c->missions[k], &d) != RC_OK) return RC_ERR_INPUT;
    }
    c->grid = rc_analysis_defaults().grid;
    rc_model *m;
    rc_status st = rc_model_create(v, &m);
    if (st != RC_OK) return st;
    rc_trim t;
    st = rc_trim_solve(m, 20, &t);
    rc_model_destroy(m);
    if (st != RC_OK) return st;
    if ((st = rc_design_workspace_create(c->missions, 4, c->grid, t.wheelbase, &c->ws4)) != RC_OK) return st;
    return rc_design_workspace_create(&c->missions[2], 1, c->grid, t.wheelbase, &c->ws_main);
}

void rc_targets_teardown(rc_targets_ctx *c)
{
    rc_design_workspace_destroy(c->ws4);
    rc_design_workspace_destroy(c->ws_main);
}

static rc_status main_road_I0(rc_targets_ctx *c, const rc_vehicle *v, const rc_state *guess, double *I0)
{
    rc_model *m;
    rc_status st = rc_model_create(v, &m);
    if (st != RC_OK) return st;
    rc_indices idx;
    st = rc_design_indices(c->ws_main, m, guess, &idx);
    rc_model_destroy(m);
    *I0 = idx.index_I0;
    return st;
}

/* Fig. 12: I0 of the main-road mission at the corners of the paper's ranges */
static rc_status fig12(rc_targets_ctx *c, const rc_vehicle *v, const rc_state *guess, rc_measured *o)
{
    rc_vehicle w = *v;
    rc_status st;
    w.front.damping = 500;
    if ((st = main_road_I0(c, &w, guess, &o->I0_cf[0])) != RC_OK) return st;
    w.front.damping = 1000;
    if ((st = main_road_I0(c, &w, guess, &o->I0_cf[1])) != RC_OK) return st;
    w = *v;
    w.rear.damping = 1000;
    if ((st = main_road_I0(c, &w, guess, &o->I0_cr[0])) != RC_OK) return st;
    w.rear.damping = 1800;
    if ((st = main_road_I0(c, &w, guess, &o->I0_cr[1])) != RC_OK) return st;
    w = *v;
    for (int i = 0; i < RC_FIG12_NKR; i++) {
        w.rear.stiffness = rc_fig12_kr[i];
        if ((st = main_road_I0(c, &w, guess, &o->I0_kr[i])) != RC_OK) return st;
    }
    w = *v;
    w.front.stiffness = 10000;
    if ((st = main_road_I0(c, &w, guess, &o->I0_kf10)) != RC_OK) return st;
    if ((st = main_road_I0(c, v, guess, &o->I0_ref_main)) != RC_OK) return st;
    double ref = o->I0_ref_main;
    o->trend[0] = (o->I0_cf[1] - o->I0_cf[0]) / ref;                                  /* rises with front damping */
    o->trend[1] = (fabs(o->I0_cf[1] - o->I0_cf[0]) - fabs(o->I0_cr[1] - o->I0_cr[0])) / ref; /* front > rear */
    double mid = INFINITY;
    for (int i = 1; i + 1 < RC_FIG12_NKR; i++) mid = fmin(mid, o->I0_kr[i]);
    o->trend[2] = (fmin(o->I0_kr[0], o->I0_kr[RC_FIG12_NKR - 1]) - mid) / ref;        /* interior minimum */
    o->trend[3] = (ref - o->I0_kf10) / ref;                                             /* softer front: lower */
    return RC_OK;
}

/* parabolic refinement of a grid maximum at i of y(f) = y[i] on step h */
static double refine(const double *y, int i, double f0, double h)
{
    double a = y[i - 1], b = y[i], cc = y[i + 1], den = a - 2 * b + cc;
    return f0 + h * (i + (den < 0 ? 0.5 * (a - cc) / den : 0));
}

/* the largest local maximum of y on [lo, hi] (Hz), refined; NAN if none */
static double peak_in(const double *y, int n, double h, double lo, double hi)
{
    int best = -1;
    for (int i = 1; i + 1 < n; i++) {
        double f = i * h;
        if (f < lo || f > hi || !(y[i] >= y[i - 1] && y[i] > y[i + 1])) continue;
        if (best < 0 || y[i] > y[best]) best = i;
    }
    return best < 0 ? NAN : refine(y, best, 0, h);
}

#define NF 1001 /* 0-20 Hz in 0.02 Hz */

static void frf_features(const rc_linear *lin, const rc_frf *f, double f_pitch, rc_measured *o)
{
    static double mag[4][NF], corr[6][NF];
    const double h = 0.02, speeds[3] = { 5, 20, 35 };
    int sx = -1, sz = -1;
    for (int k = 0; k < lin->n_out; k++) {
        if (!strcmp(lin->out_name[k], "saddle_x")) sx = k;
        if (!strcmp(lin->out_name[k], "saddle_z")) sz = k;
    }
    int sel[2] = { sx, sz };
    o->max_frf = o->max_corr = 0;
    for (int i = 0; i < NF; i++) {
        double complex H[4];
        rc_frf_eval_outputs(f, i * h, 2, sel, H); /* [x front, x rear, z front, z rear] */
        for (int k = 0; k < 4; k++) {
            mag[k][i] = cabs(H[k]);
            o->max_frf = fmax(o->max_frf, mag[k][i]);
        }
        for (int s = 0; s < 3; s++) {
            double complex rot = cexp(-I * 2 * M_PI * i * h * o->wheelbase / speeds[s]);
            corr[2 * s][i] = cabs(H[0] + H[1] * rot);
            corr[2 * s + 1][i] = cabs(H[2] + H[3] * rot);
            o->max_corr = fmax(o->max_corr, fmax(corr[2 * s][i], corr[2 * s + 1][i]));
        }
    }
    o->hzf_peak[0] = peak_in(mag[2], NF, h, 1.5, 6);
    o->hzf_peak[1] = peak_in(mag[2], NF, h, 9, 20);
    /* |H_x,r| near the pitch frequency: the largest value on f_pitch +- 0.5 Hz
     * against the lowest one in the 1.5 Hz after it (0 when |H_x,r| only rises) */
    int i0 = (int)ceil((f_pitch - 0.5) / h), i1 = (int)floor((f_pitch + 0.5) / h), b = i0;
    for (int i = i0; i <= i1; i++)
        if (mag[1][i] > mag[1][b]) b = i;
    double lo = mag[1][b];
    for (int i = b; i < NF && i * h <= b * h + 1.5; i++) lo = fmin(lo, mag[1][i]);
    o->hxr_prominence = (mag[1][b] - lo) / mag[1][b];
    /* a smooth measure for the fit: the steepest fall of ln |H_x,r| (per Hz)
     * on [f_pitch - 0.5, f_pitch + 0.7]; negative when it only rises */
    o->hxr_fall = o->hxr_rise = -INFINITY;
    for (int i = i0; i < NF - 1 && i * h <= f_pitch + 0.7; i++)
        if (i * h >= f_pitch - 0.3) o->hxr_fall = fmax(o->hxr_fall, (log(mag[1][i]) - log(mag[1][i + 1])) / h);
    /* and the steepest rise on [f_pitch - 0.5, f_pitch + 0.3]: both > 0 put a peak near f_pitch */
    for (int i = i0; i < NF - 1 && i * h <= f_pitch + 0.3; i++)
        o->hxr_rise = fmax(o->hxr_rise, (log(mag[1][i + 1]) - log(mag[1][i])) / h);
    o->hxr_peak_hz = peak_in(mag[1], NF, h, f_pitch - 0.5, f_pitch + 0.5);
}

/* the trims at the missions' end speeds (5 and 35 m/s): a vehicle whose
 * suspension reaches a stop there has no linear analysis of the missions */
static void end_trims(rc_model *m, const rc_vehicle *v, rc_measured *o)
{
    static const double speeds[2] = { 5, 35 };
    const double stroke[2] = { v->front.stroke, v->rear.stroke };
    for (int s = 0; s < 2; s++) {
        rc_trim t;
        bool ok = rc_trim_solve(m, speeds[s], &t) == RC_OK;
        for (int k = 0; k < 2; k++) o->travel[s][k] = ok ? t.forces.travel[k] / stroke[k] : NAN;
    }
}

rc_status rc_targets_measure(rc_targets_ctx *c, const rc_vehicle *v, rc_measured *o)
{
    memset(o, 0, sizeof *o);
    rc_model *m;
    rc_status st = rc_model_create(v, &m);
    if (st != RC_OK) return st;
    rc_trim t;
    rc_linear lin;
    rc_modes md;
    rc_frf *f = NULL;
    if ((st = rc_trim_solve(m, 20, &t)) != RC_OK) goto done;
    rc_linearize(m, &t, RC_LINEARIZE_STEP, &lin);
    if ((st = rc_modes_compute(m, &t, &lin, &md)) != RC_OK) goto done;
    o->wheelbase = t.wheelbase;
    end_trims(m, v, o);
    for (int k = 0; k < 4; k++) {
        o->mode_hz[k] = o->mode_zeta[k] = NAN;
        for (int i = 0; i < md.n; i++)
            if (md.mode[i].kind == kinds[k] && !md.mode[i].overdamped && isnan(o->mode_hz[k])) {
                o->mode_hz[k] = md.mode[i].frequency_hz;
                o->mode_zeta[k] = md.mode[i].damping_ratio;
            }
        if (isnan(o->mode_hz[k])) { st = RC_ERR_EIGEN; goto done; }
    }
    if ((st = rc_frf_create(&lin, &f)) != RC_OK) goto done;
    frf_features(&lin, f, o->mode_hz[1], o);
    rc_indices idx[4];
    if ((st = rc_design_indices(c->ws4, m, &t.state, idx)) != RC_OK) goto done;
    for (int k = 0; k < 4; k++) {
        o->I0[k] = idx[k].index_I0;
        o->Q0[k] = idx[k].index_Q0;
    }
    st = fig12(c, v, &t.state, o);
done:
    rc_frf_destroy(f);
    rc_model_destroy(m);
    return st;
}

static int report_line(FILE *fp, const char *what, double got, double want, double tol, bool rel, bool *all)
{
    double e = rel ? (got - want) / want : got - want;
    bool ok = fabs(e) <= tol;
    *all = *all && ok;
    return fprintf(fp, "%-34s %10.4g %10.4g %+9.4g %s\n", what, got, want, rel ? 100 * e : e, ok ? "ok" : "FAIL");
}

bool rc_targets_report(FILE *fp, const rc_measured *o, unsigned *trends)
{
    static const char *const mn[4] = { "bounce", "pitch", "rear hop", "front hop" };
    static const char *const mi[4] = { "uniform", "mean-speed", "main-road", "urban" };
    bool all = true;
    char what[80];
    fprintf(fp, "%-34s %10s %10s %9s\n", "target", "measured", "paper", "error");
    for (int k = 0; k < 4; k++) {
        snprintf(what, sizeof what, "Table 1 %s [Hz] (+-3 %%)", mn[k]);
        report_line(fp, what, o->mode_hz[k], rc_paper_mode_hz[k], RC_TOL_MODE_HZ, true, &all);
        snprintf(what, sizeof what, "Table 1 %s damping (+-0.05)", mn[k]);
        report_line(fp, what, o->mode_zeta[k], rc_paper_mode_zeta[k], RC_TOL_MODE_ZETA, false, &all);
    }
    for (int k = 0; k < 2; k++) {
        snprintf(what, sizeof what, "Fig. 2c |H_z,f| peak %d [Hz] (+-0.3)", k + 1);
        report_line(fp, what, o->hzf_peak[k], rc_paper_hzf_peaks[k], RC_TOL_PEAK_HZ, false, &all);
    }
    /* a local maximum within f_pitch +- 0.5 Hz, 2 % above the dip after it */
    bool pk = !isnan(o->hxr_peak_hz) && o->hxr_prominence >= RC_MIN_HXR_PROMINENCE;
    all = all && pk;
    fprintf(fp, "%-34s %10.4g %10.4g %+9.4g %s\n", "Fig. 2b |H_x,r| peak [Hz] (+-0.5)", o->hxr_peak_hz, o->mode_hz[1],
            o->hxr_peak_hz - o->mode_hz[1], !isnan(o->hxr_peak_hz) ? "ok" : "FAIL");
    fprintf(fp, "%-34s %10.4g %10s %9s %s\n", "Fig. 2b |H_x,r| peak prominence", o->hxr_prominence, ">= 0.02", "", pk ? "ok" : "FAIL");
    bool a1 = o->max_frf <= 800, a2 = o->max_corr <= 1400;
    all = all && a1 && a2;
    fprintf(fp, "%-34s %10.4g %10s %9s %s\n", "Fig. 2 max |H| [1/s^2]", o->max_frf, "<= 800", "", a1 ? "ok" : "FAIL");
    fprintf(fp, "%-34s %10.4g %10s %9s %s\n", "Fig. 4 max |H*| [1/s^2]", o->max_corr, "<= 1400", "", a2 ? "ok" : "FAIL");
    for (int k = 0; k < 4; k++) {
        snprintf(what, sizeof what, "Table 3 I0 %s (+-10 %%)", mi[k]);
        report_line(fp, what, o->I0[k], rc_paper_I0[k], RC_TOL_I0, true, &all);
    }
    report_line(fp, "I0 main/mean (+-2 %)", o->I0[2] / o->I0[1], rc_paper_I0[2] / rc_paper_I0[1], RC_TOL_RATIO, true, &all);
    report_line(fp, "I0 urban/mean (+-2 %)", o->I0[3] / o->I0[1], rc_paper_I0[3] / rc_paper_I0[1], RC_TOL_RATIO, true, &all);
    report_line(fp, "Q0 main/mean (+-2 %)", o->Q0[2] / o->Q0[1], rc_paper_Q0[2] / rc_paper_Q0[1], RC_TOL_RATIO, true, &all);
    report_line(fp, "Q0 urban/mean (+-2 %)", o->Q0[3] / o->Q0[1], rc_paper_Q0[3] / rc_paper_Q0[1], RC_TOL_RATIO, true, &all);
    for (int sp = 0; sp < 2; sp++)
        for (int k = 0; k < 2; k++) {
            double tr = o->travel[sp][k];
            bool ok = tr >= RC_MIN_TRAVEL_CHECK && tr <= 1 - RC_MIN_TRAVEL_CHECK;
            all = all && ok;
            fprintf(fp, "%-34s %10.4g %10s %9s %s\n", sp ? (k ? "trim rear travel/stroke at 35 m/s" : "trim front travel/stroke at 35 m/s")
                                                          : (k ? "trim rear travel/stroke at 5 m/s" : "trim front travel/stroke at 5 m/s"),
                    tr, "0.04-0.96", "", ok ? "ok" : "FAIL");
        }
    static const char *const tn[4] = { "Fig. 12 dI0 front damping 500->1000", "Fig. 12 |dI0 front| - |dI0 rear|",
                                       "Fig. 12 rear stiffness interior min", "Fig. 12 I0 drop, front 17.65->10 kN/m" };
    *trends = 0;
    for (int k = 0; k < 4; k++) {
        bool ok = o->trend[k] > 0;
        if (ok) *trends |= 1u << k;
        fprintf(fp, "%-34s %+9.3f%% %10s %9s %s\n", tn[k], 100 * o->trend[k], "> 0", "", ok ? "ok" : "FAIL");
    }
    return all;
}
