/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The figures of the method, built from analysis results through the
 * plotting module: one function per kind of figure. */
#include "figures.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "text.h"

/* ---- figures ---- */

static int speed_index(const rc_results *r, double V)
{
    for (int s = 0; s < r->n_speeds; s++)
        if (fabs(r->speeds[s] - V) < 1e-9) return s;
    return -1;
}

static const rc_mission_result *mission_by_name(const rc_results *r, const char *name)
{
    for (int k = 0; k < r->n_missions; k++)
        if (!strcmp(r->missions[k].mission.name, name)) return &r->missions[k];
    return NULL;
}

/* Missions of a section: the named ones that are in the run, in the
 * template's order, or all when it names none. When it names missions and
 * none of them is in the run, the run's first mission (rc_section_note says
 * so): a figure never goes empty. */
int rc_section_missions(const rc_results *r, const rc_section *s, const rc_mission_result **out)
{
    int n = 0;
    if (s->n_missions == 0)
        for (int k = 0; k < r->n_missions && n < RC_TPL_MAX_LIST; k++) out[n++] = &r->missions[k];
    for (int k = 0; k < s->n_missions; k++) {
        const rc_mission_result *m = mission_by_name(r, s->missions[k]);
        if (m) out[n++] = m;
    }
    if (n == 0 && r->n_missions > 0) out[n++] = &r->missions[0];
    return n;
}

bool rc_section_note(const rc_results *r, const rc_section *s, char *out, size_t size)
{
    char missing[400] = "";
    int n_missing = 0, n_found = 0;
    for (int k = 0; k < s->n_missions; k++) {
        if (mission_by_name(r, s->missions[k])) { n_found++; continue; }
        size_t len = strlen(missing);
        snprintf(missing + len, sizeof missing - len, "%s'%s'", n_missing ? ", " : "", s->missions[k]);
        n_missing++;
    }
    if (n_missing == 0 || r->n_missions == 0) return false;
    if (n_found)
        snprintf(out, size, "mission%s %s not in this run: left out of the section", n_missing > 1 ? "s" : "",
                 missing);
    else
        snprintf(out, size, "mission%s %s not in this run: the section shows '%s', the run's first mission",
                 n_missing > 1 ? "s" : "", missing, r->missions[0].mission.name);
    return true;
}

/* Speeds of a section: its own, or all the run's when it names none. */
static int section_speeds(const rc_results *r, const rc_section *s, const double **out)
{
    *out = s->n_speeds ? s->speeds : r->speeds;
    return s->n_speeds ? s->n_speeds : r->n_speeds;
}

static void freq_axis(double *f, const rc_results *r)
{
    for (int i = 0; i < r->n_f; i++) f[i] = i * r->df;
}

static void mode_markers(rc_panel *p, const rc_results *r, double lo, double hi)
{
    for (int i = 0; i < r->modes.n; i++) {
        const rc_mode *m = &r->modes.mode[i];
        if (!m->overdamped && m->frequency_hz >= lo && m->frequency_hz <= hi) rc_panel_vline(p, m->frequency_hz, m->name);
    }
}

void rc_fig_low_coherence(rc_panel *p, const rc_results *r, int o, int k, const double *fr, double *coh, bool legend)
{
    if (!r->measured || !r->coherence) return;
    for (int i = 0; i < r->n_f; i++) coh[i] = r->coherence[((size_t)i * r->n_out + o) * 2 + k];
    char lab[120], csv[120];
    snprintf(lab, sizeof lab, "\u03b3<sup>2</sup> &lt; %g", r->coherence_min);
    snprintf(csv, sizeof csv, "coherence %s %s [1]", r->out_name[o], k ? "rear" : "front");
    rc_panel_flag_bands(p, legend ? lab : NULL, csv, r->n_f, fr, coh, r->coherence_min);
}

static const char *axis_name(int o, const rc_results *r)
{
    return o == r->saddle_x ? "horizontal" : "vertical";
}

