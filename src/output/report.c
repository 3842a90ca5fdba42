/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The design-review report: figures from the analysis results through the
 * plotting module, laid out on pages from a template; two passes so that
 * the contents list knows its page numbers. */
#include "ridecomfort/report.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cairo.h>
#include <cairo-pdf.h>

#include "output.h"
#include "rc_version.h"
#include "ridecomfort/anim.h"
#include "plot.h"
#include "figures.h"
#include "layout.h"
#include "validity_note.h"
#include "report_measured.h"
#include "report_sim.h"
#include "text.h"

#define BODY RC_LAYOUT_BODY
#define MAX_FIGS 32

/* ---- figures (figures.c) ---- */

/* Sections that need the vehicle model, left out of the report of a rig test
 * (no model: measured FRFs only). */
static bool needs_model(const rc_report_input *in, const rc_section *s)
{
    if (in->model) return false;
    return s->type == RC_SEC_VEHICLE || s->type == RC_SEC_MODES || s->type == RC_SEC_ANIMATIONS || s->type == RC_SEC_TIME_DOMAIN
        || (s->type == RC_SEC_FIGURE && (s->figure == RC_FIG_SENSITIVITY || s->figure == RC_FIG_SWEEP));
}

/* ---- placeholders ---- */

static void join_speeds(const double *v, int n, char *out, size_t sz)
{
    out[0] = 0;
    for (int i = 0; i < n; i++) {
        char b[32];
        snprintf(b, sizeof b, "%s%g", i == 0 ? "" : i == n - 1 ? " and " : ", ", v[i]);
        strncat(out, b, sz - strlen(out) - 1);
    }
}

static void expand(const rc_report_ctx *c, const rc_section *s, const char *in, char *out, size_t n)
{
    char vehicle[200], missions[600] = "", speeds[200], one[100] = "", freq[64], speed[32], road[64], date[32];
    rc_text_escape(c->in->vehicle->name, vehicle, sizeof vehicle);
    const rc_mission_result *ms[RC_TPL_MAX_LIST];
    int nm = rc_section_missions(c->r, s, ms);
    for (int k = 0; k < nm; k++) {
        char e[96];
        rc_text_escape(ms[k]->mission.name, e, sizeof e);
        strncat(missions, k == 0 ? "" : k == nm - 1 ? " and " : ", ", sizeof missions - strlen(missions) - 1);
        strncat(missions, e, sizeof missions - strlen(missions) - 1);
        if (k == 0) snprintf(one, sizeof one, "%s", e);
    }
    join_speeds(s->speeds, s->n_speeds, speeds, sizeof speeds);
    snprintf(freq, sizeof freq, "%g", s->nyquist_freq);
    snprintf(speed, sizeof speed, "%g", s->type == RC_SEC_FIGURE && s->figure == RC_FIG_NYQUIST ? s->speed : c->r->trim.speed);
    rc_text_escape(c->r->speed_road.name, road, sizeof road);
    snprintf(date, sizeof date, "%s", c->in->date);
    struct { const char *key, *val; } map[] = {
        { "{vehicle}", vehicle }, { "{missions}", missions }, { "{mission}", one }, { "{speeds}", speeds },
        { "{frequency}", freq }, { "{speed}", speed }, { "{road}", road }, { "{date}", date },
        { "{tool}", "ridecomfort " RC_VERSION },
    };
    size_t k = 0;
    for (const char *p = in; *p && k + 1 < n;) {
        bool done = false;
        for (size_t m = 0; m < sizeof map / sizeof *map && !done; m++) {
            size_t l = strlen(map[m].key);
            if (!strncmp(p, map[m].key, l)) {
                size_t vl = strlen(map[m].val);
                if (k + vl >= n) vl = n - k - 1;
                memcpy(out + k, map[m].val, vl);
                k += vl;
                p += l;
                done = true;
            }
        }
        if (!done) out[k++] = *p++;
    }
    out[k] = 0;
}

/* ---- what the pages show, computed before layout ---- */

/* The vehicle section's trims (at most RC_TPL_MAX_LIST speeds). */
typedef struct {
    int n;
    double speed[RC_TPL_MAX_LIST];
    bool ok[RC_TPL_MAX_LIST];
    rc_trim trim[RC_TPL_MAX_LIST];
} trim_table;

typedef struct {
    rc_figure *fig[RC_TPL_MAX_SECTIONS];
    double height[RC_TPL_MAX_SECTIONS];
    trim_table *trims[RC_TPL_MAX_SECTIONS];  /* vehicle sections */
    rc_image strip[RC_MAX_MODES];            /* keyframe strips of the animated modes */
    rc_time_domain *td[RC_TPL_MAX_SECTIONS]; /* time_domain sections (report_sim.c) */
} figure_set;

/* ---- pages (layout.c) ---- */

typedef struct {
    rc_layout L;
    const rc_report_ctx *c;
    const figure_set *fs;
} doc;

/* ---- sections ---- */

