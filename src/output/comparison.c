/* SPDX-License-Identifier: GPL-3.0-or-later */
/* comparison.pdf: the review sheet of variants against a base design, laid
 * out with the report's page primitives (layout.h) and drawn through the
 * plotting module: the keys that differ, modal tables and indices side by
 * side with their changes and thresholds, overlays of every design's |H*|,
 * mission-mean and weighted PSDs on shared axes. */
#include "comparison.h"

#include <complex.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "layout.h"
#include "output.h"
#include "rc_version.h"
#include "figures.h"
#include "plot.h"
#include "report_measured.h"
#include "text.h"

#define BODY RC_LAYOUT_BODY
#define PASS_COLOUR "#1b7f3b"
#define FAIL_COLOUR "#c0392b"
#define ROWS_PER_FIGURE 4
#define MAX_FIGURES 24

typedef struct {
    const rc_comparison *c;
    int n_fig;
    rc_figure *fig[MAX_FIGURES];
    double fig_h[MAX_FIGURES];
    char caption[MAX_FIGURES][2000];
} sheet;

/* ---- text of results ---- */

/* Markup name of a result with its unit in brackets. */
static void result_label(const char *name, char *out, size_t n)
{
    static const struct { const char *name, *markup; } known[] = {
        { "I", "I [m/s<sup>2</sup>]" }, { "I0", "I<sub>0</sub>" }, { "Q", "Q [m/s<sup>2</sup> Hz<sup>\u22121/4</sup>]" },
        { "Q0", "Q<sub>0</sub>" }, { "weighted_rms_x", "weighted rms, x [m/s<sup>2</sup>]" },
        { "weighted_rms_z", "weighted rms, z [m/s<sup>2</sup>]" },
        { "adhesion_index.front", "adhesion index, front" }, { "adhesion_index.rear", "adhesion index, rear" },
        { "static_sag.front", "static sag, front [mm]" }, { "static_sag.rear", "static sag, rear [mm]" },
    };
    for (size_t i = 0; i < sizeof known / sizeof *known; i++)
        if (!strcmp(name, known[i].name)) { snprintf(out, n, "%s", known[i].markup); return; }
    char e[RC_RESULT_NAME * 2];
    const char *dot = strchr(name, '.');
    rc_text_escape(dot ? dot + 1 : name, e, sizeof e);
    snprintf(out, n, "weighted rms, %s [m/s<sup>2</sup>]", e);
}

/* Values in the unit shown: sag in mm, everything else as computed. */
static double shown(const char *name, double x) { return !strncmp(name, "static_sag.", 11) ? 1e3 * x : x; }

static void fmt_value(char *out, const char *name, double x)
{
    double v = shown(name, x);
    if (!isfinite(v)) snprintf(out, RC_LAYOUT_CELL, "\u2013"); /* not available (a rig test's static sag) */
    else if (!strcmp(name, "I0") || !strcmp(name, "Q0")) snprintf(out, RC_LAYOUT_CELL, "%.1f", v);
    else if (!strncmp(name, "static_sag.", 11)) snprintf(out, RC_LAYOUT_CELL, "%.2f", v);
    else snprintf(out, RC_LAYOUT_CELL, "%.4g", v);
}

static void fmt_delta(char *out, const char *name, double d)
{
    double v = shown(name, d);
    if (!isfinite(v)) snprintf(out, RC_LAYOUT_CELL, "\u2013");
    else if (v == 0) snprintf(out, RC_LAYOUT_CELL, "0");
    else if (!strcmp(name, "I0") || !strcmp(name, "Q0")) snprintf(out, RC_LAYOUT_CELL, "%+.1f", v);
    else if (!strncmp(name, "static_sag.", 11)) snprintf(out, RC_LAYOUT_CELL, "%+.2f", v);
    else snprintf(out, RC_LAYOUT_CELL, "%+.3g", v);
}

/* The limit of a threshold as it reads in a table ("Δ ≤ +2 %"). */
static void limit_text(const rc_threshold *th, char *out, size_t n)
{
    double L = shown(th->result, th->limit);
    switch (th->kind) {
    case RC_LIMIT_MIN: snprintf(out, n, "\u2265 %g", L); break;
    case RC_LIMIT_MAX: snprintf(out, n, "\u2264 %g", L); break;
    case RC_LIMIT_MAX_INCREASE: snprintf(out, n, "\u0394 \u2264 %+g", L); break;
    case RC_LIMIT_MAX_DECREASE: snprintf(out, n, "\u0394 \u2265 %+g", -L); break;
    case RC_LIMIT_MAX_INCREASE_PERCENT: snprintf(out, n, "\u0394 \u2264 %+g %%", th->limit); break;
    default: snprintf(out, n, "\u0394 \u2265 %+g %%", -th->limit); break;
    }
}

