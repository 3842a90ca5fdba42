/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RC_PLOT_H
#define RC_PLOT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>
#include <cairo.h>

/* Private to src/output (the report's figures); not installed.
 * One plotting module for every figure: panels of line series on linear or
 * log axes, phase axes in multiples of pi, polar (Nyquist) panels with
 * vectors, contour maps with labelled iso-lines, modal markers, legends that
 * avoid the data. Text is Pango markup. Output: PDF, SVG, PNG and the CSV of
 * exactly what is drawn; or drawing into a report page (rc_figure_draw). */

typedef enum { RC_SCALE_LINEAR, RC_SCALE_LOG } rc_scale;
typedef enum { RC_LINE_SOLID, RC_LINE_DASHED, RC_LINE_DOTTED, RC_LINE_DASHDOT } rc_line_style;

/// Tick positions of one axis.
typedef struct {
    int n_major, n_minor;
    double major[64];
    double minor[256];
    char label[64][48];  /* Pango markup for each major tick */
    double lo, hi;       /* the axis range (nice-rounded when auto) */
} rc_ticks;

/// Linear ticks at 1, 2 or 5 x 10^k with about `target` intervals; if
/// `expand`, lo/hi are widened to tick multiples.
void rc_ticks_linear(double lo, double hi, int target, bool expand, rc_ticks *t);
/// Logarithmic ticks: decades as majors, 2..9 as minors (lo, hi > 0); widened
/// to whole decades when `expand`.
void rc_ticks_log(double lo, double hi, bool expand, rc_ticks *t);
/// Ticks at multiples of pi/2 labelled "-pi", "-pi/2", "0", ...
void rc_ticks_pi(double lo, double hi, rc_ticks *t);

/// A line segment of an iso-line.
typedef struct {
    double x0, y0, x1, y1;
} rc_segment;

/// Marching squares on z (ny rows × nx columns, row-major, z[j*nx+i] at
/// (x[i], y[j])) for one level; ambiguous cells are resolved by the cell
/// mean. Writes at most `max` segments, returns how many there are.
int rc_contour_segments(int nx, int ny, const double *x, const double *y, const double *z, double level,
                        rc_segment *seg, int max);

typedef struct rc_figure rc_figure;
typedef struct rc_panel rc_panel;

/// A figure of rows × cols panels, width × height in points. Errors: NULL.
rc_figure *rc_figure_create(const char *name, double width_pt, double height_pt, int rows, int cols);
void rc_figure_destroy(rc_figure *f);
const char *rc_figure_name(const rc_figure *f);
/// Height in points, as created.
double rc_figure_height(const rc_figure *f);
/// False when an allocation failed while the figure was built (a series,
/// marker or map is missing from it).
bool rc_figure_ok(const rc_figure *f);
/// Creation date written into PDF output (ISO 8601, e.g. "2026-12-13T00:00:00Z").
void rc_figure_set_date(rc_figure *f, const char *iso8601);
/* Stacked panels (e.g. time histories) with aligned axes: the plot areas of
 * each column get the widest left margin and right gap (tick labels, an
 * outside legend) of that column's panels. */
void rc_figure_align_columns(rc_figure *f, bool on);
rc_panel *rc_figure_panel(rc_figure *f, int row, int col);

void rc_panel_title(rc_panel *p, const char *markup);
/// Whether the panel draws a legend of its labelled series (default true);
/// without one the labels still name the series in the CSV.
void rc_panel_legend(rc_panel *p, bool show);
/// Axis label (markup), plain-text name with unit for the CSV, scale and
/// range (NAN for automatic).
void rc_panel_x_axis(rc_panel *p, const char *markup, const char *csv_name, rc_scale s, double lo, double hi);
void rc_panel_y_axis(rc_panel *p, const char *markup, const char *csv_name, rc_scale s, double lo, double hi);
/// y ticks at multiples of pi/2 (phase plots).
void rc_panel_y_pi(rc_panel *p);
/// Equal-aspect polar panel with circles and angle labels (Nyquist).
void rc_panel_polar(rc_panel *p);
/// Add a series (copied). color: palette index, or -1 for the next one.
void rc_panel_series(rc_panel *p, const char *label, int n, const double *x, const double *y, int color,
                     rc_line_style style);
/// Vertical marker line with a label at the top (modal frequencies).
void rc_panel_vline(rc_panel *p, double x, const char *label);
/// Shaded vertical bands where v[i] < threshold (n points, x increasing):
/// a flagged point covers the half-intervals to its neighbours, so a run of
/// flagged points is one band. label (markup): the legend entry, a shaded
/// swatch (NULL: none); the CSV has every point (x, v) as the series
/// csv_name and each band's ends (series "<csv_name> below <threshold>", x
/// the start, y the end). One per panel.
void rc_panel_flag_bands(rc_panel *p, const char *label, const char *csv_name, int n, const double *x, const double *v,
                         double threshold);
/// Arrow from (x0, y0) to (x1, y1) with a label at its head.
void rc_panel_vector(rc_panel *p, double x0, double y0, double x1, double y1, const char *label, int color);
/// A marked point (filled circle) with a label.
void rc_panel_point(rc_panel *p, double x, double y, const char *label);
/// Contour map of z (as rc_contour_segments) at the given levels, labelled.
void rc_panel_contour(rc_panel *p, int nx, int ny, const double *x, const double *y, const double *z,
                      int n_levels, const double *levels, const char *z_csv_name);

/// Write DIR/<name>.pdf, .svg, .png (at dpi) and .csv. Returns 0 or -1.
int rc_figure_write(rc_figure *f, const char *dir, double dpi);
/// Parts of rc_figure_write: RC_FIGURE_SVG, _PDF, _PNG and _CSV the files
/// (written in the order PDF, SVG, PNG, CSV), RC_FIGURE_OTHERS all but the
/// SVG. Cairo numbers the SVG's groups from a process-wide counter of
/// surfaces, so SVGs are begun (rc_figure_svg_begin) or written in a fixed
/// order before any other surface is made; the other files may be written
/// on any thread, the CSV (no Cairo) at any time.
enum { RC_FIGURE_SVG = 1, RC_FIGURE_PDF = 2, RC_FIGURE_PNG = 4, RC_FIGURE_CSV = 8, RC_FIGURE_OTHERS = 14 };
int rc_figure_write_parts(rc_figure *f, const char *dir, double dpi, int parts);
/// The SVG of f begun: DIR/<name>.svg open and its surface made, Cairo's
/// count of surfaces left where writing the whole SVG would (plot.c); SVGs
/// begun in a fixed order get the numbers of writing them one after another
/// in that order, and may then be drawn on any thread beside any surface.
/// NULL when it failed (rc_out_last_error says why; nothing is left open).
typedef struct rc_figure_svg rc_figure_svg;
rc_figure_svg *rc_figure_svg_begin(rc_figure *f, const char *dir);
/// Draw the begun SVG, finish and commit its file; frees j. 0 or -1.
int rc_figure_svg_end(rc_figure_svg *j);
/// Draw into a cairo context in the rectangle (x, y, w, h) in the context's
/// units (points).
void rc_figure_draw(rc_figure *f, cairo_t *cr, double x, double y, double w, double h);
/// Write the CSV of what is drawn to an open file.
void rc_figure_csv(const rc_figure *f, FILE *o);

/// Okabe-Ito colour-blind-safe palette, 8 colours: index -> r, g, b in 0..1.
void rc_palette(int index, double rgb[3]);

#endif