static void title_page(doc *d)
{
    const rc_report_input *in = d->c->in;
    char b[600], e[300];
    double W = rc_layout_width(&d->L);
    d->L.y = d->L.ph * 0.28;
    rc_text_escape(in->tpl->title, e, sizeof e);
    d->L.y += rc_text_paragraph(d->L.cr, e, 24, d->L.margin, d->L.y, W, true) + 16;
    rc_text_escape(in->vehicle->name, e, sizeof e);
    d->L.y += rc_text_paragraph(d->L.cr, e, 16, d->L.margin, d->L.y, W, false) + 10;
    char file[300];
    if (d->c->r->measured) {
        char frf[2000];
        rc_measured_title_lines(d->c->r, in->vehicle_file, b, sizeof b, frf, sizeof frf);
        d->L.y += rc_text_paragraph(d->L.cr, b, BODY, d->L.margin, d->L.y, W, false) + 4;
        d->L.y += rc_text_paragraph(d->L.cr, frf, BODY, d->L.margin, d->L.y, W, false) + 4;
    } else {
        rc_text_escape(in->vehicle_file, file, sizeof file);
        snprintf(b, sizeof b, "Vehicle file: <tt>%s</tt>", file);
        d->L.y += rc_text_paragraph(d->L.cr, b, BODY, d->L.margin, d->L.y, W, false) + 4;
    }
    if (in->vehicle->based_on[0]) {
        rc_text_escape(in->vehicle->based_on, file, sizeof file);
        snprintf(b, sizeof b, "Variant of: <tt>%s</tt>", file);
        d->L.y += rc_text_paragraph(d->L.cr, b, BODY, d->L.margin, d->L.y, W, false) + 4;
    }
    snprintf(b, sizeof b, "Date: %s", in->date);
    d->L.y += rc_text_paragraph(d->L.cr, b, BODY, d->L.margin, d->L.y, W, false) + 4;
    snprintf(b, sizeof b, "Produced by ridecomfort %s with the method of Cossalter, Doria, Garbin and Lot, "
             "<i>A frequency-domain method for evaluating the ride comfort of a motorcycle</i>, Vehicle System "
             "Dynamics, 2006.", RC_VERSION);
    d->L.y += rc_text_paragraph(d->L.cr, b, BODY, d->L.margin, d->L.y, W, false) + 18;
    /* key results */
    const rc_results *r = d->c->r;
    char line[400];
    snprintf(b, sizeof b, "<b>Key results</b> (I on each mission's road; I<sub>0</sub> = I/\u221aS<sub>0</sub> and Q<sub>0</sub> do not depend on the road class)");
    d->L.y += rc_text_paragraph(d->L.cr, b, BODY, d->L.margin, d->L.y, W, false) + 4;
    for (int k = 0; k < r->n_missions; k++) {
        const rc_mission_result *m = &r->missions[k];
        rc_text_escape(m->mission.name, e, sizeof e);
        char coh[160] = "";
        if (rc_measured_low_coherence_mark(r, k))  /* a rig test's indices resting on low-coherence data */
            snprintf(coh, sizeof coh, "; \u2021 %.2g %% of I<sup>2</sup> from frequencies of coherence below %g",
                     100 * m->low_coherence_share, r->coherence_min);
        snprintf(line, sizeof line, "\u2022 %s: I = %.3g m/s<sup>2</sup> (%s), I<sub>0</sub> = %.1f, Q<sub>0</sub> = %.1f%s",
                 e, m->idx.index_I, m->band, m->idx.index_I0, m->idx.index_Q0, coh);
        d->L.y += rc_text_paragraph(d->L.cr, line, BODY, d->L.margin + 8, d->L.y, W - 8, false) + 2;
    }
}

static void vehicle_tables(doc *d, const trim_table *tt)
{
    const rc_vehicle *v = d->c->in->vehicle;
    static const char *const h3[] = { "Quantity", "Value", "Unit" };
    static const double f3[] = { 0.55, 0.25, 0.2 };
    rc_layout_row cells[40];
    int n = 0;
#define ROW(name, fmt, val, unit) do { snprintf(cells[n][0], 160, "%s", name); snprintf(cells[n][1], 160, fmt, val); \
        snprintf(cells[n][2], 160, "%s", unit); n++; } while (0)
    ROW("Wheelbase (design)", "%.3f", v->wheelbase, "m");
    ROW("Caster angle", "%.1f", v->caster * 180 / M_PI, "deg");
    ROW("Fork offset", "%.3f", v->fork_offset, "m");
    ROW("Front / rear wheel radius", "%.3f", v->front_wheel.radius, "m");
    snprintf(cells[n - 1][1], 160, "%.3f / %.3f", v->front_wheel.radius, v->rear_wheel.radius);
    ROW("Frame mass (with rider)", "%.1f", v->frame.mass + v->rider.mass, "kg");
    ROW("Rider mass", "%.1f", v->rider.mass, "kg");
    ROW("Swingarm / engine unit mass", "%.1f", v->swingarm.mass, "kg");
    ROW("Front unsprung (fork sliders + wheel)", "%.1f", v->fork.mass + v->front_wheel.mass, "kg");
    ROW("Rear wheel mass", "%.1f", v->rear_wheel.mass, "kg");
    ROW("Front suspension stiffness", "%.0f", v->front.stiffness, "N/m");
    ROW("Front suspension damping", "%.0f", v->front.damping, "N s/m");
    ROW("Rear suspension stiffness", "%.0f", v->rear.stiffness, "N/m");
    ROW("Rear suspension damping", "%.0f", v->rear.damping, "N s/m");
    ROW("Front / rear tyre radial stiffness", "%.0f", v->front_tyre.radial_stiffness, "N/m");
    snprintf(cells[n - 1][1], 160, "%.0f / %.0f", v->front_tyre.radial_stiffness, v->rear_tyre.radial_stiffness);
    ROW("Drag area C<sub>D</sub>A", "%.3f", v->aero.drag_area, "m<sup>2</sup>");
    static const char al3[] = "lrl";
    rc_layout_table(&d->L, 3, h3, n, cells, f3, al3, "Vehicle data (design configuration).");

    /* trim at the section's speeds */
    static const char *const ht[] = { "Speed [m/s]", "Front load [N]", "Rear load [N]", "Fork travel [mm]",
                                      "Rear travel [mm]", "Wheelbase [m]", "Drive torque [N m]" };
    static const double ft[] = { 0.12, 0.14, 0.14, 0.15, 0.15, 0.14, 0.16 };
    n = 0;
    for (int k = 0; tt && k < tt->n && n < 40; k++) {
        const rc_trim *tr = &tt->trim[k];
        if (!tt->ok[k]) {
            snprintf(cells[n][0], 160, "%g", tt->speed[k]);
            snprintf(cells[n][1], 160, "no trim");
            for (int c = 2; c < 7; c++) cells[n][c][0] = 0;
            n++;
            continue;
        }
        snprintf(cells[n][0], 160, "%g", tt->speed[k]);
        snprintf(cells[n][1], 160, "%.0f", tr->forces.tyre_load[0]);
        snprintf(cells[n][2], 160, "%.0f", tr->forces.tyre_load[1]);
        snprintf(cells[n][3], 160, "%.1f", 1e3 * tr->forces.travel[0]);
        snprintf(cells[n][4], 160, "%.1f", 1e3 * tr->forces.travel[1]);
        snprintf(cells[n][5], 160, "%.4f", tr->wheelbase);
        snprintf(cells[n][6], 160, "%.1f", tr->state.drive_torque);
        n++;
    }
    static const char alt[] = "rrrrrrr";
    rc_layout_table(&d->L, 7, ht, n, cells, ft, alt, "Trim at constant speed: tyre loads, suspension travels (bump positive), wheelbase and drive torque.");
