/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The plotting module: every figure of the report goes through here. */
#include "plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cairo.h>
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <pango/pangocairo.h>

#include "output.h"
#include "text.h"

#define MAX_PANELS 8
#define FONT_SIZE 8.5
#define TICK_LEN 4.0

/* ---- palette and ticks ---- */

void rc_palette(int index, double rgb[3])
{
    /* Okabe & Ito (2008): black, orange, sky blue, bluish green, vermillion,
     * blue, reddish purple, yellow (yellow last: weak on white) */
    static const unsigned char c[8][3] = {
        { 0, 0, 0 }, { 230, 159, 0 }, { 86, 180, 233 }, { 0, 158, 115 },
        { 213, 94, 0 }, { 0, 114, 178 }, { 204, 121, 167 }, { 240, 228, 66 },
    };
    int i = ((index % 8) + 8) % 8;
    for (int k = 0; k < 3; k++) rgb[k] = c[i][k] / 255.0;
}

static double nice_step(double raw)
{
    double mag = pow(10, floor(log10(raw))), norm = raw / mag;
    double s = norm < 1.5 ? 1 : norm < 3 ? 2 : norm < 7 ? 5 : 10;
    return s * mag;
}

/* "−1.5", "0", "20": decimals from the step, Unicode minus. */
static void format_number(double v, double step, char *out, size_t n)
{
    int dec = step >= 1 ? 0 : (int)ceil(-log10(step) - 1e-9);
    if (dec > 6) dec = 6;
    if (fabs(v) < step * 1e-9) v = 0;
    char buf[40];
    snprintf(buf, sizeof buf, "%.*f", dec, fabs(v));
    snprintf(out, n, "%s%s", v < 0 ? "\u2212" : "", buf);
}

void rc_ticks_linear(double lo, double hi, int target, bool expand, rc_ticks *t)
{
    memset(t, 0, sizeof *t);
    if (!(hi > lo)) { hi = lo + 1; lo -= 1; }
    double step = nice_step((hi - lo) / (target > 0 ? target : 5));
    if (expand) {
        lo = floor(lo / step + 1e-9) * step;
        hi = ceil(hi / step - 1e-9) * step;
    }
    t->lo = lo;
    t->hi = hi;
    double m1 = step / (nice_step(step) == step && fmod(step / pow(10, floor(log10(step))), 2) == 0 ? 4 : 5);
    double first = ceil(lo / step - 1e-9) * step;
    for (double v = first; v <= hi + step * 1e-9 && t->n_major < 64; v += step) {
        t->major[t->n_major] = fabs(v) < step * 1e-9 ? 0 : v;
        format_number(v, step, t->label[t->n_major], sizeof t->label[0]);
        t->n_major++;
    }
    double mf = ceil(lo / m1 - 1e-9) * m1;
    for (double v = mf; v <= hi + m1 * 1e-9 && t->n_minor < 256; v += m1) {
        double r = v / step;
        if (fabs(r - round(r)) > 1e-6) t->minor[t->n_minor++] = v;
    }
}

void rc_ticks_log(double lo, double hi, bool expand, rc_ticks *t)
{
    memset(t, 0, sizeof *t);
    if (!(lo > 0)) lo = 1e-12;
    if (!(hi > lo)) hi = lo * 10;
    int d0 = (int)floor(log10(lo) + 1e-9), d1 = (int)ceil(log10(hi) - 1e-9);
    if (expand) { lo = pow(10, d0); hi = pow(10, d1); }
    t->lo = lo;
    t->hi = hi;
    int span = d1 - d0, every = span > 8 ? 2 : 1;
    bool plain_numbers = d0 >= -2 && d1 <= 3;
    for (int d = d0; d <= d1 && t->n_major < 64; d++) {
        double v = pow(10, d);
        if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9) && (d % every) == 0) {
            t->major[t->n_major] = v;
            if (plain_numbers) format_number(v, v < 1 ? v : 1, t->label[t->n_major], sizeof t->label[0]);
            else snprintf(t->label[t->n_major], sizeof t->label[0], "10<sup>%s%d</sup>", d < 0 ? "\u2212" : "", abs(d));
            t->n_major++;
        }
        for (int k = 2; k <= 9 && span <= 8; k++) {
            double m = k * v;
            if (m >= lo && m <= hi && t->n_minor < 256) t->minor[t->n_minor++] = m;
        }
    }
}

void rc_ticks_pi(double lo, double hi, rc_ticks *t)
{
    memset(t, 0, sizeof *t);
    static const char *const names[] = { "\u22122\u03c0", "\u22123\u03c0/2", "\u2212\u03c0", "\u2212\u03c0/2", "0",
                                         "\u03c0/2", "\u03c0", "3\u03c0/2", "2\u03c0" };
    t->lo = lo;
    t->hi = hi;
    for (int k = -4; k <= 4; k++) {
        double v = k * M_PI / 2;
        if (v < lo - 1e-9 || v > hi + 1e-9) continue;
        t->major[t->n_major] = v;
        snprintf(t->label[t->n_major], sizeof t->label[0], "%s", names[k + 4]);
        t->n_major++;
    }
    for (int k = -16; k <= 16; k++) {
        double v = k * M_PI / 8;
        if (v > lo && v < hi && k % 4 != 0 && t->n_minor < 256) t->minor[t->n_minor++] = v;
    }
}

/* ---- marching squares ---- */

