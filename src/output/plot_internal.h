/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private to the plotting module (plot.c: figure data, CSV and files;
 * plot_ticks.c; plot_contours.c; plot_legends.c; plot_panels.c): the
 * figure's data structures and the drawing helpers they share. */
#ifndef RC_PLOT_INTERNAL_H
#define RC_PLOT_INTERNAL_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cairo.h>

#include "plot.h"
#include "text.h"

#define MAX_PANELS 8
#define FONT_SIZE 8.5
#define TICK_LEN 4.0

/* ---- figure data ---- */

typedef struct {
    char *label;
    int n;
    double *x, *y;
    int color;
    rc_line_style style;
} series;

typedef struct {
    double x;
    char *label;
} vline;

typedef struct {
    double x0, y0, x1, y1;
    char *label;
    int color;
} vector;

typedef struct {
    double x, y;
    char *label;
} mark;

typedef struct {
    char *label, *csv;   /* legend markup; plain CSV name of the values */
    int n;
    double *x, *v;       /* n: the points and their values */
    double threshold;    /* a point is flagged where v < threshold */
} flag_bands;

typedef struct {
    int nx, ny, nlev;
    double *x, *y, *z;
    double levels[32];
    char *csv_name;
} contour;

typedef struct {
    char *label, *csv;   /* markup; plain name with unit for the CSV */
    rc_scale scale;
    double lo, hi;       /* NAN: automatic */
} axis;

struct rc_panel {
    char *title;
    axis x, y;
    bool ypi, polar;
    bool no_legend;      /* labels name the series in the CSV only */
    series *s;
    int ns, next_color;
    vline *v;
    int nv;
    vector *vec;
    int nvec;
    mark *mk;
    int nmk;
    contour *ct;
    flag_bands *fb;      /* NULL: no shaded bands */
    bool failed;         /* an allocation failed: something is missing */
};

struct rc_figure {
    char name[96];
    char date[32];       /* PDF creation date, ISO 8601 */
    double w, h;
    int rows, cols;
    bool align_columns;  /* the plot areas of a column share their left and right edges */
    rc_panel panel[MAX_PANELS];
};

/* A panel's plot area in points and its axes. */
typedef struct {
    double x, y, w, h;   /* plot area in points */
    rc_ticks tx, ty;
    bool xlog, ylog;
} frame;

static inline double map_x(const frame *fr, double v)
{
    double a = fr->tx.lo, b = fr->tx.hi;
    if (fr->xlog) { v = log10(v); a = log10(a); b = log10(b); }
    return fr->x + (v - a) / (b - a) * fr->w;
}

static inline double map_y(const frame *fr, double v)
{
    double a = fr->ty.lo, b = fr->ty.hi;
    if (fr->ylog) { v = log10(v); a = log10(a); b = log10(b); }
    return fr->y + fr->h - (v - a) / (b - a) * fr->h;
}

static inline void set_color(cairo_t *cr, int idx)
{
    double c[3];
    rc_palette(idx, c);
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
}

static inline void set_dash(cairo_t *cr, rc_line_style st)
{
    static const double dashed[] = { 5, 3 }, dotted[] = { 1, 2 }, dashdot[] = { 5, 2, 1, 2 };
    switch (st) {
    case RC_LINE_DASHED: cairo_set_dash(cr, dashed, 2, 0); break;
    case RC_LINE_DOTTED: cairo_set_dash(cr, dotted, 2, 0); break;
    case RC_LINE_DASHDOT: cairo_set_dash(cr, dashdot, 4, 0); break;
    default: cairo_set_dash(cr, NULL, 0, 0); break;
    }
}

static inline void text_size(cairo_t *cr, const char *markup, double size, double *w, double *h)
{
    rc_text_size(cr, markup, size, false, 0, w, h);
}

static inline void text(cairo_t *cr, const char *markup, double size, double x, double y, double ax, double ay,
                 double angle, bool bold)
{
    rc_text_draw(cr, markup, size, x, y, ax, ay, angle, bold);
}

/// "−1.5", "0", "20": decimals from the tick step, Unicode minus.
void rc_plot_format_number(double v, double step, char *out, size_t n);
/// A rectangle on the page, points (x, y: top left).
typedef struct { double x, y, w, h; } rc_box;
/// Iso-lines of a panel's contour map, labelled inside the plot area; a
/// label keeps clear of the n_avoid boxes (marked points and their labels)
/// when a segment of its line allows.
void rc_plot_draw_contours(cairo_t *cr, const frame *fr, const contour *c, const rc_box *avoid, int n_avoid);
/// Where the legend goes: an inner corner covering no data, else outside on
/// the right (the plot area narrowed), else under the axis label (shortened;
/// *xlab_bottom moves up). Returns false when the panel has no legend. The
/// caller re-computes the ticks of an axis whose length changed (*narrowed,
/// *shortened).
bool rc_plot_place_legend(cairo_t *cr, const rc_panel *p, frame *fr, double y, double h, double *lx, double *ly,
                          double *xlab_bottom, bool *narrowed, bool *shortened);
/// The next band of b: the first run of flagged points from index `from`,
/// its ends in *lo, *hi (x units); returns the index after the run, -1 when
/// there is none.
int rc_plot_next_band(const flag_bands *b, int from, double *lo, double *hi);
/// The fill of shaded bands (and of their legend swatch).
static inline void rc_plot_band_color(cairo_t *cr) { cairo_set_source_rgba(cr, 0.90, 0.62, 0.0, 0.22); }
/// Legend box with one line sample and label per labelled series.
void rc_plot_draw_legend(cairo_t *cr, const rc_panel *p, double lx, double ly);
/// Height of the legend box (0 without a legend).
double rc_plot_legend_height(cairo_t *cr, const rc_panel *p);
/// One panel in the rectangle (x, y, w, h).
void rc_plot_draw_panel(cairo_t *cr, const rc_panel *p, double x, double y, double w, double h);

#endif