#undef ROW
}

static void modes_table(doc *d, const char *caption)
{
    const rc_modes *md = &d->c->r->modes;
    static const char *const h[] = { "Mode type", "Natural frequency of the damped system [Hz]", "Modal damping [%]",
                                     "Eigenvalue [1/s]" };
    static const double f[] = { 0.22, 0.34, 0.18, 0.26 };
    rc_layout_row cells[RC_MAX_MODES];
    int n = 0;
    for (int i = 0; i < md->n; i++) {
        const rc_mode *m = &md->mode[i];
        snprintf(cells[n][0], 160, "%s", m->name);
        cells[n][0][0] = (char)(cells[n][0][0] >= 'a' && cells[n][0][0] <= 'z' ? cells[n][0][0] - 32 : cells[n][0][0]);
        if (m->overdamped) {
            snprintf(cells[n][1], 160, "overdamped");
            snprintf(cells[n][2], 160, "\u2014");
            snprintf(cells[n][3], 160, "%.4g", m->eigen_re);
        } else {
            snprintf(cells[n][1], 160, "%.2f", m->frequency_hz);
            snprintf(cells[n][2], 160, "%.0f", 100 * m->damping_ratio);
            snprintf(cells[n][3], 160, "%.3g \u00b1 %.3gi", m->eigen_re, m->eigen_im);
        }
        n++;
    }
    static const char al[] = "lrrr";
    rc_layout_table(&d->L, 4, h, n, cells, f, al, caption);
}

static void indices_table(doc *d, const char *caption)
{
    const rc_results *r = d->c->r;
    static const char *const h[] = { "Mission", "Speeds", "I<sub>0</sub>", "Q<sub>0</sub>", "I [m/s<sup>2</sup>]",
                                     "ISO 2631-1 comfort reaction", "VDV<sub>est</sub> [m/s<sup>1.75</sup>]" };
    static const double f[] = { 0.14, 0.20, 0.08, 0.08, 0.09, 0.29, 0.12 };
    static const double f_no_vdv[] = { 0.16, 0.21, 0.09, 0.09, 0.1, 0.35 };
    rc_layout_row cells[RC_TPL_MAX_LIST];
    int n = 0, n_vdv = 0;
    for (int k = 0; k < r->n_missions && n < RC_TPL_MAX_LIST; k++) {
        const rc_mission_result *m = &r->missions[k];
        const rc_speed_density *sd = &m->mission.speed;
        rc_text_escape(m->mission.name, cells[n][0], 160);
        if (!m->validity.valid) strncat(cells[n][0], " \u2020", 159 - strlen(cells[n][0])); /* flag: footnote below */
        if (rc_measured_low_coherence_mark(r, k)) strncat(cells[n][0], " \u2021", 159 - strlen(cells[n][0]));
        if (sd->kind == RC_SPEED_BETA && sd->a == 1 && sd->b == 1) snprintf(cells[n][1], 160, "uniform %g\u2013%g", sd->vmin, sd->vmax);
        else if (sd->kind == RC_SPEED_BETA) snprintf(cells[n][1], 160, "\u03b2 a=%.3g b=%.3g", sd->a, sd->b);
        else snprintf(cells[n][1], 160, "histogram, mean %.1f", rc_speed_mean(sd));
        snprintf(cells[n][2], 160, "%.1f", m->idx.index_I0);
        snprintf(cells[n][3], 160, "%.1f", m->idx.index_Q0);
        snprintf(cells[n][4], 160, "%.3g", m->idx.index_I);
        snprintf(cells[n][5], 160, "%s", m->band);
        if (m->vdv >= 0) snprintf(cells[n][6], 160, "%.3g", m->vdv);
        else snprintf(cells[n][6], 160, "\u2014");
        n_vdv += m->vdv >= 0;
        n++;
    }
    static const char al[] = "llrrrlr";
    /* the VDV estimate needs a mission duration: no column when no mission has one */
    rc_layout_table(&d->L, n_vdv ? 7 : 6, h, n, cells, n_vdv ? f : f_no_vdv, al, caption);
    rc_measured_coherence_note(&d->L, r);
    rc_report_validity_footnote(&d->L, r);
}