rc_figure *rc_fig_frf(const rc_report_ctx *c, const rc_section *s, const char *name, double w)
{
    const rc_results *r = c->r;
    rc_figure *f = rc_figure_create(name, w, 600, 4, 2);
    double *fr = malloc((size_t)r->n_f * sizeof *fr), *mag = malloc((size_t)r->n_f * sizeof *mag),
           *ph = malloc(2 * (size_t)r->n_f * sizeof *ph), *pf = malloc(2 * (size_t)r->n_f * sizeof *pf);
    if (!f || !fr || !mag || !ph || !pf) {
        free(fr); free(mag); free(ph); free(pf);
        rc_figure_destroy(f);
        return NULL;
    }
    freq_axis(fr, r);
    static const char *const in[2] = { "f", "r" };
    static const char *const letter[4] = { "a)", "b)", "c)", "d)" };
    for (int a = 0; a < 2; a++) {
        int o = a ? r->saddle_z : r->saddle_x;
        for (int k = 0; k < 2; k++) {
            int np = 0;
            for (int i = 0; i < r->n_f; i++) {
                double complex h = r->H[((size_t)i * r->n_out + o) * 2 + k];
                mag[i] = cabs(h);
                double a_ = i ? carg(h) : NAN;
                /* a jump across +-pi: break the line there */
                if (np > 0 && isfinite(ph[np - 1]) && fabs(a_ - ph[np - 1]) > M_PI) {
                    pf[np] = fr[i];
                    ph[np++] = NAN;
                }
                pf[np] = fr[i];
                ph[np++] = a_;
            }
            char lab[160], csv[96];
            rc_panel *pm = rc_figure_panel(f, 2 * a, k), *pp = rc_figure_panel(f, 2 * a + 1, k);
            snprintf(lab, sizeof lab, "%s |<i>H</i><sub>%s,%s</sub>|", letter[2 * a + k], a ? "z" : "x", in[k]);
            rc_panel_title(pm, lab);
            snprintf(lab, sizeof lab, "%s acc. [(m/s<sup>2</sup>)/m]", a ? "vertical" : "horizontal");
            snprintf(csv, sizeof csv, "|H_%s,%s| [(m/s^2)/m]", a ? "z" : "x", in[k]);
            rc_panel_x_axis(pm, "Frequency [Hz]", "frequency [Hz]", RC_SCALE_LINEAR, s->freq_lo, s->freq_hi);
            rc_panel_y_axis(pm, lab, csv, RC_SCALE_LINEAR, NAN, NAN);
            rc_panel_series(pm, NULL, r->n_f, fr, mag, 5, RC_LINE_SOLID);
            mode_markers(pm, r, s->freq_lo, s->freq_hi);
            snprintf(csv, sizeof csv, "phase H_%s,%s [rad]", a ? "z" : "x", in[k]);
            rc_panel_x_axis(pp, "Frequency [Hz]", "frequency [Hz]", RC_SCALE_LINEAR, s->freq_lo, s->freq_hi);
            rc_panel_y_axis(pp, "phase [rad]", csv, RC_SCALE_LINEAR, -M_PI, M_PI);
            rc_panel_y_pi(pp);
            rc_panel_series(pp, NULL, np, pf, ph, 5, RC_LINE_SOLID);
            rc_fig_low_coherence(pm, r, o, k, fr, mag, a == 0 && k == 0);
            rc_fig_low_coherence(pp, r, o, k, fr, mag, false);
        }
    }
    free(fr); free(mag); free(ph); free(pf);
    return f;
}