int rc_contour_segments(int nx, int ny, const double *x, const double *y, const double *z, double level,
                        rc_segment *seg, int max)
{
    int count = 0;
    for (int j = 0; j + 1 < ny; j++)
        for (int i = 0; i + 1 < nx; i++) {
            /* corners counter-clockwise from (i, j) */
            double cx[4] = { x[i], x[i + 1], x[i + 1], x[i] };
            double cy[4] = { y[j], y[j], y[j + 1], y[j + 1] };
            double cz[4] = { z[j * nx + i], z[j * nx + i + 1], z[(j + 1) * nx + i + 1], z[(j + 1) * nx + i] };
            if (!isfinite(cz[0]) || !isfinite(cz[1]) || !isfinite(cz[2]) || !isfinite(cz[3])) continue;
            int idx = 0;
            for (int k = 0; k < 4; k++) idx |= (cz[k] >= level) << k;
            if (idx == 0 || idx == 15) continue;
            /* crossing point on each edge k (corner k to k+1) */
            double px[4], py[4];
            int has[4] = { 0 };
            for (int k = 0; k < 4; k++) {
                int a = k, b = (k + 1) % 4;
                if ((cz[a] >= level) != (cz[b] >= level)) {
                    double t = (level - cz[a]) / (cz[b] - cz[a]);
                    px[k] = cx[a] + t * (cx[b] - cx[a]);
                    py[k] = cy[a] + t * (cy[b] - cy[a]);
                    has[k] = 1;
                }
            }
            int e[4], ne = 0;
            for (int k = 0; k < 4; k++)
                if (has[k]) e[ne++] = k;
            if (ne == 2) {
                if (count < max) seg[count] = (rc_segment){ px[e[0]], py[e[0]], px[e[1]], py[e[1]] };
                count++;
            } else if (ne == 4) {
                /* saddle: the mean decides which corners are connected */
                double mean = 0.25 * (cz[0] + cz[1] + cz[2] + cz[3]);
                bool c0_high = cz[0] >= level, mid_high = mean >= level;
                int p1a, p1b, p2a, p2b;
                if (c0_high == mid_high) { p1a = 0; p1b = 1; p2a = 2; p2b = 3; } /* corner 0 joins the centre: cut 1 and 3 */
                else { p1a = 3; p1b = 0; p2a = 1; p2b = 2; }
                if (count < max) seg[count] = (rc_segment){ px[p1a], py[p1a], px[p1b], py[p1b] };
                count++;
                if (count < max) seg[count] = (rc_segment){ px[p2a], py[p2a], px[p2b], py[p2b] };
                count++;
            }
        }
    return count;
}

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
    bool failed;         /* an allocation failed: something is missing */
};

struct rc_figure {
    char name[96];
    char date[32];       /* PDF creation date, ISO 8601 */
    double w, h;
    int rows, cols;
    rc_panel panel[MAX_PANELS];
};

/* strdup that passes NULL through */
static char *dup_str(const char *s) { return s ? strdup(s) : NULL; }

rc_figure *rc_figure_create(const char *name, double width_pt, double height_pt, int rows, int cols)
{
    if (rows < 1 || cols < 1 || rows * cols > MAX_PANELS) return NULL;
    rc_figure *f = calloc(1, sizeof *f);
    if (!f) return NULL;
    snprintf(f->name, sizeof f->name, "%s", name);
    snprintf(f->date, sizeof f->date, "1970-01-01T00:00:00Z");
    f->w = width_pt;
    f->h = height_pt;
    f->rows = rows;
    f->cols = cols;
    for (int i = 0; i < rows * cols; i++) {
        rc_panel *p = &f->panel[i];
        p->x.lo = p->x.hi = p->y.lo = p->y.hi = NAN;
    }
    return f;
}

void rc_figure_destroy(rc_figure *f)
{
    if (!f) return;
    for (int i = 0; i < f->rows * f->cols; i++) {
        rc_panel *p = &f->panel[i];
        free(p->title); free(p->x.label); free(p->y.label); free(p->x.csv); free(p->y.csv);
        for (int k = 0; k < p->ns; k++) { free(p->s[k].label); free(p->s[k].x); free(p->s[k].y); }
        for (int k = 0; k < p->nv; k++) free(p->v[k].label);
        for (int k = 0; k < p->nvec; k++) free(p->vec[k].label);
        for (int k = 0; k < p->nmk; k++) free(p->mk[k].label);
        free(p->s); free(p->v); free(p->vec); free(p->mk);
        if (p->ct) { free(p->ct->x); free(p->ct->y); free(p->ct->z); free(p->ct->csv_name); free(p->ct); }
    }
    free(f);
}

const char *rc_figure_name(const rc_figure *f) { return f->name; }

bool rc_figure_ok(const rc_figure *f)
{
    for (int i = 0; i < f->rows * f->cols; i++)
        if (f->panel[i].failed) return false;
    return true;
}

void rc_figure_set_date(rc_figure *f, const char *iso8601) { snprintf(f->date, sizeof f->date, "%s", iso8601); }

rc_panel *rc_figure_panel(rc_figure *f, int row, int col)
{
    if (row < 0 || row >= f->rows || col < 0 || col >= f->cols) return NULL;
    return &f->panel[row * f->cols + col];
}

void rc_panel_legend(rc_panel *p, bool show) { p->no_legend = !show; }

void rc_panel_title(rc_panel *p, const char *markup) { free(p->title); p->title = dup_str(markup); }