static void adhesion_table(doc *d, const char *caption)
{
    const rc_results *r = d->c->r;
    static const char *const h[] = { "Mission", "Static load front / rear [N]", "rms dynamic load front / rear [N]",
                                     "Adhesion index front", "Adhesion index rear" };
    static const double f[] = { 0.18, 0.24, 0.26, 0.16, 0.16 };
    rc_layout_row cells[RC_TPL_MAX_LIST];
    int n = 0;
    for (int k = 0; k < r->n_missions && n < RC_TPL_MAX_LIST; k++) {
        const rc_mission_result *m = &r->missions[k];
        rc_text_escape(m->mission.name, cells[n][0], 160);
        snprintf(cells[n][1], 160, "%.0f / %.0f", m->static_load[0], m->static_load[1]);
        snprintf(cells[n][2], 160, "%.0f / %.0f", m->adhesion[0] * m->static_load[0], m->adhesion[1] * m->static_load[1]);
        snprintf(cells[n][3], 160, "%.3f", m->adhesion[0]);
        snprintf(cells[n][4], 160, "%.3f", m->adhesion[1]);
        if (!isfinite(m->adhesion[0]) || !isfinite(m->adhesion[1])) /* a rig test without tyre loads */
            for (int col = 1; col < 5; col++) snprintf(cells[n][col], 160, "not measured");
        n++;
    }
    static const char al[] = "lrrrr";
    rc_layout_table(&d->L, 5, h, n, cells, f, al, caption);
}

/* Method: the settings of this run, per mission: the road, then the
 * weightings, factors, range, linearisation speed and quadrature. */
static void method_tables(doc *d)
{
    const rc_results *r = d->c->r;
    static const char *const h1[] = { "Mission", "Road", "S<sub>0</sub> [m<sup>3</sup>]", "\u03a9<sub>0</sub> [cycle/m]",
                                      "n<sub>1</sub> / n<sub>2</sub>", "G(1/2\u03c0) [m<sup>3</sup>]" };
    static const double f1[] = { 0.16, 0.26, 0.14, 0.15, 0.12, 0.17 };
    static const char *const h2[] = { "Mission", "Weighting x / z", "k<sub>x</sub> / k<sub>z</sub>", "\u03bd<sub>R</sub> [Hz]",
                                      "V<sub>lin</sub> [m/s]", "Speed quadrature" };
    static const double f2[] = { 0.16, 0.17, 0.13, 0.11, 0.13, 0.30 };
    rc_layout_row c1[RC_TPL_MAX_LIST], c2[RC_TPL_MAX_LIST];
    int n = 0;
    for (int k = 0; k < r->n_missions && n < RC_TPL_MAX_LIST; k++, n++) {
        const rc_mission *m = &r->missions[k].mission;
        rc_text_escape(m->name, c1[n][0], RC_LAYOUT_CELL);
        rc_text_escape(m->name, c2[n][0], RC_LAYOUT_CELL);
        rc_text_escape(m->road.name, c1[n][1], RC_LAYOUT_CELL);
        snprintf(c1[n][2], RC_LAYOUT_CELL, "%.4g", m->road.S0);
        snprintf(c1[n][3], RC_LAYOUT_CELL, "%.4g", m->road.n0);
        snprintf(c1[n][4], RC_LAYOUT_CELL, "%g / %g", m->road.n1, m->road.n2);
        snprintf(c1[n][5], RC_LAYOUT_CELL, "%.4g", rc_road_reference_level(&m->road));
        snprintf(c2[n][1], RC_LAYOUT_CELL, "%s / %s", rc_weighting_name(m->weight_x), rc_weighting_name(m->weight_z));
        snprintf(c2[n][2], RC_LAYOUT_CELL, "%g / %g", m->kx, m->kz);
        snprintf(c2[n][3], RC_LAYOUT_CELL, "%g", m->freq_max);
        if (r->measured) snprintf(c2[n][4], RC_LAYOUT_CELL, "measured");
        else snprintf(c2[n][4], RC_LAYOUT_CELL, "%.2f", r->missions[k].speed_lin);
        snprintf(c2[n][5], RC_LAYOUT_CELL, "%d panels \u00d7 %d points, %g\u2013%g m/s", m->quad_panels,
                 RC_SPEED_GL_ORDER, m->speed.vmin, m->speed.vmax);
    }
    rc_layout_table(&d->L, 6, h1, n, c1, f1, "llrrrr", "Roads of this run: G(\u03a9) = S<sub>0</sub>(\u03a9/\u03a9<sub>0</sub>)"
                    "<sup>\u2212n</sup> per cycle/m, and its level at 1/(2\u03c0) cycle/m, by which I<sub>0</sub> and "
                    "Q<sub>0</sub> are normalised.");
    rc_layout_table(&d->L, 6, h2, n, c2, f2, "llrrrl", "Weightings, factors, upper frequency, linearisation speed and "
                    "speed quadrature of this run.");
}

/* share of the x axis in I^2 and the change in I had eq. 30 been read with kx, not kx^2 */
static void x_share(const rc_results *r, double *share, double *change)
{
    *share = *change = 0;
    for (int k = 0; k < r->n_missions; k++) {
        const rc_mission_result *m = &r->missions[k];
        double I2 = m->idx.index_I * m->idx.index_I, x2 = m->idx.rms_x * m->idx.rms_x, kx = m->mission.kx;
        if (!(I2 > 0) || !(kx > 0)) continue;
        *share = fmax(*share, x2 / I2);
        *change = fmax(*change, fabs(sqrt((I2 - x2 + x2 / kx) / I2) - 1));
    }
}