rc_figure *rc_fig_nyquist(const rc_report_ctx *c, const rc_section *s, const char *name, double w)
{
    const rc_results *r = c->r;
    rc_figure *f = rc_figure_create(name, w, 270, 1, 2);
    int n = r->n_f, o = r->saddle_z;
    double *xf = malloc(4 * (size_t)n * sizeof *xf);
    if (!f || !xf) { free(xf); rc_figure_destroy(f); return NULL; }
    double *yf = xf + n, *xr = yf + n, *yr = xr + n;
    double p = r->trim.wheelbase, V = s->speed;
    int im = (int)lround(s->nyquist_freq / r->df);
    if (im >= n) im = n - 1;
    double fm = im * r->df;
    double complex hf_m = 0, hr_m = 0;
    rc_panel *pa = rc_figure_panel(f, 0, 0), *pb = rc_figure_panel(f, 0, 1);
    for (int which = 0; which < 2; which++) {
        for (int i = 0; i < n; i++) {
            double complex hf = r->H[((size_t)i * r->n_out + o) * 2], hr = r->H[((size_t)i * r->n_out + o) * 2 + 1];
            if (which) {
                double complex rot = cexp(-I * 2 * M_PI * i * r->df * p / V);
                hr *= rot;
                double complex sum = hf + hr;
                xr[i] = creal(sum);
                yr[i] = cimag(sum);
            } else {
                xr[i] = creal(hr);
                yr[i] = cimag(hr);
            }
            xf[i] = creal(hf);
            yf[i] = cimag(hf);
            if (i == im) { hf_m = hf; hr_m = hr; }
        }
        rc_panel *pn = which ? pb : pa;
        char lab[200];
        rc_panel_polar(pn);
        if (!which) {
            snprintf(lab, sizeof lab, "a) <i>H</i><sub>z,f</sub>, <i>H</i><sub>z,r</sub>; vectors at %.4g Hz", fm);
            rc_panel_title(pn, lab);
            rc_panel_x_axis(pn, NULL, "Re H [(m/s^2)/m]", RC_SCALE_LINEAR, NAN, NAN);
            rc_panel_y_axis(pn, NULL, "Im H [(m/s^2)/m]", RC_SCALE_LINEAR, NAN, NAN);
            rc_panel_series(pn, "<i>H</i><sub>z,f</sub>", n, xf, yf, 5, RC_LINE_SOLID);
            rc_panel_series(pn, "<i>H</i><sub>z,r</sub>", n, xr, yr, 4, RC_LINE_DASHED);
            rc_panel_vector(pn, 0, 0, creal(hf_m), cimag(hf_m), "<i>H</i><sub>z,f</sub>", 5);
            rc_panel_vector(pn, 0, 0, creal(hr_m), cimag(hr_m), "<i>H</i><sub>z,r</sub>", 4);
        } else {
            snprintf(lab, sizeof lab, "b) <i>H</i>*<sub>z</sub> at %.4g m/s; vectors at %.4g Hz", V, fm);
            rc_panel_title(pn, lab);
            rc_panel_x_axis(pn, NULL, "Re H [(m/s^2)/m]", RC_SCALE_LINEAR, NAN, NAN);
            rc_panel_y_axis(pn, NULL, "Im H [(m/s^2)/m]", RC_SCALE_LINEAR, NAN, NAN);
            rc_panel_series(pn, "<i>H</i>*<sub>z</sub>", n, xr, yr, 3, RC_LINE_SOLID);
            rc_panel_vector(pn, 0, 0, creal(hf_m), cimag(hf_m), "<i>H</i><sub>z,f</sub>", 5);
            rc_panel_vector(pn, creal(hf_m), cimag(hf_m), creal(hf_m + hr_m), cimag(hf_m + hr_m),
                            "<i>H</i><sub>z,r</sub>e<sup>\u2212i\u03c9p/V</sup>", 4);
            rc_panel_vector(pn, 0, 0, creal(hf_m + hr_m), cimag(hf_m + hr_m), "<i>H</i>*<sub>z</sub>", 3);
        }
    }
    free(xf);
    return f;
}

/* A figure of two panels side by side, a) horizontal and b) vertical, and
 * the results' frequency axis in *fr (NULL, nothing allocated, when out of
 * memory). */
static rc_figure *hv_figure(const rc_results *r, const char *name, double w, double **fr)
{
    rc_figure *f = rc_figure_create(name, w, 240, 1, 2);
    *fr = malloc((size_t)r->n_f * sizeof **fr);
    if (!f || !*fr) { free(*fr); rc_figure_destroy(f); return NULL; }
    freq_axis(*fr, r);
    return f;
}

/* Panel a (0 horizontal, 1 vertical) of an hv_figure, titled, its frequency
 * axis over the section's range. */
static rc_panel *hv_panel(rc_figure *f, const rc_section *s, int a)
{
    rc_panel *p = rc_figure_panel(f, 0, a);
    rc_panel_title(p, a ? "b) vertical" : "a) horizontal");
    rc_panel_x_axis(p, "Frequency [Hz]", "frequency [Hz]", RC_SCALE_LINEAR, s->freq_lo, s->freq_hi);
    return p;
}