/* Limit and verdict cells of the checks on one result (mission k, -1 for the vehicle). */
static bool check_cells(const rc_comparison *c, const rc_cmp_design *v, const char *name, int k, char *lim, char *verdict)
{
    lim[0] = verdict[0] = 0;
    bool any = false, fail = false;
    for (int i = 0; i < v->n_checks; i++) {
        const rc_check *ck = &v->checks[i];
        const rc_threshold *th = &c->thresholds->item[ck->threshold];
        if (ck->mission != k || strcmp(th->result, name)) continue;
        char t[64];
        limit_text(th, t, sizeof t);
        snprintf(lim + strlen(lim), RC_LAYOUT_CELL - strlen(lim), "%s%s", any ? "; " : "", t);
        any = true;
        fail |= !ck->pass;
    }
    if (!any) snprintf(verdict, RC_LAYOUT_CELL, "\u2014");
    else if (fail) snprintf(verdict, RC_LAYOUT_CELL, "<span foreground='" FAIL_COLOUR "'><b>FAIL</b></span>");
    else snprintf(verdict, RC_LAYOUT_CELL, "<span foreground='" PASS_COLOUR "'>pass</span>");
    if (!any) snprintf(lim, RC_LAYOUT_CELL, "\u2014");
    return any && fail;
}

/* One row: result, base, variant, change, % change, limit, verdict. */
static void result_row(const rc_comparison *c, const rc_cmp_design *v, const char *name, int k, rc_layout_row row)
{
    double b = 0, x = 0;
    bool hb = rc_result_value(&c->base->set, name, k, &b), hx = rc_result_value(&v->set, name, k, &x);
    result_label(name, row[0], RC_LAYOUT_CELL);
    if (hb) fmt_value(row[1], name, b); else snprintf(row[1], RC_LAYOUT_CELL, "\u2014");
    if (hx) fmt_value(row[2], name, x); else snprintf(row[2], RC_LAYOUT_CELL, "\u2014");
    if (hb && hx) fmt_delta(row[3], name, x - b); else snprintf(row[3], RC_LAYOUT_CELL, "\u2014");
    if (hb && hx && b != 0 && isfinite(x - b)) snprintf(row[4], RC_LAYOUT_CELL, "%+.2f", 100 * (x - b) / fabs(b));
    else snprintf(row[4], RC_LAYOUT_CELL, "\u2014");
    bool fail = c->thresholds ? check_cells(c, v, name, k, row[5], row[6]) : false;
    if (!c->thresholds) { snprintf(row[5], RC_LAYOUT_CELL, "\u2014"); snprintf(row[6], RC_LAYOUT_CELL, "\u2014"); }
    if (fail) {
        char t[RC_LAYOUT_CELL];
        snprintf(t, sizeof t, "<span foreground='" FAIL_COLOUR "'><b>%s</b></span>", row[2]);
        snprintf(row[2], RC_LAYOUT_CELL, "%s", t);
    }
}

/* ---- tables ---- */

static void differences_table(rc_layout *L, const rc_comparison *c, const rc_cmp_design *v)
{
    static const char *const h[] = { "Key (merged after <tt>extends</tt>)", "Base", "Variant" };
    static const double f[] = { 0.5, 0.25, 0.25 };
    size_t n = v->n_diff < RC_CMP_MAX_DIFF ? v->n_diff : RC_CMP_MAX_DIFF;
    if (n == 0) {
        rc_layout_paragraph(L, "The variant's merged tree has the same values as the base's (the names aside).", BODY);
        return;
    }
    rc_layout_row *rows = calloc(n, sizeof *rows);
    if (!rows) return;
    for (size_t i = 0; i < n; i++) {
        const rc_difference *d = &v->diff[i];
        char e[RC_LAYOUT_CELL];
        rc_text_escape(d->path, e, sizeof e);
        snprintf(rows[i][0], RC_LAYOUT_CELL, "<tt>%s</tt>", e);
        rc_text_escape(d->base ? d->base : "(absent)", rows[i][1], RC_LAYOUT_CELL);
        rc_text_escape(d->variant ? d->variant : "(absent)", rows[i][2], RC_LAYOUT_CELL);
    }
    char cap[300];
    snprintf(cap, sizeof cap, "Keys that differ from the base (%zu%s).", v->n_diff,
             v->n_diff > n ? ", the first ones listed" : "");
    rc_layout_table(L, 3, h, (int)n, rows, f, "lrr", cap);
    free(rows);
}