static void method(doc *d)
{
    const rc_results *r = d->c->r;
    static const char *const fixed[] = {
        "<b>Model.</b> A non-linear in-plane multibody model (frame with rigidly attached rider, swingarm or "
        "engine unit, telescopic fork along the steering axis, two wheels; coordinates surge, heave, pitch, "
        "swingarm angle, fork travel and the wheel spins) is trimmed at constant speed and linearised by central "
        "differences: <i>M</i>q\u0308 + <i>C</i>q\u0307 + <i>K</i>q = <i>C</i><sub>road</sub>f\u0307 + "
        "<i>K</i><sub>road</sub>f, with f the road elevation under each contact point.",
        "<b>FRFs.</b> <i>H</i>(\u03c9) = \u2212\u03c9<sup>2</sup> <i>D</i>(<i>K</i> \u2212 \u03c9<sup>2</sup><i>M</i> + "
        "i\u03c9<i>C</i>)<sup>\u22121</sup>(<i>K</i><sub>road</sub> + i\u03c9<i>C</i><sub>road</sub>), per unit road "
        "displacement. Wheelbase filtering: <i>H</i>*(\u03c9, V) = <i>H</i><sub>f</sub> + <i>H</i><sub>r</sub> "
        "e<sup>\u2212i\u03c9p/V</sup>, p the wheelbase at trim.",
        "<b>Road convention.</b> A road is a one-sided displacement PSD per unit spatial frequency in cycles/m, "
        "G(\u03a9) = S<sub>0</sub>(\u03a9/\u03a9<sub>0</sub>)<sup>\u2212n</sup> in m<sup>3</sup> = m<sup>2</sup>/(cycle/m), "
        "n = n<sub>1</sub> below \u03a9<sub>0</sub> and n<sub>2</sub> above. The paper's Table 2 values are "
        "G at \u03a9<sub>0</sub> = 1/(2\u03c0) cycle/m (the wavenumber 1 rad/m), the ISO/TC108 draft's class centres; "
        "ISO 8608 classes are in the same unit at 0.1 cycle/m. At speed V the one-sided PSD per Hz is "
        "G(\u03bd, V) = G(\u03a9 = \u03bd/V)/V: the paper's eq. 19 read per Hz, with no 2\u03c0 (this reading fills the "
        "paper's Fig. 5 axes; read per rad/m, every road would be 2\u03c0 rougher). I<sub>0</sub> = I/\u221aG(1/2\u03c0) "
        "and Q<sub>0</sub> = Q/\u221aG(1/2\u03c0), with G(1/2\u03c0) the road's level at 1/(2\u03c0) cycle/m for every road "
        "type (listed per mission below), so that they compare with the paper's and do not depend on the road class.",
        "<b>Missions.</b> The mean PSD over the speed density p(V) is "
        "(|<i>H</i><sub>f</sub>|<sup>2</sup> + |<i>H</i><sub>r</sub>|<sup>2</sup>) w<sub>a</sub> + "
        "2|<i>H</i><sub>f</sub>||<i>H</i><sub>r</sub>|(cos \u0394\u03c6 w<sub>r</sub> \u2212 sin \u0394\u03c6 "
        "w<sub>i</sub>), with the mission weights w<sub>a</sub>, w<sub>r</sub>, w<sub>i</sub> (the integrals of G, "
        "G cos(\u03c9p/V) and G sin(\u03c9p/V) over p(V)) computed by Gauss-Legendre quadrature in 1/V, with breaks at "
        "the road's corner speed \u03bd/\u03a9<sub>0</sub> and at histogram edges, two more panels per period of the "
        "wheelbase phase and panels graded towards the ends of beta densities.",
    };
    /* measured FRFs (a rig test) replace the model and its FRFs */
    if (r->measured) rc_measured_method(&d->L, r);
    for (size_t i = r->measured ? 2 : 0; i < sizeof fixed / sizeof *fixed; i++) {
        char b[2400];
        snprintf(b, sizeof b, "%s%s", fixed[i], i + 1 < sizeof fixed / sizeof *fixed ? ""
                 : r->measured ? " The measured FRFs serve every mission speed."
                 : " Each mission uses the FRF linearised at its mean speed V<sub>lin</sub>.");
        rc_layout_paragraph(&d->L, b, BODY);
    }
    method_tables(d);
    double share, change;
    x_share(r, &share, &change);
    double fmax = r->n_missions ? r->missions[0].mission.freq_max : 20;
    char b[2400];
    snprintf(b, sizeof b,
        "<b>Indices.</b> With the weightings and factors of the table: I = (\u222b<sub>0</sub><sup>\u03bd<sub>R</sub></sup> "
        "k<sub>x</sub><sup>2</sup>W<sub>x</sub><sup>2</sup>G<sub>xx</sub> + k<sub>z</sub><sup>2</sup>W<sub>z</sub><sup>2</sup>"
        "G<sub>zz</sub> d\u03bd)<sup>1/2</sup>, the weighted rms acceleration, with k<sub>x</sub><sup>2</sup> as in "
        "ISO 2631-1's vector sum (the extracted eq. 30 may read k<sub>x</sub>; here the x axis carries at most "
        "%.2g %% of I<sup>2</sup>, so reading k<sub>x</sub> would change I by at most %.2g %%); Q = (\u222b "
        "(k<sub>x</sub><sup>2</sup>W<sub>x</sub><sup>2</sup>G<sub>xx</sub>)<sup>2</sup> + (k<sub>z</sub><sup>2</sup>"
        "W<sub>z</sub><sup>2</sup>G<sub>zz</sub>)<sup>2</sup> d\u03bd)<sup>1/4</sup>. Both integrals by the trapezoidal "
        "rule on the analysis grid, 0\u2013%g Hz in %g Hz steps (%d points), up to \u03bd<sub>R</sub>. The comfort "
        "reaction bands are those of ISO 2631-1 Annex C; the estimated VDV is 1.4 I T<sup>1/4</sup> for a mission that states its duration T. The adhesion "
        "index is the rms dynamic tyre load over the static load (0\u2013\u03bd<sub>R</sub>).",
        100 * share, 100 * change, (r->n_f - 1) * r->df, r->df, r->n_f);
    rc_layout_paragraph(&d->L, b, BODY);
    double I0 = r->n_missions ? r->missions[0].idx.index_I0 : 0, Q0 = r->n_missions ? r->missions[0].idx.index_Q0 : 0;
    char name[200] = "";
    if (r->n_missions) rc_text_escape(r->missions[0].mission.name, name, sizeof name);
    snprintf(b, sizeof b,
        "<b>Why Q<sub>0</sub> cannot match the paper's absolute values.</b> With a = k<sub>x</sub><sup>2</sup>"
        "W<sub>x</sub><sup>2</sup>G<sub>xx</sub> + k<sub>z</sub><sup>2</sup>W<sub>z</sub><sup>2</sup>G<sub>zz</sub>, "
        "the Cauchy\u2013Schwarz inequality on [0, \u03bd<sub>R</sub>] gives I<sup>4</sup> = (\u222b a d\u03bd)<sup>2</sup> "
        "\u2264 \u03bd<sub>R</sub> \u222b a<sup>2</sup> d\u03bd \u2264 2\u03bd<sub>R</sub> Q<sup>4</sup>, so Q<sub>0</sub> "
        "\u2265 I<sub>0</sub>/(2\u03bd<sub>R</sub>)<sup>1/4</sup>, and Q<sub>0</sub> \u2273 I<sub>0</sub>/"
        "\u03bd<sub>R</sub><sup>1/4</sup> when one axis dominates. For the paper's I<sub>0</sub> = 315 and "
        "\u03bd<sub>R</sub> = %g Hz that is %.0f (%.0f with one axis), against its printed Q<sub>0</sub> = 16.6: its "
        "Q<sub>0</sub> was not normalised as its eq. 33 says, and only ratios between missions compare. Here "
        "(%s): I<sub>0</sub> = %.1f, Q<sub>0</sub> = %.1f \u2265 %.1f.",
        fmax, 315 / pow(2 * fmax, 0.25), 315 / pow(fmax, 0.25),
        name, I0, Q0, I0 / pow(2 * fmax, 0.25));
    rc_layout_paragraph(&d->L, b, BODY);
    rc_layout_paragraph(&d->L,
        "<b>Limits.</b> The analysis is linear: suspension friction, end-stroke contact, tyre lift-off and large "
        "travels are not represented; results hold for asphalt roads, not off-road use.", BODY);
}

