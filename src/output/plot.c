/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The plotting module: every figure of the report goes through here (one
 * private API, plot.h). This file holds the figure data, its CSV and the
 * files; ticks, contours, legends and panels are in plot_*.c beside it. */
#include "plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cairo.h>
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <pango/pangocairo.h>

#include "numfmt.h"
#include "output.h"
#include "plot_internal.h"
#include "png_out.h"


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

static void free_bands(flag_bands *b)
{
    if (!b) return;
    free(b->label); free(b->csv); free(b->x); free(b->v); free(b);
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
        free_bands(p->fb);
    }
    free(f);
}

const char *rc_figure_name(const rc_figure *f) { return f->name; }
double rc_figure_height(const rc_figure *f) { return f->h; }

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

/* A copy of s for panel p; an allocation failure marks the panel failed. */
static char *panel_str(rc_panel *p, const char *s)
{
    char *c = dup_str(s);
    if (s && !c) p->failed = true;
    return c;
}

void rc_panel_title(rc_panel *p, const char *markup) { free(p->title); p->title = panel_str(p, markup); }

static void set_axis(rc_panel *p, axis *a, const char *markup, const char *csv_name, rc_scale s, double lo, double hi)
{
    free(a->label);
    free(a->csv);
    a->label = panel_str(p, markup);
    a->csv = panel_str(p, csv_name);
    a->scale = s;
    a->lo = lo;
    a->hi = hi;
}

void rc_panel_x_axis(rc_panel *p, const char *markup, const char *csv_name, rc_scale s, double lo, double hi)
{
    set_axis(p, &p->x, markup, csv_name, s, lo, hi);
}

void rc_panel_y_axis(rc_panel *p, const char *markup, const char *csv_name, rc_scale s, double lo, double hi)
{
    set_axis(p, &p->y, markup, csv_name, s, lo, hi);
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
    p->v[k] = (vline){ x, panel_str(p, label) };
}

void rc_panel_vector(rc_panel *p, double x0, double y0, double x1, double y1, const char *label, int color)
{
    GROW(p->vec, p->nvec);
    p->vec[p->nvec++] = (vector){ x0, y0, x1, y1, panel_str(p, label), color };
}

void rc_panel_point(rc_panel *p, double x, double y, const char *label)
{
    GROW(p->mk, p->nmk);
    p->mk[p->nmk++] = (mark){ x, y, panel_str(p, label) };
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
    c->csv_name = panel_str(p, z_csv_name);
    if (p->ct) { free(p->ct->x); free(p->ct->y); free(p->ct->z); free(p->ct->csv_name); free(p->ct); }
    p->ct = c;
}

void rc_panel_flag_bands(rc_panel *p, const char *label, const char *csv_name, int n, const double *x, const double *v,
                         double threshold)
{
    flag_bands *b = calloc(1, sizeof *b);
    if (!b) { p->failed = true; return; }
    b->label = dup_str(label);
    b->csv = dup_str(csv_name);
    b->n = n;
    b->threshold = threshold;
    b->x = malloc((size_t)n * sizeof *b->x);
    b->v = malloc((size_t)n * sizeof *b->v);
    if (!b->x || !b->v || (label && !b->label) || (csv_name && !b->csv)) { free_bands(b); p->failed = true; return; }
    memcpy(b->x, x, (size_t)n * sizeof *x);
    memcpy(b->v, v, (size_t)n * sizeof *v);
    free_bands(p->fb);
    p->fb = b;
}

static bool flagged(const flag_bands *b, int i) { return b->v[i] < b->threshold; }