/* The variant's mode of the same name and occurrence as base mode i. */
static const rc_mode *matching_mode(const rc_modes *base, int i, const rc_modes *var)
{
    int occ = 0;
    for (int j = 0; j < i; j++) occ += !strcmp(base->mode[j].name, base->mode[i].name);
    for (int j = 0; j < var->n; j++)
        if (!strcmp(var->mode[j].name, base->mode[i].name) && occ-- == 0) return &var->mode[j];
    return NULL;
}

static void modes_table(rc_layout *L, const rc_comparison *c, const rc_cmp_design *v)
{
    static const char *const h[] = { "Mode", "Base [Hz]", "Variant [Hz]", "\u0394 [Hz]", "Base \u03b6 [%]",
                                     "Variant \u03b6 [%]", "\u0394\u03b6 [points]", "Check" };
    static const double f[] = { 0.16, 0.1, 0.12, 0.1, 0.11, 0.13, 0.13, 0.15 };
    const rc_modes *mb = &c->base->set.r->modes, *mv = &v->set.r->modes;
    rc_layout_row rows[RC_MAX_MODES];
    int n = 0;
    for (int i = 0; i < mb->n; i++) {
        const rc_mode *a = &mb->mode[i], *b = matching_mode(mb, i, mv);
        if (a->overdamped) continue;
        snprintf(rows[n][0], RC_LAYOUT_CELL, "%s", a->name);
        snprintf(rows[n][1], RC_LAYOUT_CELL, "%.2f", a->frequency_hz);
        snprintf(rows[n][4], RC_LAYOUT_CELL, "%.1f", 100 * a->damping_ratio);
        if (b && !b->overdamped) {
            snprintf(rows[n][2], RC_LAYOUT_CELL, "%.2f", b->frequency_hz);
            snprintf(rows[n][3], RC_LAYOUT_CELL, "%+.3f", b->frequency_hz - a->frequency_hz);
            snprintf(rows[n][5], RC_LAYOUT_CELL, "%.1f", 100 * b->damping_ratio);
            snprintf(rows[n][6], RC_LAYOUT_CELL, "%+.1f", 100 * (b->damping_ratio - a->damping_ratio));
        } else {
            for (int k = 2; k < 7; k++)
                if (k != 4) snprintf(rows[n][k], RC_LAYOUT_CELL, "\u2014");
        }
        char key[40], name[RC_RESULT_NAME], lim[RC_LAYOUT_CELL], vf[RC_LAYOUT_CELL], vz[RC_LAYOUT_CELL];
        size_t k = 0;
        for (const char *p = a->name; *p && k + 1 < sizeof key; p++) key[k++] = *p == ' ' ? '_' : *p;
        key[k] = 0;
        snprintf(rows[n][7], RC_LAYOUT_CELL, "\u2014");
        if (c->thresholds) {
            snprintf(name, sizeof name, "modes.%s.frequency_hz", key);
            bool ff = check_cells(c, v, name, -1, lim, vf);
            snprintf(name, sizeof name, "modes.%s.damping_ratio", key);
            bool fz = check_cells(c, v, name, -1, lim, vz);
            const char *pick = ff ? vf : fz ? vz : strcmp(vf, "\u2014") ? vf : vz;
            snprintf(rows[n][7], RC_LAYOUT_CELL, "%s", pick);
        }
        n++;
    }
    rc_layout_table(L, 8, h, n, rows, f, "lrrrrrrl",
                    "Modes of the damped system at the FRF speed, base and variant (\u03b6 damping ratio).");
}

