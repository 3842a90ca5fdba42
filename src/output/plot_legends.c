/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Legends: size, placement where they cover no data, drawing. */
#include "plot_internal.h"

/* Legend: entries of the labelled series; rectangle chosen among the inner
 * corners as the one covering the fewest data points, else outside right. */
/* Shaded bands have a legend entry when labelled and some point is flagged. */
static bool band_entry(const rc_panel *p)
{
    double lo, hi;
    return p->fb && p->fb->label && p->fb->label[0] && rc_plot_next_band(p->fb, 0, &lo, &hi) >= 0;
}

static int legend_entries(const rc_panel *p)
{
    if (p->no_legend) return 0;
    int n = 0;
    for (int k = 0; k < p->ns; k++) n += p->s[k].label && p->s[k].label[0];
    return n + band_entry(p);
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
    if (band_entry(p)) {
        double tw, th;
        text_size(cr, p->fb->label, FONT_SIZE, &tw, &th);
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

void rc_plot_draw_legend(cairo_t *cr, const rc_panel *p, double lx, double ly)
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
    if (band_entry(p)) {
        double tw, th;
        text_size(cr, p->fb->label, FONT_SIZE, &tw, &th);
        cairo_rectangle(cr, lx + 4, y + 1, 18, th - 2);
        rc_plot_band_color(cr);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        text(cr, p->fb->label, FONT_SIZE, lx + 25, y, 0, 0, 0, false);
    }
}

double rc_plot_legend_height(cairo_t *cr, const rc_panel *p)
{
    double w, h;
    if (legend_entries(p) == 0) return 0;
    legend_size(cr, p, &w, &h);
    return h;
}

bool rc_plot_place_legend(cairo_t *cr, const rc_panel *p, frame *fr, double y, double h, double *lx, double *ly,
                          double *xlab_bottom, bool *narrowed, bool *shortened)
{
    *narrowed = *shortened = false;
    if (legend_entries(p) == 0) return false;
    if (p->polar) return true;  /* above the polar plot, placed by the panel */
    double lw, lh;
    legend_size(cr, p, &lw, &lh);
    double cand[4][2] = { { fr->x + fr->w - lw - 4, fr->y + 4 }, { fr->x + 4, fr->y + 4 },
                          { fr->x + fr->w - lw - 4, fr->y + fr->h - lh - 4 }, { fr->x + 4, fr->y + fr->h - lh - 4 } };
    for (int c = 0; c < 4; c++)
        if (covered(p, fr, cand[c][0], cand[c][1], lw, lh) == 0) {
            *lx = cand[c][0];
            *ly = cand[c][1];
            return true;
        }
    if (lw < 0.3 * fr->w) {
        fr->w -= lw + 6;
        *narrowed = true;
        *lx = fr->x + fr->w + 6;
        *ly = fr->y;
    } else {
        /* wide legend: under the axis label, the plot made shorter */
        fr->h -= lh + 4;
        *shortened = true;
        *lx = fr->x;
        *ly = y + h - lh;
        *xlab_bottom = y + h - lh - 3;
    }
    return true;
}
