/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The fit report: one A4 page with the parameter table (start, fitted, 95 %
 * interval, correlations) and a figure of measured, start and fitted FRF
 * magnitudes and phases of the saddle with the weighted residuals before
 * and after; the figure also as PDF/SVG/PNG/CSV through the plotting module. */
#include "fit_report.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cairo.h>
#include <cairo-pdf.h>

#include "output.h"
#include "plot.h"
#include "text.h"

static int out_index(const rc_fit_result *r, const char *name)
{
    for (int o = 0; o < r->n_out; o++)
        if (!strcmp(r->out_name[o], name)) return o;
    return -1;
}

/* Phase with the line broken (NAN) where it wraps across +-pi. */
static int phase_line(const rc_fit_result *r, const double complex *H, int o, int k, double *x, double *y)
{
    int n = 0;
    for (int i = 0; i < r->n_f; i++) {
        double a = carg(H[((size_t)i * r->n_out + o) * 2 + k]);
        if (n > 0 && isfinite(y[n - 1]) && fabs(a - y[n - 1]) > M_PI) { x[n] = r->freq[i]; y[n++] = NAN; }
        x[n] = r->freq[i];
        y[n++] = a;
    }
    return n;
}

static const char *const pad_name[2] = { "front", "rear" };

/* The frequencies where output o's coherence to pad k is below the test's
 * threshold, shaded on p (legend: an entry in p's legend). */
static void low_coherence(rc_panel *p, const rc_fit_result *r, int o, int k, bool legend, double *x, double *y)
{
    if (o < 0) return;
    for (int i = 0; i < r->n_f; i++) {
        x[i] = r->freq[i];
        y[i] = r->coherence[((size_t)i * r->n_out + o) * 2 + k];
    }
    char lab[80], csv[120];
    snprintf(lab, sizeof lab, "\u03b3<sup>2</sup> &lt; %g", r->coherence_min);
    snprintf(csv, sizeof csv, "coherence %s %s [1]", r->out_name[o], pad_name[k]);
    rc_panel_flag_bands(p, legend ? lab : NULL, csv, r->n_f, x, y, r->coherence_min);
}

/* Panel (row, k): |H| of output o (saddle `axis`) to pad k, measured, start
 * and fitted; no lines when the test has no such output (o < 0). */
static void mag_panel(rc_figure *f, int row, const rc_fit_result *r, int o, const char *axis, int k, bool legend,
                      double *x, double *y)
{
    rc_panel *p = rc_figure_panel(f, row, k);
    char t[160];
    snprintf(t, sizeof t, "|H| saddle %s, %s pad", axis, pad_name[k]);
    rc_panel_title(p, t);
    if (!legend) rc_panel_legend(p, false);
    rc_panel_x_axis(p, "frequency (Hz)", "frequency [Hz]", RC_SCALE_LINEAR, NAN, NAN);
    rc_panel_y_axis(p, "(m/s<sup>2</sup>)/m", "magnitude [(m/s^2)/m]", RC_SCALE_LOG, NAN, NAN);
    if (o < 0) return;
    const double complex *H[3] = { r->H_meas, r->H_start, r->H_fit };
    static const char *const label[3] = { "measured", "start", "fitted" };
    static const rc_line_style style[3] = { RC_LINE_SOLID, RC_LINE_DASHED, RC_LINE_SOLID };
    for (int s = 0; s < 3; s++) {
        for (int i = 0; i < r->n_f; i++) {
            x[i] = r->freq[i];
            y[i] = cabs(H[s][((size_t)i * r->n_out + o) * 2 + k]);
        }
        rc_panel_series(p, label[s], r->n_f, x, y, s, style[s]);
    }
    low_coherence(p, r, o, k, legend && k == 0, x, y);
}