static void results_table(rc_layout *L, const rc_comparison *c, const rc_cmp_design *v, int k)
{
    static const char *const h[] = { "Result", "Base", "Variant", "\u0394", "\u0394 [%]", "Limit", "Check" };
    static const double f[] = { 0.32, 0.1, 0.1, 0.12, 0.09, 0.15, 0.12 };
    char names[RC_MAX_RESULTS][RC_RESULT_NAME];
    int nn = rc_comparison_names(c, k >= 0, names, RC_MAX_RESULTS), n = 0;
    rc_layout_row rows[RC_MAX_RESULTS];
    for (int i = 0; i < nn; i++) {
        if (k < 0 && !strncmp(names[i], "modes.", 6)) continue; /* in the modal table */
        result_row(c, v, names[i], k, rows[n++]);
    }
    char cap[400], mn[160];
    if (k >= 0) {
        const rc_mission_result *m = &c->base->set.r->missions[k];
        rc_text_escape(m->mission.name, mn, sizeof mn);
        snprintf(cap, sizeof cap, "Mission <i>%s</i> (FRF linearised at its mean speed, %.1f m/s): indices, weighted rms "
                 "accelerations (x and z at the saddle with k<sub>x</sub> = %g, k<sub>z</sub> = %g as in I; per comfort "
                 "point without them) and adhesion indices.", mn, m->speed_lin, m->mission.kx, m->mission.kz);
    } else {
        snprintf(cap, sizeof cap, "Static sag: suspension travel from full extension at rest (trim at %g m/s).",
                 RC_STATIC_SPEED);
    }
    rc_layout_table(L, 7, h, n, rows, f, "lrrrrll", cap);
}

/* ---- figures: every design on shared axes ---- */

typedef enum { FIG_HSTAR, FIG_MEAN, FIG_WEIGHTED } fig_kind;

static int speed_index(const rc_results *r, double V)
{
    for (int s = 0; s < r->n_speeds; s++)
        if (fabs(r->speeds[s] - V) < 1e-9) return s;
    return -1;
}

/* The curve of design r for mission k and axis a (0 x, 1 z), or NULL. */
static const double *curve(const rc_results *r, fig_kind kind, int k, int a)
{
    const rc_mission_result *m = &r->missions[k];
    int o = a ? r->saddle_z : r->saddle_x;
    if (kind == FIG_MEAN) return &m->psd_mean[(size_t)o * r->n_f];
    if (kind == FIG_WEIGHTED) return &m->psd_weighted[(size_t)a * r->n_f];
    /* at the mission's mean speed (a rig test's FRF serves every speed: its speed_lin is the test's) */
    int s = speed_index(r, rc_speed_mean(&m->mission.speed));
    return s < 0 ? NULL : &r->corr_mag[((size_t)s * r->n_acc + o) * r->n_f];
}

static const rc_cmp_design *design(const rc_comparison *c, int d) { return d == 0 ? c->base : &c->variants[d - 1]; }

/* The largest value of a column over every design and mission: one y range per column. */
static double column_max(const rc_comparison *c, fig_kind kind, int a)
{
    double hi = 0;
    for (int d = 0; d <= c->n_variants; d++) {
        const rc_results *r = design(c, d)->set.r;
        for (int k = 0; k < r->n_missions; k++) {
            const double *y = curve(r, kind, k, a);
            for (int i = 0; y && i < r->n_f; i++) hi = fmax(hi, y[i]);
        }
    }
    return hi > 0 ? hi * 1.05 : 1;
}

static void panel_text(fig_kind kind, int a, const char *mission, double V, char *title, char *ylab, char *csv)
{
    const char *ax = a ? "vertical" : "horizontal";
    if (kind == FIG_HSTAR) {
        snprintf(title, 300, "%s: |<i>H</i>*<sub>%s</sub>| at %.1f m/s", mission, a ? "z" : "x", V);
        snprintf(ylab, 200, "%s acc. [(m/s<sup>2</sup>)/m]", ax);
        snprintf(csv, 96, "|H*_%s| [(m/s^2)/m]", a ? "z" : "x");
    } else {
        snprintf(title, 300, "%s: %s%s PSD, %s", mission, kind == FIG_WEIGHTED ? "weighted " : "", "mean", ax);
        snprintf(ylab, 200, "PSD [(m/s<sup>2</sup>)<sup>2</sup>/Hz]");
        snprintf(csv, 96, "%s PSD %s [(m/s^2)^2/Hz]", kind == FIG_WEIGHTED ? "weighted" : "mean", a ? "z" : "x");
    }
}

