/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Panels: the plot area, axes and grids (cartesian and polar), series,
 * markers, vectors and points; the figure drawn panel by panel. */
#include "plot_internal.h"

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

/* A title runs from the plot area's left edge to the panel's right edge;
 * one that is too long there wraps. */
static double title_height(cairo_t *cr, const char *title, double avail)
{
    double tw, th;
    rc_text_size(cr, title, FONT_SIZE + 1, true, 0, &tw, &th);
    if (tw > avail) rc_text_size(cr, title, FONT_SIZE + 1, true, avail, &tw, &th);
    return th;
}

static void draw_title(cairo_t *cr, const char *title, const frame *fr, double x, double y, double w)
{
    double tw, th, avail = x + w - 2 - fr->x;
    rc_text_size(cr, title, FONT_SIZE + 1, true, 0, &tw, &th);
    if (tw <= avail) text(cr, title, FONT_SIZE + 1, fr->x, y + 2, 0, 0, 0, true);
    else rc_text_paragraph(cr, title, FONT_SIZE + 1, fr->x, y + 2, avail, true);
}

/* The plot area inside the panel's rectangle: margins from the widest tick
 * label and the axis labels; ticks of both axes. */
static void panel_frame(cairo_t *cr, const rc_panel *p, double x, double y, double w, double h, frame *fr,
                        double *title_h)
{
    double tw, th;
    *title_h = 0;
    *fr = (frame){ 0 };
    fr->xlog = p->x.scale == RC_SCALE_LOG;
    fr->ylog = p->y.scale == RC_SCALE_LOG;
    make_ticks(p, false, h, &fr->ty);
    double ytw = 0;
    for (int i = 0; i < fr->ty.n_major; i++) { text_size(cr, fr->ty.label[i], FONT_SIZE, &tw, &th); ytw = fmax(ytw, tw); }
    double ylab_w = 0;
    if (p->y.label) { text_size(cr, p->y.label, FONT_SIZE, &tw, &th); ylab_w = th + 4; }
    double xlab_h = 0;
    if (p->x.label) { text_size(cr, p->x.label, FONT_SIZE, &tw, &th); xlab_h = th + 2; }
    double left = ylab_w + ytw + TICK_LEN + 4, bottom = FONT_SIZE * 1.4 + TICK_LEN + xlab_h + 2;
    if (p->title) *title_h = title_height(cr, p->title, w - left - 2) + 4;
    double top = *title_h + 6, right = 10;
    fr->x = x + left;
    fr->y = y + top;
    fr->w = w - left - right;
    fr->h = h - top - bottom;
    make_ticks(p, true, fr->w, &fr->tx);
}

/* Polar panel: equal aspect, symmetric about the origin, circles at the
 * radius ticks and spokes every 45 degrees with their labels. */
/* Ring labels sit along the 22.5° ray: label every k-th ring, counted from
 * the outermost, so that neighbours (a ring step apart) do not overlap. */
static int ring_label_stride(cairo_t *cr, const rc_ticks *rt, double scale)
{
    double wmax = 0, tw, th;
    for (int i = 0; i < rt->n_major; i++) {
        text_size(cr, rt->label[i], FONT_SIZE - 1, &tw, &th);
        wmax = fmax(wmax, tw);
    }
    double gap = rt->n_major > 1 ? (rt->major[1] - rt->major[0]) * scale * 0.9239 : wmax + 2;
    return gap > 0 ? (int)ceil((wmax + 2) / gap) : 1;
}