/* Weighted log-magnitude residual of every output to pad k, rms over outputs. */
static void residual_panel(rc_panel *p, const rc_fit_result *r, int k, double *x, double *y)
{
    const double complex *H[2] = { r->H_start, r->H_fit };
    static const char *const label[2] = { "start", "fitted" };
    for (int s = 0; s < 2; s++) {
        for (int i = 0; i < r->n_f; i++) {
            double sum = 0;
            int used = 0;   /* the outputs fitted at this frequency (weight > 0) */
            for (int o = 0; o < r->n_out; o++) {
                size_t q = ((size_t)i * r->n_out + o) * 2 + k;
                double complex ratio = r->H_meas[q] != 0 && H[s][q] != 0 ? H[s][q] / r->H_meas[q] : 1;
                double lm = log(cabs(ratio)), ph = carg(ratio);
                sum += r->weight[q] * (lm * lm + ph * ph);
                used += r->weight[q] > 0;
            }
            x[i] = r->freq[i];
            y[i] = used ? sqrt(sum / (2.0 * used)) : 0;
        }
        rc_panel_series(p, label[s], r->n_f, x, y, s + 1, s ? RC_LINE_SOLID : RC_LINE_DASHED);
    }
}

rc_figure *rc_fit_figure(const rc_fit_result *r, double width)
{
    rc_figure *f = rc_figure_create("fit-frf", width, 560, 4, 2);
    size_t n = 2 * (size_t)r->n_f + 2;
    double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y);
    if (!f || !x || !y) { free(x); free(y); rc_figure_destroy(f); return NULL; }
    int oz = out_index(r, "saddle_z"), ox = out_index(r, "saddle_x");
    char t[160];
    for (int k = 0; k < 2; k++) {
        mag_panel(f, 0, r, oz, "z", k, true, x, y);
        rc_panel *p = rc_figure_panel(f, 1, k);
        snprintf(t, sizeof t, "phase saddle z, %s pad", pad_name[k]);
        rc_panel_title(p, t);
        rc_panel_legend(p, false);
        rc_panel_x_axis(p, "frequency (Hz)", "frequency [Hz]", RC_SCALE_LINEAR, NAN, NAN);
        rc_panel_y_axis(p, "phase (rad)", "phase [rad]", RC_SCALE_LINEAR, -M_PI, M_PI);
        rc_panel_y_pi(p);
        const double complex *H[3] = { r->H_meas, r->H_start, r->H_fit };
        static const char *const label[3] = { "measured", "start", "fitted" };
        for (int s = 0; s < 3 && oz >= 0; s++) {
            int m = phase_line(r, H[s], oz, k, x, y);
            rc_panel_series(p, label[s], m, x, y, s, s == 1 ? RC_LINE_DASHED : RC_LINE_SOLID);
        }
        low_coherence(p, r, oz, k, false, x, y);
        mag_panel(f, 2, r, ox, "x", k, false, x, y);
        p = rc_figure_panel(f, 3, k);
        snprintf(t, sizeof t, "weighted residual, %s pad", pad_name[k]);
        rc_panel_title(p, t);
        rc_panel_x_axis(p, "frequency (Hz)", "frequency [Hz]", RC_SCALE_LINEAR, NAN, NAN);
        rc_panel_y_axis(p, "&#8730;w &#183; |ln(H/H<sub>m</sub>)|", "weighted residual [1]", RC_SCALE_LOG, NAN, NAN);
        residual_panel(p, r, k, x, y);
    }
    free(x);
    free(y);
    return f;
}