/* Figure of missions k0 .. k0+rows-1 (rows) and both axes (columns). */
static rc_figure *overlay(const rc_comparison *c, fig_kind kind, int k0, int rows, const char *name, double w)
{
    const rc_results *rb = c->base->set.r;
    rc_figure *f = rc_figure_create(name, w, 40 + 150.0 * rows, rows, 2);
    double *fr = malloc((size_t)rb->n_f * sizeof *fr);
    if (!f || !fr) { free(fr); rc_figure_destroy(f); return NULL; }
    for (int i = 0; i < rb->n_f; i++) fr[i] = i * rb->df;
    for (int a = 0; a < 2; a++) {
        double hi = column_max(c, kind, a);
        for (int row = 0; row < rows; row++) {
            int k = k0 + row;
            rc_panel *p = rc_figure_panel(f, row, a);
            char title[300], ylab[200], csv[96], mn[96];
            rc_text_escape(rb->missions[k].mission.name, mn, sizeof mn);
            panel_text(kind, a, mn, rb->missions[k].speed_lin, title, ylab, csv);
            rc_panel_title(p, title);
            rc_panel_legend(p, false); /* the key is in the caption: panels of equal size */
            rc_panel_x_axis(p, "Frequency [Hz]", "frequency [Hz]", RC_SCALE_LINEAR, 0, fr[rb->n_f - 1]);
            rc_panel_y_axis(p, ylab, csv, RC_SCALE_LINEAR, 0, hi);
            for (int d = 0; d <= c->n_variants; d++) {
                const rc_cmp_design *ds = design(c, d);
                const double *y = curve(ds->set.r, kind, k, a);
                char lab[200], stem[160];
                rc_comparison_stem(ds->file, stem, sizeof stem);
                rc_text_escape(stem, lab, sizeof lab);
                if (y) rc_panel_series(p, lab, ds->set.r->n_f, fr, y, d % 8, (rc_line_style)(d % 4));
            }
        }
    }
    free(fr);
    return f;
}

static const char *const fig_captions[3] = {
    "Wheelbase-filtered FRF |<i>H</i>*| = |<i>H</i><sub>f</sub> + <i>H</i><sub>r</sub>e<sup>\u2212i\u03c9p/V</sup>| "
    "of the saddle accelerations at each mission's mean speed V (FRF linearised at the modal table's speed), "
    "every design on shared axes.",
    "Mission-mean PSDs of the saddle accelerations (eq. 24, 28), every design on shared axes.",
    "ISO 2631-1 weighted mission-mean PSDs of the saddle accelerations (k<sub>x</sub><sup>2</sup>W<sub>d</sub><sup>2</sup>"
    "G<sub>xx</sub>, k<sub>z</sub><sup>2</sup>W<sub>k</sub><sup>2</sup>G<sub>zz</sub>), whose integrals give I<sup>2</sup>; "
    "every design on shared axes.",
};

/* The key of the overlays in words, each design in its colour and line style. */
static void line_key(const rc_comparison *c, char *out, size_t n)
{
    static const char *const glyph[4] = { "\u2014\u2014", "\u2013 \u2013", "\u00b7 \u00b7 \u00b7", "\u2013\u00b7\u2013" };
    snprintf(out, n, "Lines:");
    for (int d = 0; d <= c->n_variants; d++) {
        double rgb[3];
        char e[200], stem[160];
        rc_palette(d % 8, rgb);
        rc_comparison_stem(design(c, d)->file, stem, sizeof stem);
        rc_text_escape(stem, e, sizeof e);
        snprintf(out + strlen(out), n - strlen(out), "%s <span foreground='#%02X%02X%02X'><b>%s</b></span> %s%s",
                 d ? "," : "", (int)lround(255 * rgb[0]), (int)lround(255 * rgb[1]), (int)lround(255 * rgb[2]),
                 glyph[d % 4], d == 0 ? "base " : "", e);
    }
    snprintf(out + strlen(out), n - strlen(out), ".");
}

/* Magnitude and phase of the saddle FRFs to each wheel (columns front, rear),
 * every design on shared axes: model against measurement when a rig test is
 * among them. Phases are broken where they wrap across +-pi. */