/* Keyframe strips of the animated modes (rendered before layout), each
 * scaled to the text width. */
static void animations(doc *d, const char *caption)
{
    const rc_modes *md = &d->c->r->modes;
    for (int i = 0; i < md->n; i++) {
        const rc_mode *m = &md->mode[i];
        const rc_image *im = &d->fs->strip[i];
        if (m->overdamped || !im->data) continue;
        char base[96];
        size_t k = 0;
        for (const char *p = m->name; *p && k + 1 < sizeof base; p++) base[k++] = *p == ' ' ? '-' : *p;
        base[k] = 0;
        cairo_surface_t *img = cairo_image_surface_create_for_data(im->data, CAIRO_FORMAT_RGB24, im->width,
                                                                   im->height, im->stride);
        if (cairo_surface_status(img) != CAIRO_STATUS_SUCCESS) { cairo_surface_destroy(img); continue; }
        double iw = im->width, ih = im->height;
        double W = rc_layout_width(&d->L), scale = W / iw, H = ih * scale;
        char cap[600], name[96];
        rc_text_escape(m->name, name, sizeof name);
        snprintf(cap, sizeof cap, "%s: %s mode, %.2f Hz, %.0f %% damping; phases of one cycle (animation: "
                 "<tt>modes/%s.gif</tt>).", caption, name, m->frequency_hz, 100 * m->damping_ratio, base);
        d->L.fig_no++;
        char full[700];
        snprintf(full, sizeof full, "<b>Figure %d:</b> %s", d->L.fig_no, cap);
        double tw, th;
        rc_text_size(d->L.cr, full, BODY - 0.5, false, W, &tw, &th);
        rc_layout_need(&d->L, H + th + 12);
        cairo_save(d->L.cr);
        cairo_translate(d->L.cr, d->L.margin, d->L.y);
        cairo_scale(d->L.cr, scale, scale);
        cairo_set_source_surface(d->L.cr, img, 0, 0);
        cairo_paint(d->L.cr);
        cairo_restore(d->L.cr);
        cairo_surface_destroy(img);
        d->L.y += H + 4;
        rc_text_paragraph(d->L.cr, full, BODY - 0.5, d->L.margin, d->L.y, W, false);
        d->L.y += th + 12;
    }
}

/* ---- the document ---- */

typedef struct {
    const figure_set *fs;
    const char *dir;
} body_args;

/* The report's body in one pass of rc_layout_write_pdf; L is the first
 * member of a doc. */