int rc_plot_next_band(const flag_bands *b, int from, double *lo, double *hi)
{
    int i = from;
    while (i < b->n && !flagged(b, i)) i++;
    if (i >= b->n) return -1;
    int k = i;
    while (k + 1 < b->n && flagged(b, k + 1)) k++;
    *lo = i > 0 ? 0.5 * (b->x[i - 1] + b->x[i]) : b->x[i];
    *hi = k + 1 < b->n ? 0.5 * (b->x[k] + b->x[k + 1]) : b->x[k];
    return k + 1;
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

/* One CSV line "i,prefix name,x,y,x_name,y_name" as fprintf's "%d,%s,%.10g,%.10g,%s,%s\n"
 * writes it (y NAN: empty); the names are plain() texts (under 160 bytes). */
static void csv_point(FILE *o, int i, const char *name, const char *prefix, double x, double y, const char *xs,
                      const char *ys)
{
    char b[800];
    size_t k = (size_t)snprintf(b, 16, "%d,", i); /* panel numbers: a few digits */
    size_t lp = strlen(prefix), ls = strlen(name), lx = strlen(xs), ly = strlen(ys);
    if (lp + ls + lx + ly + 100 > sizeof b) {
        if (isnan(y)) fprintf(o, "%d,%s%s,%.10g,,%s,%s\n", i, prefix, name, x, xs, ys);
        else fprintf(o, "%d,%s%s,%.10g,%.10g,%s,%s\n", i, prefix, name, x, y, xs, ys);
        return;
    }
    memcpy(b + k, prefix, lp); k += lp;
    memcpy(b + k, name, ls); k += ls;
    b[k++] = ',';
    k += (size_t)rc_fmt_g(b + k, 40, 10, x);
    b[k++] = ',';
    if (!isnan(y)) k += (size_t)rc_fmt_g(b + k, 40, 10, y);
    b[k++] = ',';
    memcpy(b + k, xs, lx); k += lx;
    b[k++] = ',';
    memcpy(b + k, ys, ly); k += ly;
    b[k++] = '\n';
    fwrite(b, 1, k, o);
}

/* The values behind a panel's shaded bands, then each band's ends. */
static void bands_csv(FILE *o, int i, const flag_bands *b, const char *xs)
{
    char vs[160];
    plain(b->csv, vs, sizeof vs);
    for (int j = 0; j < b->n; j++) fprintf(o, "%d,%s,%.10g,%.10g,%s,%s\n", i, vs, b->x[j], b->v[j], xs, vs);
    double lo, hi;
    for (int j = rc_plot_next_band(b, 0, &lo, &hi); j >= 0; j = rc_plot_next_band(b, j, &lo, &hi))
        fprintf(o, "%d,%s below %.10g,%.10g,%.10g,%s,band end %s\n", i, vs, b->threshold, lo, hi, xs, xs);
}

/* A contour panel's grid, then its values by index ("%d,value %s,%d,%.10g,index,%s"). */
static void contour_csv(FILE *o, int i, const contour *c, const char *xs, const char *ys)
{
    char zs[160];
    plain(c->csv_name, zs, sizeof zs);
    for (int jy = 0; jy < c->ny; jy++)
        for (int jx = 0; jx < c->nx; jx++)
            if (isnan(c->x[jx]) || isnan(c->y[jy]))
                fprintf(o, "%d,grid %s,%.10g,%.10g,%s,%s\n", i, zs, c->x[jx], c->y[jy], xs, ys);
            else csv_point(o, i, zs, "grid ", c->x[jx], c->y[jy], xs, ys);
    for (int jy = 0; jy < c->ny; jy++)
        for (int jx = 0; jx < c->nx; jx++) {
            /* a grid point without a value (a failed design of a sweep) is an empty cell, never NaN;
             * the index as %.10g: the digits of %d below 10^10 */
            double zv = c->z[jy * c->nx + jx];
            csv_point(o, i, zs, "value ", jy * c->nx + jx, isfinite(zv) ? zv : NAN, "index", zs);
        }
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
            for (int j = 0; j < p->s[k].n; j++) {
                double y = p->s[k].y[j];
                if (isnan(y)) fprintf(o, "%d,%s,%.10g,%.10g,%s,%s\n", i, sn[0] ? sn : "series", p->s[k].x[j], y, xs, ys);
                else csv_point(o, i, sn[0] ? sn : "series", "", p->s[k].x[j], y, xs, ys);
            }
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
        if (p->fb) bands_csv(o, i, p->fb, xs);
        if (p->ct) contour_csv(o, i, p->ct, xs, ys);
    }
}

static cairo_status_t write_stream(void *closure, const unsigned char *data, unsigned int len)
{
    return fwrite(data, 1, len, closure) == len ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

/* One file of a figure being written: the open file and its surface. */
typedef struct {
    rc_figure *f;
    rc_outfile o;
    cairo_surface_t *s;
    double dpi;          /* PNG: pixels per inch; 0: a vector surface */
} render_job;

struct rc_figure_svg {
    render_job j;
};

/* Open DIR/<name>.<ext> and make its surface: 0, or -1 with nothing left open. */
static int render_begin(render_job *j, rc_figure *f, const char *dir, const char *ext, double dpi)
{
    char name[160];
    snprintf(name, sizeof name, "%s.%s", f->name, ext);
    if (rc_out_open(&j->o, dir, name)) return -1;
    j->f = f;
    j->dpi = !strcmp(ext, "png") ? dpi : 0;
    if (j->dpi > 0) {
        double k = dpi / 72;
        j->s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)ceil(f->w * k), (int)ceil(f->h * k));
    } else if (!strcmp(ext, "pdf")) {
        j->s = cairo_pdf_surface_create_for_stream(write_stream, j->o.f, f->w, f->h);
        cairo_pdf_surface_set_metadata(j->s, CAIRO_PDF_METADATA_CREATE_DATE, f->date);
        cairo_pdf_surface_set_metadata(j->s, CAIRO_PDF_METADATA_MOD_DATE, f->date);
        cairo_pdf_surface_set_metadata(j->s, CAIRO_PDF_METADATA_CREATOR, "ridecomfort");
    } else {
        j->s = cairo_svg_surface_create_for_stream(write_stream, j->o.f, f->w, f->h);
    }
    return 0;
}