static void polar_grid(cairo_t *cr, const rc_panel *p, frame *fr)
{
    double r = 0, lo, hi;
    data_range(p, true, &lo, &hi);
    r = fmax(fabs(lo), fabs(hi));
    data_range(p, false, &lo, &hi);
    r = fmax(r, fmax(fabs(lo), fabs(hi)));
    rc_ticks rt;
    rc_ticks_linear(0, r, 4, true, &rt);
    r = rt.hi;
    double lh = rc_plot_legend_height(cr, p);
    if (lh > 0) {
        fr->y += lh + 2;
        fr->h -= lh + 2;
    }
    double side = fmin(fr->w, fr->h) - 2 * FONT_SIZE;
    fr->x += (fr->w - side) / 2;
    fr->y += (fr->h - side) / 2;
    fr->w = fr->h = side;
    rc_ticks_linear(-r, r, 4, true, &fr->tx);
    rc_ticks_linear(-r, r, 4, true, &fr->ty);
    fr->tx.lo = fr->ty.lo = -r;
    fr->tx.hi = fr->ty.hi = r;
    double cx = map_x(fr, 0), cy = map_y(fr, 0), scale = fr->w / (2 * r);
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
    int every = ring_label_stride(cr, &rt, scale);
    for (int i = 0; i < rt.n_major; i++)
        if (rt.major[i] > 0 && (rt.n_major - 1 - i) % every == 0)
            text(cr, rt.label[i], FONT_SIZE - 1, cx + rt.major[i] * scale * 0.9239 + 1,
                 cy - rt.major[i] * scale * 0.3827, 0, 1, 0, false);
    for (int a = 0; a < 8; a++) {
        char lab[16];
        snprintf(lab, sizeof lab, "%d\u00b0", a * 45);
        double ax = cos(a * M_PI / 4), ay = sin(a * M_PI / 4);
        text(cr, lab, FONT_SIZE - 1, cx + (r * scale + 3) * ax, cy - (r * scale + 3) * ay,
             0.5 - 0.5 * ax, 0.5 + 0.5 * ay, 0, false);
    }
}

/* Cartesian panel: grid, frame, major and minor ticks with their labels. */
static void cartesian_grid(cairo_t *cr, const frame *fr)
{
    cairo_set_line_width(cr, 0.4);
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    for (int i = 0; i < fr->tx.n_major; i++) {
        double px = map_x(fr, fr->tx.major[i]);
        cairo_move_to(cr, px, fr->y);
        cairo_line_to(cr, px, fr->y + fr->h);
    }
    for (int i = 0; i < fr->ty.n_major; i++) {
        double py = map_y(fr, fr->ty.major[i]);
        cairo_move_to(cr, fr->x, py);
        cairo_line_to(cr, fr->x + fr->w, py);
    }
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.8);
    cairo_rectangle(cr, fr->x, fr->y, fr->w, fr->h);
    cairo_stroke(cr);
    cairo_set_line_width(cr, 0.6);
    for (int i = 0; i < fr->tx.n_major; i++) {
        double px = map_x(fr, fr->tx.major[i]);
        cairo_move_to(cr, px, fr->y + fr->h);
        cairo_line_to(cr, px, fr->y + fr->h - TICK_LEN);
        text(cr, fr->tx.label[i], FONT_SIZE, px, fr->y + fr->h + 2, 0.5, 0, 0, false);
    }
    for (int i = 0; i < fr->tx.n_minor; i++) {
        double px = map_x(fr, fr->tx.minor[i]);
        cairo_move_to(cr, px, fr->y + fr->h);
        cairo_line_to(cr, px, fr->y + fr->h - TICK_LEN / 2);
    }
    for (int i = 0; i < fr->ty.n_major; i++) {
        double py = map_y(fr, fr->ty.major[i]);
        cairo_move_to(cr, fr->x, py);
        cairo_line_to(cr, fr->x + TICK_LEN, py);
        text(cr, fr->ty.label[i], FONT_SIZE, fr->x - 3, py, 1, 0.5, 0, false);
    }
    for (int i = 0; i < fr->ty.n_minor; i++) {
        double py = map_y(fr, fr->ty.minor[i]);
        cairo_move_to(cr, fr->x, py);
        cairo_line_to(cr, fr->x + TICK_LEN / 2, py);
    }
    cairo_stroke(cr);
}

/* Vertical markers (modal frequencies), labels staggered when close. */
static void draw_markers(cairo_t *cr, const rc_panel *p, const frame *fr)
{
    double last_px = -INFINITY, label_y = fr->y + 3;
    for (int k = 0; k < p->nv; k++) {
        double px = map_x(fr, p->v[k].x);
        double lwid = 0, lht = 0;
        if (p->v[k].label) text_size(cr, p->v[k].label, FONT_SIZE - 1.5, &lwid, &lht);
        /* labels closer than their height start below the previous one */
        label_y = px - last_px < lht + 1 ? label_y + 0 : fr->y + 3;
        last_px = px;
        static const double dash[] = { 3, 2 };
        cairo_set_dash(cr, dash, 2, 0);
        cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
        cairo_set_line_width(cr, 0.7);
        cairo_move_to(cr, px, fr->y);
        cairo_line_to(cr, px, fr->y + fr->h);
        cairo_stroke(cr);
        cairo_set_dash(cr, NULL, 0, 0);
        if (p->v[k].label) {
            text(cr, p->v[k].label, FONT_SIZE - 1.5, px - 1, label_y, 0, 1, M_PI / 2, false);
            label_y += lwid + 3;
        }
    }
}