static cairo_status_t write_to(void *closure, const unsigned char *data, unsigned int len)
{
    return fwrite(data, 1, len, closure) == len ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

/* The parameter table: one row per parameter, then the correlations. */
static double table(cairo_t *cr, const rc_fit_result *r, double x, double y, double w)
{
    static const char *const head[5] = { "<b>parameter</b>", "<b>start</b>", "<b>fitted</b>", "<b>95 % interval</b>",
                                         "<b>bounds</b>" };
    double col[5] = { 0, 0.42, 0.55, 0.70, 0.86 };
    for (int c = 0; c < 5; c++) rc_text_draw(cr, head[c], 8, x + col[c] * w, y, 0, 0, 0, false);
    y += 13;
    for (int j = 0; j < r->n_par; j++) {
        char cells[5][160], esc[160];
        rc_text_escape(r->par[j].path, esc, sizeof esc);
        snprintf(cells[0], sizeof cells[0], "<tt>%s</tt>", esc);
        snprintf(cells[1], sizeof cells[1], "%.5g", r->start[j]);
        snprintf(cells[2], sizeof cells[2], "%.5g", r->value[j]);
        snprintf(cells[3], sizeof cells[3], "&#177;%.3g (%.2g %%)", r->ci95[j], 100 * r->ci95[j] / fabs(r->value[j]));
        snprintf(cells[4], sizeof cells[4], "%.4g to %.4g", r->par[j].lo, r->par[j].hi);
        for (int c = 0; c < 5; c++) rc_text_draw(cr, cells[c], 8, x + col[c] * w, y, 0, 0, 0, false);
        y += 12;
    }
    y += 6;
    rc_text_draw(cr, "<b>correlations</b>", 8, x, y, 0, 0, 0, false);
    y += 13;
    for (int i = 0; i < r->n_par; i++) {
        char line[1024] = "", cell[32];
        for (int j = 0; j < r->n_par; j++) {
            snprintf(cell, sizeof cell, "%s%+.3f", j ? "   " : "", r->corr[i * r->n_par + j]);
            strncat(line, cell, sizeof line - strlen(line) - 1);
        }
        char esc[160], full[1300];
        rc_text_escape(r->par[i].path, esc, sizeof esc);
        snprintf(full, sizeof full, "<tt>%s</tt>", line);
        rc_text_draw(cr, esc, 8, x, y, 0, 0, 0, false);
        rc_text_draw(cr, full, 8, x + 0.42 * w, y, 0, 0, 0, false);
        y += 12;
    }
    return y;
}

int rc_fit_report_write(const rc_fit_result *r, const char *test_name, const char *vehicle_name, const char *date,
                        const char *dir, double dpi)
{
    const double W = 595.276, H = 841.89, margin = 50, w = W - 2 * margin;
    rc_figure *fig = rc_fit_figure(r, w);
    if (!fig) return -1;
    char iso[40];
    snprintf(iso, sizeof iso, "%sT00:00:00Z", date);
    rc_figure_set_date(fig, iso);
    rc_outfile o;
    if (rc_out_open(&o, dir, "fit-report.pdf")) { rc_figure_destroy(fig); return -1; }
    cairo_surface_t *s = cairo_pdf_surface_create_for_stream(write_to, o.f, W, H);
    cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATE_DATE, iso);
    cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_MOD_DATE, iso);
    cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_TITLE, "Fit to a rig test");
    cairo_t *cr = cairo_create(s);
    rc_text_setup(cr, false);
    char t[1200], a[200], b[200];
    rc_text_escape(vehicle_name, a, sizeof a);
    rc_text_escape(test_name, b, sizeof b);
    double y = margin;
    snprintf(t, sizeof t, "Fit of %s to the rig test %s", a, b);
    y += rc_text_paragraph(cr, t, 13, margin, y, w, true) + 6;
    snprintf(t, sizeof t,
             "%d parameters, %d residuals (%d frequencies %.3g-%.3g Hz &#215; %d outputs &#215; 2 pads &#215; "
             "log-magnitude and phase), weighted by the coherence &#947;<sup>2</sup>/(1&#8722;&#947;<sup>2</sup>); "
             "model at %g m/s; %d Levenberg-Marquardt iterations; weighted rms residual %.4g at the start, %.4g "
             "fitted; condition number of the scaled Jacobian %.3g. Intervals: 95 %% (Student t) from the "
             "covariance s<sup>2</sup>(J<sup>T</sup>J)<sup>&#8722;1</sup>. Shaded on the FRFs: the test's coherence "
             "&#947;<sup>2</sup> below %g (those points weigh less, not nothing). Written %s.",
             r->n_par, r->n_res, r->n_f, r->freq[0], r->freq[r->n_f - 1], r->n_out, r->speed, r->iterations,
             r->rms_start, r->rms, r->cond, r->coherence_min, date);
    y += rc_text_paragraph(cr, t, 8.5, margin, y, w, false) + 8;
    y = table(cr, r, margin, y, w) + 10;
    rc_figure_draw(fig, cr, margin, y, w, fmin(560, H - margin - y));
    cairo_show_page(cr);
    cairo_status_t st = cairo_status(cr);
    cairo_destroy(cr);
    cairo_surface_finish(s);
    if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(s);
    cairo_surface_destroy(s);
    int bad = st != CAIRO_STATUS_SUCCESS;
    if (bad) rc_out_abort(&o);
    else bad = rc_out_commit(&o) != 0;
    char figdir[4200];
    snprintf(figdir, sizeof figdir, "%s/figures", dir);
    if (!bad) bad = rc_out_mkdirs(figdir) != 0 || rc_figure_write(fig, figdir, dpi) != 0;
    rc_figure_destroy(fig);
    return bad ? -1 : 0;
}