static rc_figure *frf_overlay(const rc_comparison *c, const char *name, double w)
{
    const rc_results *rb = c->base->set.r;
    rc_figure *f = rc_figure_create(name, w, 600, 4, 2);
    double *x = malloc(2 * (size_t)rb->n_f * sizeof *x), *y = malloc(2 * (size_t)rb->n_f * sizeof *y);
    if (!f || !x || !y) { free(x); free(y); rc_figure_destroy(f); return NULL; }
    static const char *const pad[2] = { "front", "rear" };
    for (int row = 0; row < 4; row++)
        for (int k = 0; k < 2; k++) {
            bool phase = row % 2, z = row >= 2;
            rc_panel *p = rc_figure_panel(f, row, k);
            char title[160];
            snprintf(title, sizeof title, "%s <i>H</i><sub>%s,%s</sub>", phase ? "phase of" : "|", z ? "z" : "x", pad[k]);
            if (!phase) snprintf(title, sizeof title, "|<i>H</i><sub>%s,%s</sub>|", z ? "z" : "x", pad[k]);
            rc_panel_title(p, title);
            rc_panel_legend(p, false);
            rc_panel_x_axis(p, "Frequency [Hz]", "frequency [Hz]", RC_SCALE_LINEAR, 0, (rb->n_f - 1) * rb->df);
            if (phase) { rc_panel_y_axis(p, "phase [rad]", "phase [rad]", RC_SCALE_LINEAR, -M_PI, M_PI); rc_panel_y_pi(p); }
            else rc_panel_y_axis(p, "(m/s<sup>2</sup>)/m", z ? "|H_z| [(m/s^2)/m]" : "|H_x| [(m/s^2)/m]", RC_SCALE_LINEAR, 0, NAN);
            bool shaded = false;
            for (int d = 0; d <= c->n_variants; d++) {
                const rc_cmp_design *ds = design(c, d);
                const rc_results *r = ds->set.r;
                int o = z ? r->saddle_z : r->saddle_x, n = 0;
                for (int i = phase ? 1 : 0; i < r->n_f; i++) { /* no phase at 0 Hz, where H = 0 */
                    double complex h = r->H[((size_t)i * r->n_out + o) * 2 + k];
                    double v = phase ? carg(h) : cabs(h);
                    if (phase && n > 0 && isfinite(y[n - 1]) && fabs(v - y[n - 1]) > M_PI) { x[n] = i * r->df; y[n++] = NAN; }
                    x[n] = i * r->df;
                    y[n++] = v;
                }
                char lab[200], stem[160];
                rc_comparison_stem(ds->file, stem, sizeof stem);
                rc_text_escape(stem, lab, sizeof lab);
                rc_panel_series(p, lab, n, x, y, d % 8, (rc_line_style)(d % 4));
                if (r->measured && !shaded && r->n_f == rb->n_f) { /* the first rig test's low coherence */
                    for (int i = 0; i < r->n_f; i++) x[i] = i * r->df;
                    rc_fig_low_coherence(p, r, o, k, x, y, false);
                    shaded = true;
                }
            }
        }
    free(x);
    free(y);
    return f;
}

static rc_status build_figures(sheet *s, double w)
{
    if (s->n_fig < MAX_FIGURES) {
        char name[64], date[40], key[1200];
        snprintf(name, sizeof name, "cmp%02d-frf", s->n_fig + 1);
        rc_figure *f = frf_overlay(s->c, name, w);
        if (!f) return RC_ERR_NOMEM;
        snprintf(date, sizeof date, "%sT00:00:00Z", s->c->date);
        rc_figure_set_date(f, date);
        s->fig_h[s->n_fig] = 600;
        line_key(s->c, key, sizeof key);
        char shade[300] = "";
        for (int d = 0; d <= s->c->n_variants; d++) {
            const rc_results *r = design(s->c, d)->set.r;
            char stem[160], e[200];
            rc_comparison_stem(design(s->c, d)->file, stem, sizeof stem);
            rc_text_escape(stem, e, sizeof e);
            if (r->measured && r->n_f == s->c->base->set.r->n_f) {
                snprintf(shade, sizeof shade, " Shaded: the frequencies where the coherence of %s's channel is below "
                         "its threshold %g (%d grid frequencies on some saddle channel).", e, r->coherence_min,
                         r->n_low_coherence);
                break;
            }
        }
        snprintf(s->caption[s->n_fig], sizeof s->caption[0], "Saddle accelerations per unit road displacement under "
                 "the front and rear wheel, magnitude and phase, at the FRF speed of each design (a rig test: as "
                 "measured), every design on shared axes.%s %s", shade, key);
        s->fig[s->n_fig++] = f;
    }
    static const char *const kinds[3] = { "hstar", "mean-psd", "weighted-psd" };
    int nm = s->c->base->set.r->n_missions;
    for (int kind = 0; kind < 3; kind++)
        for (int k0 = 0; k0 < nm && s->n_fig < MAX_FIGURES; k0 += ROWS_PER_FIGURE) {
            int rows = nm - k0 < ROWS_PER_FIGURE ? nm - k0 : ROWS_PER_FIGURE;
            char name[64];
            snprintf(name, sizeof name, "cmp%02d-%s", s->n_fig + 1, kinds[kind]);
            rc_figure *f = overlay(s->c, (fig_kind)kind, k0, rows, name, w);
            if (!f) return RC_ERR_NOMEM;
            char date[40];
            snprintf(date, sizeof date, "%sT00:00:00Z", s->c->date);
            rc_figure_set_date(f, date);
            s->fig_h[s->n_fig] = 40 + 150.0 * rows;
            char key[1200];
            line_key(s->c, key, sizeof key);
            snprintf(s->caption[s->n_fig], sizeof s->caption[0], "%s %s", fig_captions[kind], key);
            s->fig[s->n_fig++] = f;
        }
    return RC_OK;
}