/* Draw the figure on j's surface, finish it and commit the file. 0 or -1. */
static int render_end(render_job *j)
{
    bool png = j->dpi > 0;
    cairo_t *cr = cairo_create(j->s);
    rc_text_setup(cr, png);
    if (png) cairo_scale(cr, j->dpi / 72, j->dpi / 72);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    rc_figure_draw(j->f, cr, 0, 0, j->f->w, j->f->h);
    cairo_status_t st = cairo_status(cr);
    cairo_destroy(cr);
    cairo_surface_flush(j->s);
    if (png && st == CAIRO_STATUS_SUCCESS) st = rc_png_write(j->s, j->o.f);
    cairo_surface_finish(j->s);
    if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(j->s);
    cairo_surface_destroy(j->s);
    if (st == CAIRO_STATUS_NO_MEMORY || rc_text_nomem) { rc_text_nomem = false; rc_out_abort(&j->o); return rc_out_nomem(); }
    if (st != CAIRO_STATUS_SUCCESS) { rc_out_abort(&j->o); return -1; }
    return rc_out_commit(&j->o);
}

static int render(rc_figure *f, const char *dir, const char *ext, double dpi)
{
    render_job j;
    return render_begin(&j, f, dir, ext, dpi) ? -1 : render_end(&j);
}

/* Cairo numbers every surface it makes from one process-wide count, and an
 * SVG's group carries its surface's number. A one-page SVG of ours takes
 * three numbers when its surface is made (the SVG surface, its paginated
 * wrapper, the page's recording) and two when finished (the page's analysis
 * surface, the next page's recording); drawing takes none (the plotting
 * code makes no surface or group, and nothing it draws needs a fallback
 * image). The two taken here on empty surfaces leave the count where
 * writing the whole SVG would (Cairo 1.16: the sweeps' SVGs are byte for
 * byte those of writing them one after another). */
static bool take_finish_numbers(void)
{
    bool ok = true;
    for (int i = 0; i < 2; i++) {
        cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 0, 0);
        ok = ok && cairo_surface_status(s) == CAIRO_STATUS_SUCCESS; /* an error surface takes no number */
        cairo_surface_destroy(s);
    }
    return ok;
}

rc_figure_svg *rc_figure_svg_begin(rc_figure *f, const char *dir)
{
    if (!rc_figure_ok(f)) { rc_out_nomem(); return NULL; } /* something is missing: write nothing */
    rc_figure_svg *b = malloc(sizeof *b);
    if (!b) { rc_out_nomem(); return NULL; }
    if (render_begin(&b->j, f, dir, "svg", 0) != 0) { free(b); return NULL; }
    if (!take_finish_numbers()) {
        cairo_surface_destroy(b->j.s);
        rc_out_abort(&b->j.o);
        free(b);
        rc_out_nomem();
        return NULL;
    }
    return b;
}

int rc_figure_svg_end(rc_figure_svg *b)
{
    int bad = render_end(&b->j);
    free(b);
    return bad;
}

int rc_figure_write(rc_figure *f, const char *dir, double dpi)
{
    return rc_figure_write_parts(f, dir, dpi, RC_FIGURE_SVG | RC_FIGURE_OTHERS);
}

int rc_figure_write_parts(rc_figure *f, const char *dir, double dpi, int parts)
{
    if (!rc_figure_ok(f)) return rc_out_nomem(); /* something is missing: write nothing */
    int bad = (parts & RC_FIGURE_PDF ? render(f, dir, "pdf", dpi) : 0) | (parts & RC_FIGURE_SVG ? render(f, dir, "svg", dpi) : 0);
    if (parts & RC_FIGURE_PNG) bad |= render(f, dir, "png", dpi);
    if (!(parts & RC_FIGURE_CSV)) return bad ? -1 : 0;
    char name[160];
    snprintf(name, sizeof name, "%s.csv", f->name);
    rc_outfile o;
    if (rc_out_open(&o, dir, name)) return -1;
    rc_figure_csv(f, o.f);
    bad |= rc_out_commit(&o);
    return bad ? -1 : 0;
}