/* Shaded bands (low coherence) under everything else of the plot area. */
static void draw_bands(cairo_t *cr, const rc_panel *p, const frame *fr)
{
    if (!p->fb) return;
    double lo, hi;
    for (int j = rc_plot_next_band(p->fb, 0, &lo, &hi); j >= 0; j = rc_plot_next_band(p->fb, j, &lo, &hi)) {
        double x0 = map_x(fr, lo), x1 = map_x(fr, hi);
        if (!isfinite(x0) || !isfinite(x1)) continue;
        /* a band of one point at the end of the axis stays visible */
        if (x1 - x0 < 1) { x0 -= 0.5; x1 += 0.5; }
        cairo_rectangle(cr, x0, fr->y, x1 - x0, fr->h);
    }
    rc_plot_band_color(cr);
    cairo_fill(cr);
}

static void draw_vectors(cairo_t *cr, const rc_panel *p, const frame *fr)
{
    for (int k = 0; k < p->nvec; k++) {
        const vector *v = &p->vec[k];
        set_color(cr, v->color);
        cairo_set_line_width(cr, 1.6);
        double x1 = map_x(fr, v->x1), y1 = map_y(fr, v->y1);
        draw_arrow(cr, map_x(fr, v->x0), map_y(fr, v->y0), x1, y1);
        if (v->label) {
            /* at 60 % of the arrow, pushed off it to its left */
            double x0 = map_x(fr, v->x0), y0 = map_y(fr, v->y0);
            double dx = x1 - x0, dy = y1 - y0, L = hypot(dx, dy) + 1e-300;
            double mx = x0 + 0.6 * dx + 7 * dy / L, my = y0 + 0.6 * dy - 7 * dx / L;
            cairo_set_source_rgb(cr, 0, 0, 0);
            text(cr, v->label, FONT_SIZE, mx, my, dy / L >= 0 ? 0 : 1, -dx / L >= 0 ? 0 : 1, 0, false);
        }
    }
}

/* A marked point's label box: on the side with more room, not clipped. */
static rc_box point_label_box(cairo_t *cr, const rc_panel *p, const frame *fr, int k)
{
    double px = map_x(fr, p->mk[k].x), py = map_y(fr, p->mk[k].y), mw = 0, mh = 0;
    if (p->mk[k].label) text_size(cr, p->mk[k].label, FONT_SIZE, &mw, &mh);
    double room_r = fr->x + fr->w - px, room_l = px - fr->x;
    double tx = room_r >= mw + 8 || room_r >= room_l ? px + 6 : px - 6 - mw;
    return (rc_box){ tx - 1, py - mh - 3, mw + 2, mh };
}

static void draw_points(cairo_t *cr, const rc_panel *p, const frame *fr)
{
    for (int k = 0; k < p->nmk; k++) {
        double px = map_x(fr, p->mk[k].x), py = map_y(fr, p->mk[k].y);
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_new_path(cr);
        cairo_arc(cr, px, py, 3.5, 0, 2 * M_PI);
        cairo_fill(cr);
        if (p->mk[k].label) {
            rc_box b = point_label_box(cr, p, fr, k);
            cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
            cairo_rectangle(cr, b.x, b.y, b.w, b.h);
            cairo_fill(cr);
            cairo_set_source_rgb(cr, 0, 0, 0);
            text(cr, p->mk[k].label, FONT_SIZE, b.x + 1, py - 3, 0, 1, 0, false);
        }
    }
}

/* Contours under the marked points: their labels keep clear of each point
 * and its label. */
static void draw_contours(cairo_t *cr, const rc_panel *p, const frame *fr)
{
    rc_box avoid[16];
    int n = 0;
    for (int k = 0; k < p->nmk && n + 2 <= 16; k++) {
        double px = map_x(fr, p->mk[k].x), py = map_y(fr, p->mk[k].y);
        avoid[n++] = (rc_box){ px - 4, py - 4, 8, 8 };
        if (p->mk[k].label) avoid[n++] = point_label_box(cr, p, fr, k);
    }
    rc_plot_draw_contours(cr, fr, p->ct, avoid, n);
}