static void render(rc_layout *L, void *user)
{
    doc *d = (doc *)L;
    const body_args *ba = user;
    const rc_report_ctx *c = d->c;
    const figure_set *fs = ba->fs;
    const rc_template *t = c->in->tpl;
    rc_layout_new_page(&d->L);
    for (int i = 0; i < t->n_sections; i++) {
        const rc_section *s = &t->sections[i];
        char title_s[400], text_s[RC_TPL_TEXT * 2], cap[RC_TPL_TEXT * 2];
        expand(c, s, s->title, title_s, sizeof title_s);
        expand(c, s, s->text, text_s, sizeof text_s);
        expand(c, s, s->caption, cap, sizeof cap);
        rc_measured_caption(c->r, s, cap, sizeof cap);
        if (s->type == RC_SEC_ANIMATIONS && !c->in->animations) continue;
        if (needs_model(c->in, s)) continue;
        if (s->new_page && d->L.y > d->L.margin + 1) rc_layout_new_page(&d->L);
        if (s->type == RC_SEC_TITLE) {
            title_page(d);
            if (i + 1 < t->n_sections) rc_layout_new_page(&d->L);
            continue;
        }
        if (title_s[0]) {
            /* keep the heading, its text and the first table or figure together */
            double rows = s->type == RC_SEC_MODES ? c->r->modes.n : s->type == RC_SEC_INDICES || s->type == RC_SEC_ADHESION
                        ? c->r->n_missions : s->type == RC_SEC_VEHICLE ? 16 : 2;
            double keep = s->type == RC_SEC_FIGURE && fs->fig[i] ? fs->height[i] + 50 : 60 + 15 * (rows + 2);
            if (text_s[0]) {
                double tw, th;
                rc_text_size(d->L.cr, text_s, BODY, false, rc_layout_width(&d->L), &tw, &th);
                keep += th + 6;
            }
            rc_layout_heading(&d->L, i, title_s, s->type != RC_SEC_CONTENTS, keep);
        }
        if (text_s[0]) rc_layout_paragraph(&d->L, text_s, BODY);
        switch (s->type) {
        case RC_SEC_CONTENTS:
            rc_layout_contents(&d->L, t->n_sections);
            rc_layout_new_page(&d->L);
            break;
        case RC_SEC_VEHICLE: vehicle_tables(d, fs->trims[i]); break;
        case RC_SEC_MODES: modes_table(d, cap[0] ? cap : "Modal characteristics."); break;
        case RC_SEC_INDICES: indices_table(d, cap[0] ? cap : "Missions and comfort indices."); break;
        case RC_SEC_ADHESION: adhesion_table(d, cap[0] ? cap : "Tyre load variation."); break;
        case RC_SEC_METHOD: method(d); break;
        case RC_SEC_ANIMATIONS: animations(d, cap[0] ? cap : "Mode shape"); break;
        case RC_SEC_TIME_DOMAIN: if (fs->td[i]) rc_time_domain_render(&d->L, fs->td[i], cap); break;
        case RC_SEC_FIGURE:
            if (fs->fig[i]) rc_layout_figure(&d->L, fs->fig[i], fs->height[i], cap);
            break;
        default: break;
        }
    }
}

/* A note for every section that names missions not in the run. */
static void section_notes(const rc_report_input *in)
{
    const rc_template *t = in->tpl;
    for (int i = 0; i < t->n_sections && in->note; i++) {
        const rc_section *s = &t->sections[i];
        char body[600], msg[800];
        if (!rc_section_note(in->results, s, body, sizeof body)) continue;
        snprintf(msg, sizeof msg, "template section %d (%s): %s", i + 1,
                 s->type == RC_SEC_FIGURE ? rc_figure_kind_name(s->figure) : "table", body);
        in->note(in->user, msg);
    }
}

/* Every figure section's figure, built through the plotting module. */
static rc_status build_figures(const rc_report_ctx *c, figure_set *fs, double W, char *why, size_t n)
{
    const rc_report_input *in = c->in;
    const rc_template *t = in->tpl;
    int fig_count = 0, n_figs = 0;
    for (int i = 0; i < t->n_sections; i++) n_figs += t->sections[i].type == RC_SEC_FIGURE && !needs_model(in, &t->sections[i]);
    for (int i = 0; i < t->n_sections; i++) {
        const rc_section *s = &t->sections[i];
        if (s->type != RC_SEC_FIGURE || needs_model(in, s)) continue;
        char name[96], date[40];
        snprintf(name, sizeof name, "fig%02d-%s", ++fig_count, rc_figure_kind_name(s->figure));
        rc_status st = rc_fig_build(c, s, name, W, &fs->fig[i], why, n);
        if (st != RC_OK) return st;
        snprintf(date, sizeof date, "%sT00:00:00Z", in->date);
        rc_figure_set_date(fs->fig[i], date);
        if (in->progress) in->progress(in->user, "report: figures", fig_count, n_figs);
        /* figures are drawn at their own aspect in the report */
        fs->height[i] = s->figure == RC_FIG_FRF ? 600 : s->figure == RC_FIG_NYQUIST ? 270 : s->figure == RC_FIG_SENSITIVITY ? 260
                      : s->figure == RC_FIG_SWEEP ? rc_figure_height(fs->fig[i]) : 240;
    }
    return RC_OK;
}

/* The trims of every vehicle section, at its speeds (default 5, 20, 35 m/s),
 * started from the analysis trim. */
static rc_status solve_trims(const rc_report_input *in, figure_set *fs)
{
    static const double def[3] = { 5, 20, 35 };
    const rc_template *t = in->tpl;
    for (int i = 0; i < t->n_sections && in->model; i++) {
        const rc_section *s = &t->sections[i];
        if (s->type != RC_SEC_VEHICLE) continue;
        trim_table *tt = fs->trims[i] = calloc(1, sizeof *tt);
        if (!tt) return RC_ERR_NOMEM;
        tt->n = s->n_speeds ? s->n_speeds : 3;
        for (int k = 0; k < tt->n; k++) {
            tt->speed[k] = s->n_speeds ? s->speeds[k] : def[k];
            tt->ok[k] = rc_trim_solve_from(in->model, tt->speed[k], &in->results->trim.state, &tt->trim[k]) == RC_OK;
        }
    }
    return RC_OK;
}