static void set_axis(axis *a, const char *markup, const char *csv_name, rc_scale s, double lo, double hi)
{
    free(a->label);
    free(a->csv);
    a->label = dup_str(markup);
    a->csv = dup_str(csv_name);
    a->scale = s;
    a->lo = lo;
    a->hi = hi;
}

void rc_panel_x_axis(rc_panel *p, const char *markup, const char *csv_name, rc_scale s, double lo, double hi)
{
    set_axis(&p->x, markup, csv_name, s, lo, hi);
}

void rc_panel_y_axis(rc_panel *p, const char *markup, const char *csv_name, rc_scale s, double lo, double hi)
{
    set_axis(&p->y, markup, csv_name, s, lo, hi);
}

void rc_panel_y_pi(rc_panel *p) { p->ypi = true; p->y.lo = -M_PI; p->y.hi = M_PI; }
void rc_panel_polar(rc_panel *p) { p->polar = true; }

#define GROW(arr, n) do { void *g_ = realloc((arr), (size_t)((n) + 1) * sizeof *(arr)); \
        if (!g_) { p->failed = true; return; } (arr) = g_; } while (0)

void rc_panel_series(rc_panel *p, const char *label, int n, const double *x, const double *y, int color,
                     rc_line_style style)
{
    GROW(p->s, p->ns);
    series *s = &p->s[p->ns];
    s->label = dup_str(label);
    s->n = n;
    s->x = malloc((size_t)n * sizeof *s->x);
    s->y = malloc((size_t)n * sizeof *s->y);
    if (!s->x || !s->y || (label && !s->label)) { free(s->x); free(s->y); free(s->label); p->failed = true; return; }
    memcpy(s->x, x, (size_t)n * sizeof *x);
    memcpy(s->y, y, (size_t)n * sizeof *y);
    s->color = color >= 0 ? color : p->next_color++;
    s->style = style;
    p->ns++;
}

void rc_panel_vline(rc_panel *p, double x, const char *label)
{
    GROW(p->v, p->nv);
    int k = p->nv++;
    while (k > 0 && p->v[k - 1].x > x) { p->v[k] = p->v[k - 1]; k--; } /* kept sorted by x */
    p->v[k] = (vline){ x, dup_str(label) };
}

void rc_panel_vector(rc_panel *p, double x0, double y0, double x1, double y1, const char *label, int color)
{
    GROW(p->vec, p->nvec);
    p->vec[p->nvec++] = (vector){ x0, y0, x1, y1, dup_str(label), color };
}

void rc_panel_point(rc_panel *p, double x, double y, const char *label)
{
    GROW(p->mk, p->nmk);
    p->mk[p->nmk++] = (mark){ x, y, dup_str(label) };
}

void rc_panel_contour(rc_panel *p, int nx, int ny, const double *x, const double *y, const double *z,
                      int n_levels, const double *levels, const char *z_csv_name)
{
    contour *c = calloc(1, sizeof *c);
    if (!c) { p->failed = true; return; }
    c->nx = nx;
    c->ny = ny;
    c->x = malloc((size_t)nx * sizeof *c->x);
    c->y = malloc((size_t)ny * sizeof *c->y);
    c->z = malloc((size_t)nx * ny * sizeof *c->z);
    if (!c->x || !c->y || !c->z) { free(c->x); free(c->y); free(c->z); free(c); p->failed = true; return; }
    memcpy(c->x, x, (size_t)nx * sizeof *x);
    memcpy(c->y, y, (size_t)ny * sizeof *y);
    memcpy(c->z, z, (size_t)nx * ny * sizeof *z);
    c->nlev = n_levels > 32 ? 32 : n_levels;
    memcpy(c->levels, levels, (size_t)c->nlev * sizeof *levels);
    c->csv_name = dup_str(z_csv_name);
    if (p->ct) { free(p->ct->x); free(p->ct->y); free(p->ct->z); free(p->ct->csv_name); free(p->ct); }
    p->ct = c;
}

/* ---- drawing ---- */

typedef struct {
    double x, y, w, h;   /* plot area in points */
    rc_ticks tx, ty;
    bool xlog, ylog;
} frame;

static double map_x(const frame *fr, double v)
{
    double a = fr->tx.lo, b = fr->tx.hi;
    if (fr->xlog) { v = log10(v); a = log10(a); b = log10(b); }
    return fr->x + (v - a) / (b - a) * fr->w;
}

static double map_y(const frame *fr, double v)
{
    double a = fr->ty.lo, b = fr->ty.hi;
    if (fr->ylog) { v = log10(v); a = log10(a); b = log10(b); }
    return fr->y + fr->h - (v - a) / (b - a) * fr->h;
}

static void set_color(cairo_t *cr, int idx)
{
    double c[3];
    rc_palette(idx, c);
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
}

static void set_dash(cairo_t *cr, rc_line_style st)
{
    static const double dashed[] = { 5, 3 }, dotted[] = { 1, 2 }, dashdot[] = { 5, 2, 1, 2 };
    switch (st) {
    case RC_LINE_DASHED: cairo_set_dash(cr, dashed, 2, 0); break;
    case RC_LINE_DOTTED: cairo_set_dash(cr, dotted, 2, 0); break;
    case RC_LINE_DASHDOT: cairo_set_dash(cr, dashdot, 4, 0); break;
    default: cairo_set_dash(cr, NULL, 0, 0); break;
    }
}

/* Data range of a panel's series, vectors and points (finite and, on a log
 * axis, positive values only). */