/* ---- pages ---- */

static void title_block(rc_layout *L, const rc_comparison *c)
{
    char b[1200], e[400], f[400];
    double W = rc_layout_width(L);
    L->y += 40;
    L->y += rc_text_paragraph(L->cr, "Design comparison", 24, L->margin, L->y, W, true) + 12;
    rc_text_escape(c->base->vehicle->name, e, sizeof e);
    rc_text_escape(c->base->file, f, sizeof f);
    snprintf(b, sizeof b, "<b>Base:</b> %s (<tt>%s</tt>)", e, f);
    L->y += rc_text_paragraph(L->cr, b, BODY + 1, L->margin, L->y, W, false) + 4;
    for (int v = 0; v < c->n_variants; v++) {
        rc_text_escape(c->variants[v].vehicle->name, e, sizeof e);
        rc_text_escape(c->variants[v].file, f, sizeof f);
        snprintf(b, sizeof b, "<b>Variant %d:</b> %s (<tt>%s</tt>), %zu key%s changed", v + 1, e, f,
                 c->variants[v].n_diff, c->variants[v].n_diff == 1 ? "" : "s");
        L->y += rc_text_paragraph(L->cr, b, BODY + 1, L->margin, L->y, W, false) + 4;
    }
    int failed = rc_comparison_failures(c), total = 0;
    for (int v = 0; v < c->n_variants; v++) total += c->variants[v].n_checks;
    if (c->thresholds) {
        rc_text_escape(c->thresholds->file, f, sizeof f);
        if (failed)
            snprintf(b, sizeof b, "<b>Thresholds</b> <tt>%s</tt>: <span foreground='" FAIL_COLOUR "'><b>%d of %d checks "
                     "FAIL</b></span>", f, failed, total);
        else
            snprintf(b, sizeof b, "<b>Thresholds</b> <tt>%s</tt>: <span foreground='" PASS_COLOUR "'><b>all %d checks "
                     "pass</b></span>", f, total);
    } else {
        snprintf(b, sizeof b, "<b>Thresholds:</b> none given (changes only).");
    }
    L->y += rc_text_paragraph(L->cr, b, BODY + 1, L->margin, L->y, W, false) + 4;
    snprintf(b, sizeof b, "Date %s. ridecomfort %s, frequency-domain method of Cossalter, Doria, Garbin and Lot (2006). "
             "\u0394 = variant \u2212 base; \u0394 %% relative to the base.", c->date, RC_VERSION);
    L->y += rc_text_paragraph(L->cr, b, BODY, L->margin, L->y, W, false) + 14;
}

static void summary_table(rc_layout *L, const rc_comparison *c)
{
    static const char *const h[] = { "Variant", "Mission", "I<sub>0</sub> base", "I<sub>0</sub> variant",
                                     "\u0394I<sub>0</sub> [%]", "\u0394Q<sub>0</sub> [%]", "Checks" };
    static const double f[] = { 0.27, 0.13, 0.1, 0.11, 0.11, 0.11, 0.17 };
    int nm = c->base->set.r->n_missions, n = 0;
    rc_layout_row *rows = calloc((size_t)(c->n_variants * nm), sizeof *rows);
    if (!rows) return;
    for (int v = 0; v < c->n_variants; v++)
        for (int k = 0; k < nm; k++, n++) {
            const rc_cmp_design *d = &c->variants[v];
            double b0, v0, bq, vq;
            char stem[RC_LAYOUT_CELL];
            rc_comparison_stem(d->file, stem, sizeof stem);
            rc_text_escape(stem, rows[n][0], RC_LAYOUT_CELL);
            rc_text_escape(c->base->set.r->missions[k].mission.name, rows[n][1], RC_LAYOUT_CELL);
            rc_result_value(&c->base->set, "I0", k, &b0);
            rc_result_value(&d->set, "I0", k, &v0);
            rc_result_value(&c->base->set, "Q0", k, &bq);
            rc_result_value(&d->set, "Q0", k, &vq);
            snprintf(rows[n][2], RC_LAYOUT_CELL, "%.1f", b0);
            snprintf(rows[n][3], RC_LAYOUT_CELL, "%.1f", v0);
            snprintf(rows[n][4], RC_LAYOUT_CELL, "%+.2f", 100 * (v0 - b0) / b0);
            snprintf(rows[n][5], RC_LAYOUT_CELL, "%+.2f", 100 * (vq - bq) / bq);
            int nc = 0, nf = 0;
            for (int i = 0; i < d->n_checks; i++)
                if (d->checks[i].mission == k || d->checks[i].mission < 0) { nc++; nf += !d->checks[i].pass; }
            if (!c->thresholds) snprintf(rows[n][6], RC_LAYOUT_CELL, "\u2014");
            else if (nf) snprintf(rows[n][6], RC_LAYOUT_CELL, "<span foreground='" FAIL_COLOUR "'><b>%d of %d FAIL</b></span>", nf, nc);
            else snprintf(rows[n][6], RC_LAYOUT_CELL, "<span foreground='" PASS_COLOUR "'>%d pass</span>", nc);
        }
    rc_layout_table(L, 7, h, n, rows, f, "llrrrrl",
                    "Summary: I<sub>0</sub> and Q<sub>0</sub> per variant (file name) and mission; checks of the mission's results "
                    "and of the vehicle's (modes, sag).");
    free(rows);
}