/* The simulated journeys of every time_domain section (its first mission). */
static rc_status simulate_sections(const rc_report_ctx *c, figure_set *fs, double W, char *why, size_t n)
{
    const rc_report_input *in = c->in;
    for (int i = 0; i < in->tpl->n_sections; i++) {
        const rc_section *s = &in->tpl->sections[i];
        if (s->type != RC_SEC_TIME_DOMAIN || needs_model(in, s)) continue;
        const rc_mission_result *sel[RC_TPL_MAX_LIST];
        if (rc_section_missions(c->r, s, sel) <= 0) continue;
        rc_status st = rc_time_domain_create(in->model, &sel[0]->mission, W, in->date, &fs->td[i], why, n);
        if (st != RC_OK) return st;
    }
    return RC_OK;
}

/* DIR/modes/<mode>.gif for every oscillating mode, keyframe strips kept in fs. */
static rc_status render_animations(const rc_report_input *in, figure_set *fs, const char *dir, char *why, size_t n)
{
    const rc_template *t = in->tpl;
    bool want = false;
    for (int i = 0; i < t->n_sections; i++) want |= t->sections[i].type == RC_SEC_ANIMATIONS;
    if (!want || !in->animations || !in->model) return RC_OK;
    const rc_results *r = in->results;
    char mdir[4200];
    snprintf(mdir, sizeof mdir, "%s/modes", dir);
    if (rc_out_mkdirs(mdir) != 0) { snprintf(why, n, "cannot create %s", mdir); return RC_ERR_IO; }
    rc_renderer *ren = NULL;
    rc_anim_options ao = rc_anim_defaults();
    ao.progress = in->progress;
    ao.progress_user = in->user;
    if (in->animation_frames) ao.frames = in->animation_frames;
    rc_status st = rc_renderer_create(in->model, ao.width, ao.height, &ren, why, n);
    for (int i = 0; i < r->modes.n && i < RC_MAX_MODES && st == RC_OK; i++)
        if (!r->modes.mode[i].overdamped)
            st = rc_anim_mode(ren, in->model, &r->trim, &r->modes.mode[i], &ao, mdir, &fs->strip[i], why, n);
    rc_renderer_destroy(ren);
    return st;
}

static rc_status write_pdf(const rc_report_ctx *c, const figure_set *fs, const char *dir, char *why, size_t n)
{
    const rc_report_input *in = c->in;
    const rc_template *t = in->tpl;
    doc d;
    memset(&d, 0, sizeof d);
    char v[200], tt[200];
    d.c = c;
    d.fs = fs;
    d.L.letter = t->letter;
    snprintf(d.L.title, sizeof d.L.title, "%s: %s", t->title, in->vehicle->name);
    rc_text_escape(in->vehicle->name, v, sizeof v);
    rc_text_escape(t->title, tt, sizeof tt);
    snprintf(d.L.header, sizeof d.L.header, "%s \u2014 %s", tt, v);
    snprintf(d.L.date, sizeof d.L.date, "%s", in->date);
    body_args ba = { fs, dir };
    return rc_layout_write_pdf(&d.L, dir, "report.pdf", render, &ba, why, n);
}

static rc_status write_figures(const rc_report_input *in, const figure_set *fs, const char *dir, char *why, size_t n)
{
    char figdir[4096];
    snprintf(figdir, sizeof figdir, "%s/figures", dir);
    if (rc_out_mkdirs(figdir) != 0) { snprintf(why, n, "cannot create %s", figdir); return RC_ERR_IO; }
    for (int i = 0; i < in->tpl->n_sections; i++)
        if (fs->fig[i] && rc_figure_write(fs->fig[i], figdir, in->dpi) != 0) {
            snprintf(why, n, "cannot write figure %s in %s%s%s", rc_figure_name(fs->fig[i]), figdir,
                     rc_out_last_error()[0] ? ": " : "", rc_out_last_error());
            return rc_out_last_status();
        }
    for (int i = 0; i < in->tpl->n_sections; i++)
        if (fs->td[i] && rc_time_domain_write(fs->td[i], figdir, in->dpi) != 0) {
            snprintf(why, n, "cannot write the time-domain figures in %s", figdir);
            return RC_ERR_IO;
        }
    return RC_OK;
}

static void figure_set_free(figure_set *fs)
{
    if (!fs) return;
    for (int i = 0; i < RC_TPL_MAX_SECTIONS; i++) {
        rc_figure_destroy(fs->fig[i]);
        free(fs->trims[i]);
        rc_time_domain_destroy(fs->td[i]);
    }
    for (int i = 0; i < RC_MAX_MODES; i++) rc_image_clear(&fs->strip[i]);
    free(fs);
}

/* Everything the pages show is computed first (figures and their sensitivity
 * maps, trims, animations and keyframe strips); the layout only places it. */
rc_status rc_report_write(const rc_report_input *in, const char *dir, char *why, size_t n)
{
    why[0] = 0;
    rc_report_ctx c = { in, in->results };
    figure_set *fs = calloc(1, sizeof *fs);
    if (!fs) return RC_ERR_NOMEM;
    double W = (in->tpl->letter ? 612 : 595.276) - 120;
    section_notes(in);
    rc_status st = build_figures(&c, fs, W, why, n);
    if (st == RC_OK) st = solve_trims(in, fs);
    if (st == RC_OK) st = simulate_sections(&c, fs, W, why, n);
    if (st == RC_OK) st = render_animations(in, fs, dir, why, n);
    if (st == RC_OK) st = write_pdf(&c, fs, dir, why, n);
    if (st == RC_OK) st = write_figures(in, fs, dir, why, n);
    figure_set_free(fs);
    return st;
}