static void data_range(const rc_panel *p, bool xaxis, double *lo, double *hi)
{
    *lo = INFINITY;
    *hi = -INFINITY;
    bool logax = xaxis ? p->x.scale == RC_SCALE_LOG : p->y.scale == RC_SCALE_LOG;
    for (int k = 0; k < p->ns; k++)
        for (int i = 0; i < p->s[k].n; i++) {
            double v = xaxis ? p->s[k].x[i] : p->s[k].y[i];
            if (!isfinite(v) || (logax && v <= 0)) continue;
            if (xaxis || (p->s[k].x[i] >= (isnan(p->x.lo) ? -INFINITY : p->x.lo) &&
                          p->s[k].x[i] <= (isnan(p->x.hi) ? INFINITY : p->x.hi))) {
                *lo = fmin(*lo, v);
                *hi = fmax(*hi, v);
            }
        }
    for (int k = 0; k < p->nvec; k++) {
        double a = xaxis ? p->vec[k].x0 : p->vec[k].y0, b = xaxis ? p->vec[k].x1 : p->vec[k].y1;
        *lo = fmin(*lo, fmin(a, b));
        *hi = fmax(*hi, fmax(a, b));
    }
    for (int k = 0; k < p->nmk; k++) {
        double a = xaxis ? p->mk[k].x : p->mk[k].y;
        *lo = fmin(*lo, a);
        *hi = fmax(*hi, a);
    }
    if (p->ct) {
        const double *a = xaxis ? p->ct->x : p->ct->y;
        int n = xaxis ? p->ct->nx : p->ct->ny;
        *lo = fmin(*lo, a[0]);
        *hi = fmax(*hi, a[n - 1]);
    }
    if (!(*hi >= *lo)) { *lo = logax ? 1 : 0; *hi = logax ? 10 : 1; }
}

static void text_size(cairo_t *cr, const char *markup, double size, double *w, double *h)
{
    rc_text_size(cr, markup, size, false, 0, w, h);
}

static void text(cairo_t *cr, const char *markup, double size, double x, double y, double ax, double ay,
                 double angle, bool bold)
{
    rc_text_draw(cr, markup, size, x, y, ax, ay, angle, bold);
}

static void make_ticks(const rc_panel *p, bool xaxis, double len, rc_ticks *t)
{
    double lo, hi, dlo, dhi;
    data_range(p, xaxis, &dlo, &dhi);
    lo = xaxis ? p->x.lo : p->y.lo;
    hi = xaxis ? p->x.hi : p->y.hi;
    bool autolo = isnan(lo), autohi = isnan(hi);
    if (autolo) lo = dlo;
    if (autohi) hi = dhi;
    bool logax = xaxis ? p->x.scale == RC_SCALE_LOG : p->y.scale == RC_SCALE_LOG;
    if (!xaxis && p->ypi) { rc_ticks_pi(lo, hi, t); return; }
    if (logax) {
        rc_ticks_log(lo, hi, autolo || autohi, t);
        if (!autolo) t->lo = lo;
        if (!autohi) t->hi = hi;
    } else {
        if (!xaxis && autolo && lo > 0 && lo < 0.5 * hi) lo = 0; /* magnitudes start at 0 */
        int target = (int)fmax(3, fmin(10, len / 45));
        rc_ticks_linear(lo, hi, target, autolo || autohi, t);
        if (!autolo) t->lo = lo;
        if (!autohi) t->hi = hi;
    }
}

/* Legend: entries of the labelled series; rectangle chosen among the inner
 * corners as the one covering the fewest data points, else outside right. */
static int legend_entries(const rc_panel *p)
{
    if (p->no_legend) return 0;
    int n = 0;
    for (int k = 0; k < p->ns; k++) n += p->s[k].label && p->s[k].label[0];
    return n;
}

static void legend_size(cairo_t *cr, const rc_panel *p, double *w, double *h)
{
    *w = 0;
    *h = 0;
    for (int k = 0; k < p->ns; k++) {
        if (!p->s[k].label || !p->s[k].label[0]) continue;
        double tw, th;
        text_size(cr, p->s[k].label, FONT_SIZE, &tw, &th);
        *w = fmax(*w, tw);
        *h += th + 1;
    }
    *w += 28;
    *h += 6;
}

static int covered(const rc_panel *p, const frame *fr, double lx, double ly, double lw, double lh)
{
    int c = 0;
    for (int k = 0; k < p->nv; k++) {
        double px = map_x(fr, p->v[k].x);
        if (px >= lx - 10 && px <= lx + lw + 3) c++;
    }
    for (int k = 0; k < p->ns; k++)
        for (int i = 0; i < p->s[k].n; i++) {
            double x = p->s[k].x[i], y = p->s[k].y[i];
            if (!isfinite(x) || !isfinite(y) || (fr->xlog && x <= 0) || (fr->ylog && y <= 0)) continue;
            double px = map_x(fr, x), py = map_y(fr, y);
            if (px >= lx - 3 && px <= lx + lw + 3 && py >= ly - 3 && py <= ly + lh + 3) c++;
        }
    return c;
}