static void variant_section(rc_layout *L, const rc_comparison *c, int v, int si)
{
    const rc_cmp_design *d = &c->variants[v];
    char t[300], e[200];
    rc_text_escape(d->vehicle->name, e, sizeof e);
    snprintf(t, sizeof t, "Variant %d: %s", v + 1, e);
    rc_layout_new_page(L);
    rc_layout_heading(L, si, t, true, 120);
    differences_table(L, c, d);
    modes_table(L, c, d);
    results_table(L, c, d, -1);
    /* a rig test: which missions' indices rest on its low-coherence frequencies */
    rc_measured_coherence_note(L, d->set.r);
    for (int k = 0; k < c->base->set.r->n_missions; k++) results_table(L, c, d, k);
}

static void body(rc_layout *L, void *user)
{
    const sheet *s = user;
    const rc_comparison *c = s->c;
    rc_layout_new_page(L);
    title_block(L, c);
    summary_table(L, c);
    int si = 0;
    for (int v = 0; v < c->n_variants; v++) variant_section(L, c, v, si++);
    rc_layout_new_page(L);
    rc_layout_heading(L, si++, "Overlays", true, s->n_fig ? s->fig_h[0] + 40 : 40);
    for (int i = 0; i < s->n_fig; i++) rc_layout_figure(L, s->fig[i], s->fig_h[i], s->caption[i]);
}

rc_status rc_comparison_write_pdf(const rc_comparison *c, const char *dir, char *why, size_t n)
{
    static const double width = 595.276 - 120;
    why[0] = 0;
    sheet *s = calloc(1, sizeof *s);
    rc_layout *L = calloc(1, sizeof *L);
    if (!s || !L) { free(s); free(L); return RC_ERR_NOMEM; }
    s->c = c;
    rc_status st = build_figures(s, width);
    char e[200];
    rc_text_escape(c->base->vehicle->name, e, sizeof e);
    snprintf(L->title, sizeof L->title, "Design comparison: %s", c->base->vehicle->name);
    snprintf(L->header, sizeof L->header, "Design comparison \u2014 base %s", e);
    snprintf(L->date, sizeof L->date, "%s", c->date);
    if (st == RC_OK) st = rc_layout_write_pdf(L, dir, "comparison.pdf", body, s, why, n);
    char figdir[4200];
    snprintf(figdir, sizeof figdir, "%s/figures", dir);
    if (st == RC_OK && rc_out_mkdirs(figdir) != 0) { st = RC_ERR_IO; snprintf(why, n, "cannot create %s", figdir); }
    for (int i = 0; i < s->n_fig && st == RC_OK; i++)
        if (rc_figure_write(s->fig[i], figdir, c->dpi) != 0) {
            st = rc_out_last_status();
            snprintf(why, n, "cannot write figure %s in %s%s%s", rc_figure_name(s->fig[i]), figdir,
                     rc_out_last_error()[0] ? ": " : "", rc_out_last_error());
        }
    if (st == RC_ERR_NOMEM && !why[0]) snprintf(why, n, "while building the figures");
    for (int i = 0; i < s->n_fig; i++) rc_figure_destroy(s->fig[i]);
    free(s);
    free(L);
    return st;
}