/* Two panels (horizontal, vertical) of a quantity per speed. */
rc_figure *rc_fig_per_speed(const rc_report_ctx *c, const rc_section *s, const char *name, double w, bool psd)
{
    const rc_results *r = c->r;
    double *fr;
    rc_figure *f = hv_figure(r, name, w, &fr);
    if (!f) return NULL;
    for (int a = 0; a < 2; a++) {
        int o = a ? r->saddle_z : r->saddle_x;
        rc_panel *p = hv_panel(f, s, a);
        char lab[160], csv[96];
        if (psd) {
            snprintf(lab, sizeof lab, "PSD of %s acc. [(m/s<sup>2</sup>)<sup>2</sup>/Hz]", axis_name(o, r));
            snprintf(csv, sizeof csv, "PSD %s [(m/s^2)^2/Hz]", axis_name(o, r));
        } else {
            snprintf(lab, sizeof lab, "|<i>H</i>*<sub>%s</sub>| [(m/s<sup>2</sup>)/m]", a ? "z" : "x");
            snprintf(csv, sizeof csv, "|H*_%s| [(m/s^2)/m]", a ? "z" : "x");
        }
        rc_panel_y_axis(p, lab, csv, RC_SCALE_LINEAR, NAN, NAN);
        const double *speeds;
        int ns = section_speeds(r, s, &speeds);
        for (int k = 0; k < ns; k++) {
            int si = speed_index(r, speeds[k]);
            if (si < 0) continue;
            const double *y = psd ? &r->acc_psd[((size_t)si * r->n_acc + o) * r->n_f]
                                  : &r->corr_mag[((size_t)si * r->n_acc + o) * r->n_f];
            snprintf(lab, sizeof lab, "%g m/s", speeds[k]);
            rc_panel_series(p, lab, r->n_f, fr, y, k + 1, (rc_line_style)(k % 4));
        }
    }
    free(fr);
    return f;
}

rc_figure *rc_fig_road(const rc_report_ctx *c, const rc_section *s, const char *name, double w)
{
    const rc_results *r = c->r;
    rc_figure *f = rc_figure_create(name, w, 250, 1, 1);
    if (!f) return NULL;
    rc_panel *p = rc_figure_panel(f, 0, 0);
    char lab[200];
    snprintf(lab, sizeof lab, "Road: %s", r->speed_road.name);
    rc_panel_title(p, lab);
    double lo = s->freq_lo > 0 ? s->freq_lo : 0.1;
    rc_panel_x_axis(p, "Frequency [Hz]", "frequency [Hz]", RC_SCALE_LOG, lo, s->freq_hi);
    rc_panel_y_axis(p, "PSD of road profile [m<sup>2</sup>/Hz]", "road PSD [m^2/Hz]", RC_SCALE_LOG, NAN, NAN);
    int n = 200;
    double fr[200], g[200];
    for (int i = 0; i < n; i++) fr[i] = lo * pow(s->freq_hi / lo, i / (n - 1.0));
    const double *speeds;
    int ns = section_speeds(r, s, &speeds);
    for (int k = 0; k < ns; k++) {
        for (int i = 0; i < n; i++) g[i] = rc_road_psd_hz(&r->speed_road, fr[i], speeds[k]);
        snprintf(lab, sizeof lab, "%g m/s", speeds[k]);
        rc_panel_series(p, lab, n, fr, g, k + 1, (rc_line_style)(k % 4));
    }
    return f;
}

rc_figure *rc_fig_missions(const rc_report_ctx *c, const rc_section *s, const char *name, double w, mission_plot kind)
{
    const rc_results *r = c->r;
    const rc_mission_result *ms[RC_TPL_MAX_LIST];
    int nm = rc_section_missions(r, s, ms);
    double *fr;
    rc_figure *f = hv_figure(r, name, w, &fr);
    if (!f) return NULL;
    for (int a = 0; a < 2; a++) {
        int o = a ? r->saddle_z : r->saddle_x;
        rc_panel *p = hv_panel(f, s, a);
        char lab[200], csv[96];
        snprintf(lab, sizeof lab, "mean PSD of %s acc. [(m/s<sup>2</sup>)<sup>2</sup>/Hz]", axis_name(o, r));
        snprintf(csv, sizeof csv, "mean PSD %s [(m/s^2)^2/Hz]", axis_name(o, r));
        rc_panel_y_axis(p, lab, csv, RC_SCALE_LINEAR, NAN, NAN);
        for (int k = 0; k < nm; k++) {
            const rc_mission_result *m = ms[k];
            char mn[96];
            rc_text_escape(m->mission.name, mn, sizeof mn);
            if (kind == WEIGHTED) {
                snprintf(lab, sizeof lab, "%s", "non-weighted");
                rc_panel_series(p, lab, r->n_f, fr, &m->psd_mean[(size_t)o * r->n_f], 5, RC_LINE_SOLID);
                snprintf(lab, sizeof lab, "weighted (%s, k = %g)", rc_weighting_name(a ? m->mission.weight_z : m->mission.weight_x),
                         a ? m->mission.kz : m->mission.kx);
                rc_panel_series(p, lab, r->n_f, fr, &m->psd_weighted[(size_t)a * r->n_f], 4, RC_LINE_DASHED);
                break;
            }
            rc_panel_series(p, mn, r->n_f, fr, &m->psd_mean[(size_t)o * r->n_f], k + 1, (rc_line_style)(k % 4));
            if (kind == MEAN_WITH_LIMIT) {
                snprintf(lab, sizeof lab, "%s, no wheelbase filtering", mn);
                rc_panel_series(p, lab, r->n_f, fr, &m->psd_nowb[(size_t)o * r->n_f], k + 1, RC_LINE_DASHED);
            }
        }
    }
    free(fr);
    return f;
}