static void draw_legend(cairo_t *cr, const rc_panel *p, double lx, double ly)
{
    double w, h;
    legend_size(cr, p, &w, &h);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
    cairo_rectangle(cr, lx, ly, w, h);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    cairo_set_line_width(cr, 0.5);
    cairo_stroke(cr);
    double y = ly + 3;
    for (int k = 0; k < p->ns; k++) {
        if (!p->s[k].label || !p->s[k].label[0]) continue;
        double tw, th;
        text_size(cr, p->s[k].label, FONT_SIZE, &tw, &th);
        set_color(cr, p->s[k].color);
        set_dash(cr, p->s[k].style);
        cairo_set_line_width(cr, 1.4);
        cairo_move_to(cr, lx + 4, y + th / 2);
        cairo_line_to(cr, lx + 22, y + th / 2);
        cairo_stroke(cr);
        set_dash(cr, RC_LINE_SOLID);
        cairo_set_source_rgb(cr, 0, 0, 0);
        text(cr, p->s[k].label, FONT_SIZE, lx + 25, y, 0, 0, 0, false);
        y += th + 1;
    }
}

static void draw_series(cairo_t *cr, const frame *fr, const series *s)
{
    set_color(cr, s->color);
    set_dash(cr, s->style);
    cairo_set_line_width(cr, 1.2);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    bool pen = false;
    for (int i = 0; i < s->n; i++) {
        double x = s->x[i], y = s->y[i];
        if (!isfinite(x) || !isfinite(y) || (fr->xlog && x <= 0) || (fr->ylog && y <= 0)) { pen = false; continue; }
        double px = map_x(fr, x), py = map_y(fr, y);
        if (pen) cairo_line_to(cr, px, py);
        else cairo_move_to(cr, px, py);
        pen = true;
    }
    cairo_stroke(cr);
    set_dash(cr, RC_LINE_SOLID);
}

static void draw_arrow(cairo_t *cr, double x0, double y0, double x1, double y1)
{
    cairo_move_to(cr, x0, y0);
    cairo_line_to(cr, x1, y1);
    cairo_stroke(cr);
    double a = atan2(y1 - y0, x1 - x0), L = 7;
    cairo_move_to(cr, x1, y1);
    cairo_line_to(cr, x1 - L * cos(a - 0.35), y1 - L * sin(a - 0.35));
    cairo_line_to(cr, x1 - L * cos(a + 0.35), y1 - L * sin(a + 0.35));
    cairo_close_path(cr);
    cairo_fill(cr);
}

static void draw_contours(cairo_t *cr, const frame *fr, const contour *c)
{
    int max = 4 * c->nx * c->ny;
    rc_segment *seg = malloc((size_t)max * sizeof *seg);
    if (!seg) return;
    for (int l = 0; l < c->nlev; l++) {
        int n = rc_contour_segments(c->nx, c->ny, c->x, c->y, c->z, c->levels[l], seg, max);
        if (n > max) n = max;
        cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
        cairo_set_line_width(cr, 0.9);
        for (int k = 0; k < n; k++) {
            cairo_move_to(cr, map_x(fr, seg[k].x0), map_y(fr, seg[k].y0));
            cairo_line_to(cr, map_x(fr, seg[k].x1), map_y(fr, seg[k].y1));
        }
        cairo_stroke(cr);
        if (n == 0) continue;
        /* label on the segment nearest the middle of the plot, staggered
         * across levels along x so that labels do not stack */
        double gx = fr->x + fr->w * (0.3 + 0.4 * ((l % 3) / 2.0)), gy = fr->y + fr->h / 2;
        int best = 0;
        double bd = INFINITY;
        for (int k = 0; k < n; k++) {
            double d = hypot(map_x(fr, seg[k].x0) - gx, map_y(fr, seg[k].y0) - gy);
            if (d < bd) { bd = d; best = k; }
        }
        char lab[32];
        format_number(c->levels[l], fabs(c->levels[l]) >= 100 ? 1 : 0.1, lab, sizeof lab);
        double tw, th, px = map_x(fr, seg[best].x0), py = map_y(fr, seg[best].y0);
        text_size(cr, lab, FONT_SIZE - 1, &tw, &th);
        px = fmin(fmax(px, fr->x + tw / 2 + 2), fr->x + fr->w - tw / 2 - 2);
        py = fmin(fmax(py, fr->y + th / 2 + 1), fr->y + fr->h - th / 2 - 1);
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_rectangle(cr, px - tw / 2 - 1, py - th / 2, tw + 2, th);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        text(cr, lab, FONT_SIZE - 1, px, py, 0.5, 0.5, 0, false);
    }
    free(seg);
}