/* The plot area of p in its rectangle, the legend placed (lx, ly, the axis
 * label's bottom); with margins (left, right >= 0) the area's left edge and
 * right gap forced to them, an outside legend moved into the right gap. */
static bool panel_layout(cairo_t *cr, const rc_panel *p, double x, double y, double w, double h, const double *margins,
                         frame *fr, double *title_h, double *lx, double *ly, double *xlab_bottom)
{
    bool narrowed, shortened;
    *xlab_bottom = y + h - 1;
    panel_frame(cr, p, x, y, w, h, fr, title_h);
    bool has_legend = rc_plot_place_legend(cr, p, fr, y, h, lx, ly, xlab_bottom, &narrowed, &shortened);
    if (margins && !p->polar) {
        double was_x = fr->x, was_right = fr->x + fr->w;
        fr->x = x + margins[0];
        fr->w = w - margins[0] - margins[1];
        if (has_legend && narrowed) *lx = fr->x + fr->w + 6;
        else if (has_legend) *lx += *lx > 0.5 * (was_x + was_right) ? fr->x + fr->w - was_right : fr->x - was_x;
        narrowed = true;
    }
    if (narrowed) make_ticks(p, true, fr->w, &fr->tx);
    if (shortened) make_ticks(p, false, fr->h, &fr->ty);
    return has_legend;
}

static void draw_panel(cairo_t *cr, const rc_panel *p, double x, double y, double w, double h, const double *margins)
{
    frame fr;
    double title_h, lx = 0, ly = 0, xlab_bottom;
    bool has_legend = panel_layout(cr, p, x, y, w, h, margins, &fr, &title_h, &lx, &ly, &xlab_bottom);
    if (p->polar) polar_grid(cr, p, &fr);
    else cartesian_grid(cr, &fr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    if (p->x.label) text(cr, p->x.label, FONT_SIZE, fr.x + fr.w / 2, xlab_bottom, 0.5, 1, 0, false);
    if (p->y.label) text(cr, p->y.label, FONT_SIZE, x + 1, fr.y + fr.h / 2, 0.5, 0, -M_PI / 2, false);
    if (p->title) draw_title(cr, p->title, &fr, x, y, w);

    cairo_save(cr);
    cairo_rectangle(cr, fr.x, fr.y, fr.w, fr.h);
    cairo_clip(cr);
    draw_bands(cr, p, &fr);
    if (p->ct) draw_contours(cr, p, &fr);
    draw_markers(cr, p, &fr);
    for (int k = 0; k < p->ns; k++) draw_series(cr, &fr, &p->s[k]);
    draw_vectors(cr, p, &fr);
    cairo_restore(cr);
    draw_points(cr, p, &fr);

    if (has_legend && p->polar) {
        lx = x + 2;
        ly = y + title_h + 2;
    }
    if (has_legend) rc_plot_draw_legend(cr, p, lx, ly);
}

void rc_plot_draw_panel(cairo_t *cr, const rc_panel *p, double x, double y, double w, double h)
{
    draw_panel(cr, p, x, y, w, h, NULL);
}

void rc_figure_align_columns(rc_figure *f, bool on) { f->align_columns = on; }

/* The widest left margin and right gap of column c's panels at pw x ph. */
static void column_margins(cairo_t *cr, const rc_figure *f, int c, double pw, double ph, double m[2])
{
    m[0] = m[1] = 0;
    for (int r = 0; r < f->rows; r++) {
        frame fr;
        double title_h, lx = 0, ly = 0, xb;
        panel_layout(cr, &f->panel[r * f->cols + c], 0, 0, pw, ph, NULL, &fr, &title_h, &lx, &ly, &xb);
        m[0] = fmax(m[0], fr.x);
        m[1] = fmax(m[1], pw - fr.x - fr.w);
    }
}

void rc_figure_draw(rc_figure *f, cairo_t *cr, double x, double y, double w, double h)
{
    cairo_save(cr);
    double pw = w / f->cols, ph = h / f->rows;
    for (int c = 0; c < f->cols; c++) {
        double m[2];
        if (f->align_columns) column_margins(cr, f, c, pw, ph, m);
        for (int r = 0; r < f->rows; r++)
            draw_panel(cr, &f->panel[r * f->cols + c], x + c * pw, y + r * ph, pw, ph, f->align_columns ? m : NULL);
    }
    cairo_restore(cr);
}