rc_figure *rc_fig_density(const rc_report_ctx *c, const rc_section *s, const char *name, double w)
{
    const rc_mission_result *ms[RC_TPL_MAX_LIST];
    int nm = rc_section_missions(c->r, s, ms);
    rc_figure *f = rc_figure_create(name, w, 230, 1, 1);
    if (!f) return NULL;
    rc_panel *p = rc_figure_panel(f, 0, 0);
    rc_panel_x_axis(p, "Forward speed [m/s]", "speed [m/s]", RC_SCALE_LINEAR, NAN, NAN);
    rc_panel_y_axis(p, "Probability density [1/(m/s)]", "density [1/(m/s)]", RC_SCALE_LINEAR, NAN, NAN);
    double v[401], d[401];
    for (int k = 0; k < nm; k++) {
        const rc_speed_density *sd = &ms[k]->mission.speed;
        for (int i = 0; i <= 400; i++) {
            v[i] = sd->vmin + (sd->vmax - sd->vmin) * i / 400.0;
            d[i] = rc_speed_pdf(sd, v[i]);
        }
        char lab[200], mn[96];
        rc_text_escape(ms[k]->mission.name, mn, sizeof mn);
        snprintf(lab, sizeof lab, "%s (mean %.1f m/s)", mn, rc_speed_mean(sd));
        rc_panel_series(p, lab, 401, v, d, k + 1, (rc_line_style)(k % 4));
    }
    return f;
}

rc_status rc_fig_build(const rc_report_ctx *c, const rc_section *s, const char *name, double w, rc_figure **out,
                       char *why, size_t n)
{
    rc_figure *f = NULL;
    rc_status st = RC_OK;
    switch (s->figure) {
    case RC_FIG_FRF: f = rc_fig_frf(c, s, name, w); break;
    case RC_FIG_NYQUIST: f = rc_fig_nyquist(c, s, name, w); break;
    case RC_FIG_CORRELATED_FRF: f = rc_fig_per_speed(c, s, name, w, false); break;
    case RC_FIG_ROAD_PSD: f = rc_fig_road(c, s, name, w); break;
    case RC_FIG_ACCELERATION_PSD: f = rc_fig_per_speed(c, s, name, w, true); break;
    case RC_FIG_MISSION_PSD: f = rc_fig_missions(c, s, name, w, MEAN_WITH_LIMIT); break;
    case RC_FIG_SPEED_DENSITY: f = rc_fig_density(c, s, name, w); break;
    case RC_FIG_MISSION_COMPARISON: f = rc_fig_missions(c, s, name, w, MEAN_COMPARE); break;
    case RC_FIG_WEIGHTED_PSD: f = rc_fig_missions(c, s, name, w, WEIGHTED); break;
    case RC_FIG_SENSITIVITY: f = rc_fig_sensitivity(c, s, name, w, why, n, &st); break;
    case RC_FIG_SWEEP: f = rc_fig_sweep(c, s, name, w, why, n, &st); break;
    default:
        snprintf(why, n, "%s: unknown figure kind %d", name, (int)s->figure);
        return RC_ERR_INPUT;
    }
    if (st != RC_OK) { rc_figure_destroy(f); return st; }
    if (!f || !rc_figure_ok(f)) {
        snprintf(why, n, "figure %s", name);
        rc_figure_destroy(f);
        return RC_ERR_NOMEM;
    }
    *out = f;
    return RC_OK;
}