static void draw_panel(cairo_t *cr, const rc_panel *p, double x, double y, double w, double h)
{
    /* margins from the widest tick label and the axis labels */
    double title_h = 0, tw, th;
    if (p->title) { text_size(cr, p->title, FONT_SIZE + 1, &tw, &th); title_h = th + 4; }
    frame fr = { 0 };
    fr.xlog = p->x.scale == RC_SCALE_LOG;
    fr.ylog = p->y.scale == RC_SCALE_LOG;
    make_ticks(p, false, h, &fr.ty);
    double ytw = 0;
    for (int i = 0; i < fr.ty.n_major; i++) { text_size(cr, fr.ty.label[i], FONT_SIZE, &tw, &th); ytw = fmax(ytw, tw); }
    double ylab_w = 0;
    if (p->y.label) { text_size(cr, p->y.label, FONT_SIZE, &tw, &th); ylab_w = th + 4; }
    double xlab_h = 0;
    if (p->x.label) { text_size(cr, p->x.label, FONT_SIZE, &tw, &th); xlab_h = th + 2; }
    double left = ylab_w + ytw + TICK_LEN + 4, bottom = FONT_SIZE * 1.4 + TICK_LEN + xlab_h + 2;
    double top = title_h + 6, right = 10;
    fr.x = x + left;
    fr.y = y + top;
    fr.w = w - left - right;
    fr.h = h - top - bottom;
    make_ticks(p, true, fr.w, &fr.tx);
    /* legend: the inner corner covering no data, else outside on the right */
    double lw = 0, lh = 0, lx = 0, ly = 0, xlab_bottom = y + h - 1;
    bool has_legend = legend_entries(p) > 0;
    if (has_legend && !p->polar) {
        legend_size(cr, p, &lw, &lh);
        double cand[4][2] = { { fr.x + fr.w - lw - 4, fr.y + 4 }, { fr.x + 4, fr.y + 4 },
                              { fr.x + fr.w - lw - 4, fr.y + fr.h - lh - 4 }, { fr.x + 4, fr.y + fr.h - lh - 4 } };
        int best = -1;
        for (int c = 0; c < 4 && best < 0; c++)
            if (covered(p, &fr, cand[c][0], cand[c][1], lw, lh) == 0) best = c;
        if (best >= 0) {
            lx = cand[best][0];
            ly = cand[best][1];
        } else if (lw < 0.3 * fr.w) {
            fr.w -= lw + 6;
            make_ticks(p, true, fr.w, &fr.tx);
            lx = fr.x + fr.w + 6;
            ly = fr.y;
        } else {
            /* wide legend: under the axis label, the plot made shorter */
            fr.h -= lh + 4;
            make_ticks(p, false, fr.h, &fr.ty);
            lx = fr.x;
            ly = y + h - lh;
            xlab_bottom = y + h - lh - 3;
        }
    }
    if (p->polar) {
        /* equal aspect, symmetric about the origin */
        double r = 0, lo, hi;
        data_range(p, true, &lo, &hi);
        r = fmax(fabs(lo), fabs(hi));
        data_range(p, false, &lo, &hi);
        r = fmax(r, fmax(fabs(lo), fabs(hi)));
        rc_ticks rt;
        rc_ticks_linear(0, r, 4, true, &rt);
        r = rt.hi;
        if (has_legend) {
            legend_size(cr, p, &lw, &lh);
            fr.y += lh + 2;
            fr.h -= lh + 2;
        }
        double side = fmin(fr.w, fr.h) - 2 * FONT_SIZE;
        fr.x += (fr.w - side) / 2;
        fr.y += (fr.h - side) / 2;
        fr.w = fr.h = side;
        rc_ticks_linear(-r, r, 4, true, &fr.tx);
        rc_ticks_linear(-r, r, 4, true, &fr.ty);
        fr.tx.lo = fr.ty.lo = -r;
        fr.tx.hi = fr.ty.hi = r;
        double cx = map_x(&fr, 0), cy = map_y(&fr, 0), scale = fr.w / (2 * r);
        cairo_set_source_rgb(cr, 0.8, 0.8, 0.8);
        cairo_set_line_width(cr, 0.5);
        for (int i = 0; i < rt.n_major; i++) {
            if (rt.major[i] <= 0) continue;
            cairo_new_sub_path(cr);
            cairo_arc(cr, cx, cy, rt.major[i] * scale, 0, 2 * M_PI);
        }
        for (int a = 0; a < 8; a++) {
            cairo_move_to(cr, cx, cy);
            cairo_line_to(cr, cx + r * scale * cos(a * M_PI / 4), cy - r * scale * sin(a * M_PI / 4));
        }
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
        for (int i = 0; i < rt.n_major; i++)
            if (rt.major[i] > 0) text(cr, rt.label[i], FONT_SIZE - 1, cx + rt.major[i] * scale * 0.9239 + 1,
                                      cy - rt.major[i] * scale * 0.3827, 0, 1, 0, false);
        for (int a = 0; a < 8; a++) {
            char lab[16];
            snprintf(lab, sizeof lab, "%d\u00b0", a * 45);
            double ax = cos(a * M_PI / 4), ay = sin(a * M_PI / 4);
            text(cr, lab, FONT_SIZE - 1, cx + (r * scale + 3) * ax, cy - (r * scale + 3) * ay,
                 0.5 - 0.5 * ax, 0.5 + 0.5 * ay, 0, false);
        }
    } else {
        /* grid, frame and ticks */
        cairo_set_line_width(cr, 0.4);
        cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
        for (int i = 0; i < fr.tx.n_major; i++) {
            double px = map_x(&fr, fr.tx.major[i]);
            cairo_move_to(cr, px, fr.y);
            cairo_line_to(cr, px, fr.y + fr.h);
        }
        for (int i = 0; i < fr.ty.n_major; i++) {
            double py = map_y(&fr, fr.ty.major[i]);
            cairo_move_to(cr, fr.x, py);
            cairo_line_to(cr, fr.x + fr.w, py);
        }
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_set_line_width(cr, 0.8);
        cairo_rectangle(cr, fr.x, fr.y, fr.w, fr.h);
        cairo_stroke(cr);
        cairo_set_line_width(cr, 0.6);
        for (int i = 0; i < fr.tx.n_major; i++) {
            double px = map_x(&fr, fr.tx.major[i]);
            cairo_move_to(cr, px, fr.y + fr.h);
            cairo_line_to(cr, px, fr.y + fr.h - TICK_LEN);
            text(cr, fr.tx.label[i], FONT_SIZE, px, fr.y + fr.h + 2, 0.5, 0, 0, false);
        }
        for (int i = 0; i < fr.tx.n_minor; i++) {
            double px = map_x(&fr, fr.tx.minor[i]);
            cairo_move_to(cr, px, fr.y + fr.h);
            cairo_line_to(cr, px, fr.y + fr.h - TICK_LEN / 2);
        }
        for (int i = 0; i < fr.ty.n_major; i++) {
            double py = map_y(&fr, fr.ty.major[i]);
            cairo_move_to(cr, fr.x, py);
            cairo_line_to(cr, fr.x + TICK_LEN, py);
            text(cr, fr.ty.label[i], FONT_SIZE, fr.x - 3, py, 1, 0.5, 0, false);
        }
        for (int i = 0; i < fr.ty.n_minor; i++) {
            double py = map_y(&fr, fr.ty.minor[i]);
            cairo_move_to(cr, fr.x, py);
            cairo_line_to(cr, fr.x + TICK_LEN / 2, py);
        }
        cairo_stroke(cr);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    if (p->x.label) text(cr, p->x.label, FONT_SIZE, fr.x + fr.w / 2, xlab_bottom, 0.5, 1, 0, false);
    if (p->y.label) text(cr, p->y.label, FONT_SIZE, x + 1, fr.y + fr.h / 2, 0.5, 0, -M_PI / 2, false);
    if (p->title) text(cr, p->title, FONT_SIZE + 1, fr.x, y + 2, 0, 0, 0, true);

    cairo_save(cr);
    cairo_rectangle(cr, fr.x, fr.y, fr.w, fr.h);
    cairo_clip(cr);
    if (p->ct) draw_contours(cr, &fr, p->ct);
    double last_px = -INFINITY, label_y = fr.y + 3;
    for (int k = 0; k < p->nv; k++) {
        double px = map_x(&fr, p->v[k].x);
        double lwid = 0, lht = 0;
        if (p->v[k].label) text_size(cr, p->v[k].label, FONT_SIZE - 1.5, &lwid, &lht);
        /* labels closer than their height start below the previous one */
        label_y = px - last_px < lht + 1 ? label_y + 0 : fr.y + 3;
        last_px = px;
        static const double dash[] = { 3, 2 };
        cairo_set_dash(cr, dash, 2, 0);
        cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
        cairo_set_line_width(cr, 0.7);
        cairo_move_to(cr, px, fr.y);
        cairo_line_to(cr, px, fr.y + fr.h);
        cairo_stroke(cr);
        cairo_set_dash(cr, NULL, 0, 0);
        if (p->v[k].label) {
            text(cr, p->v[k].label, FONT_SIZE - 1.5, px - 1, label_y, 0, 1, M_PI / 2, false);
            label_y += lwid + 3;
        }
    }
    for (int k = 0; k < p->ns; k++) draw_series(cr, &fr, &p->s[k]);
    for (int k = 0; k < p->nvec; k++) {
        const vector *v = &p->vec[k];
        set_color(cr, v->color);
        cairo_set_line_width(cr, 1.6);
        double x1 = map_x(&fr, v->x1), y1 = map_y(&fr, v->y1);
        draw_arrow(cr, map_x(&fr, v->x0), map_y(&fr, v->y0), x1, y1);
        if (v->label) {
            /* at 60 % of the arrow, pushed off it to its left */
            double x0 = map_x(&fr, v->x0), y0 = map_y(&fr, v->y0);
            double dx = x1 - x0, dy = y1 - y0, L = hypot(dx, dy) + 1e-300;
            double mx = x0 + 0.6 * dx + 7 * dy / L, my = y0 + 0.6 * dy - 7 * dx / L;
            cairo_set_source_rgb(cr, 0, 0, 0);
            text(cr, v->label, FONT_SIZE, mx, my, dy / L >= 0 ? 0 : 1, -dx / L >= 0 ? 0 : 1, 0, false);
        }
    }
    cairo_restore(cr);
    for (int k = 0; k < p->nmk; k++) {
        /* marked points: the label on the side with more room, not clipped */
        double px = map_x(&fr, p->mk[k].x), py = map_y(&fr, p->mk[k].y);
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_new_path(cr);
        cairo_arc(cr, px, py, 3.5, 0, 2 * M_PI);
        cairo_fill(cr);
        if (p->mk[k].label) {
            double mw, mh;
            text_size(cr, p->mk[k].label, FONT_SIZE, &mw, &mh);
            double room_r = fr.x + fr.w - px, room_l = px - fr.x;
            double tx = room_r >= mw + 8 || room_r >= room_l ? px + 6 : px - 6 - mw;
            cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
            cairo_rectangle(cr, tx - 1, py - mh - 3, mw + 2, mh);
            cairo_fill(cr);
            cairo_set_source_rgb(cr, 0, 0, 0);
            text(cr, p->mk[k].label, FONT_SIZE, tx, py - 3, 0, 1, 0, false);
        }
    }

    if (has_legend && p->polar) {
        lx = x + 2;
        ly = y + title_h + 2;
    }
    if (has_legend) draw_legend(cr, p, lx, ly);
}

void rc_figure_draw(rc_figure *f, cairo_t *cr, double x, double y, double w, double h)
{
    cairo_save(cr);
    double pw = w / f->cols, ph = h / f->rows;
    for (int r = 0; r < f->rows; r++)
        for (int c = 0; c < f->cols; c++)
            draw_panel(cr, &f->panel[r * f->cols + c], x + c * pw, y + r * ph, pw, ph);
    cairo_restore(cr);
}

/* Markup to plain text for CSV headers. */
static void plain(const char *m, char *out, size_t n)
{
    size_t k = 0;
    bool tag = false;
    for (const char *p = m ? m : ""; *p && k + 1 < n; p++) {
        if (*p == '<') tag = true;
        else if (*p == '>') tag = false;
        else if (!tag && *p != ',' && *p != '"') out[k++] = *p;
    }
    out[k] = 0;
}

void rc_figure_csv(const rc_figure *f, FILE *o)
{
    fputs("panel,series,x,y,x_name,y_name\n", o);
    for (int i = 0; i < f->rows * f->cols; i++) {
        const rc_panel *p = &f->panel[i];
        char xs[160], ys[160], sn[160];
        plain(p->x.csv ? p->x.csv : p->x.label, xs, sizeof xs);
        plain(p->y.csv ? p->y.csv : p->y.label, ys, sizeof ys);
        for (int k = 0; k < p->ns; k++) {
            plain(p->s[k].label, sn, sizeof sn);
            for (int j = 0; j < p->s[k].n; j++)
                fprintf(o, "%d,%s,%.10g,%.10g,%s,%s\n", i, sn[0] ? sn : "series", p->s[k].x[j], p->s[k].y[j], xs, ys);
        }
        for (int k = 0; k < p->nvec; k++) {
            plain(p->vec[k].label, sn, sizeof sn);
            fprintf(o, "%d,vector %s,%.10g,%.10g,%s,%s\n", i, sn, p->vec[k].x0, p->vec[k].y0, xs, ys);
            fprintf(o, "%d,vector %s,%.10g,%.10g,%s,%s\n", i, sn, p->vec[k].x1, p->vec[k].y1, xs, ys);
        }
        for (int k = 0; k < p->nv; k++) {
            plain(p->v[k].label, sn, sizeof sn);
            fprintf(o, "%d,marker %s,%.10g,,%s,\n", i, sn, p->v[k].x, xs);
        }
        for (int k = 0; k < p->nmk; k++) {
            plain(p->mk[k].label, sn, sizeof sn);
            fprintf(o, "%d,point %s,%.10g,%.10g,%s,%s\n", i, sn, p->mk[k].x, p->mk[k].y, xs, ys);
        }
        if (p->ct) {
            char zs[160];
            plain(p->ct->csv_name, zs, sizeof zs);
            for (int jy = 0; jy < p->ct->ny; jy++)
                for (int jx = 0; jx < p->ct->nx; jx++)
                    fprintf(o, "%d,grid %s,%.10g,%.10g,%s,%s\n", i, zs, p->ct->x[jx], p->ct->y[jy], xs, ys);
            for (int jy = 0; jy < p->ct->ny; jy++)
                for (int jx = 0; jx < p->ct->nx; jx++)
                {
                    /* a grid point without a value (a failed design of a sweep) is an empty cell, never NaN */
                    double zv = p->ct->z[jy * p->ct->nx + jx];
                    if (isfinite(zv)) fprintf(o, "%d,value %s,%d,%.10g,index,%s\n", i, zs, jy * p->ct->nx + jx, zv, zs);
                    else fprintf(o, "%d,value %s,%d,,index,%s\n", i, zs, jy * p->ct->nx + jx, zs);
                }
        }
    }
}

static cairo_status_t write_stream(void *closure, const unsigned char *data, unsigned int len)
{
    return fwrite(data, 1, len, closure) == len ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

static int render(rc_figure *f, const char *dir, const char *ext, double dpi)
{
    char name[160];
    snprintf(name, sizeof name, "%s.%s", f->name, ext);
    rc_outfile o;
    if (rc_out_open(&o, dir, name)) return -1;
    cairo_surface_t *s;
    bool png = !strcmp(ext, "png");
    if (png) {
        double k = dpi / 72;
        s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)ceil(f->w * k), (int)ceil(f->h * k));
    } else if (!strcmp(ext, "pdf")) {
        s = cairo_pdf_surface_create_for_stream(write_stream, o.f, f->w, f->h);
        cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATE_DATE, f->date);
        cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_MOD_DATE, f->date);
        cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, "ridecomfort");
    } else {
        s = cairo_svg_surface_create_for_stream(write_stream, o.f, f->w, f->h);
    }
    cairo_t *cr = cairo_create(s);
    rc_text_setup(cr, png);
    if (png) cairo_scale(cr, dpi / 72, dpi / 72);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    rc_figure_draw(f, cr, 0, 0, f->w, f->h);
    cairo_status_t st = cairo_status(cr);
    cairo_destroy(cr);
    cairo_surface_flush(s);
    if (png && st == CAIRO_STATUS_SUCCESS) st = cairo_surface_write_to_png_stream(s, write_stream, o.f);
    cairo_surface_finish(s);
    if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(s);
    cairo_surface_destroy(s);
    if (st != CAIRO_STATUS_SUCCESS) { rc_out_abort(&o); return -1; }
    return rc_out_commit(&o);
}

int rc_figure_write(rc_figure *f, const char *dir, double dpi)
{
    int bad = render(f, dir, "pdf", dpi) | render(f, dir, "svg", dpi) | render(f, dir, "png", dpi);
    char name[160];
    snprintf(name, sizeof name, "%s.csv", f->name);
    rc_outfile o;
    if (rc_out_open(&o, dir, name)) return -1;
    rc_figure_csv(f, o.f);
    bad |= rc_out_commit(&o);
    return bad ? -1 : 0;
}
