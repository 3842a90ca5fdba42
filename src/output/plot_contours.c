/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Contour maps: marching squares and the labelled iso-lines. */
#include "plot_internal.h"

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

static bool boxes_meet(rc_box a, rc_box b)
{
    return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

/* The label's box centred on a segment's start, kept inside the plot area. */
static rc_box label_box(const frame *fr, const rc_segment *sg, double tw, double th)
{
    double px = map_x(fr, sg->x0), py = map_y(fr, sg->y0);
    px = fmin(fmax(px, fr->x + tw / 2 + 2), fr->x + fr->w - tw / 2 - 2);
    py = fmin(fmax(py, fr->y + th / 2 + 1), fr->y + fr->h - th / 2 - 1);
    return (rc_box){ px - tw / 2 - 1, py - th / 2, tw + 2, th };
}

/* The segment nearest the goal whose label box meets no avoided box; the
 * nearest of all when every one does. */
static int label_segment(const frame *fr, const rc_segment *seg, int n, double gx, double gy, double tw, double th,
                         const rc_box *avoid, int n_avoid)
{
    int best = 0, best_free = -1;
    double bd = INFINITY, bd_free = INFINITY;
    for (int k = 0; k < n; k++) {
        double d = hypot(map_x(fr, seg[k].x0) - gx, map_y(fr, seg[k].y0) - gy);
        if (d < bd) { bd = d; best = k; }
        if (d >= bd_free) continue;
        rc_box b = label_box(fr, &seg[k], tw, th);
        bool clear = true;
        for (int a = 0; a < n_avoid && clear; a++) clear = !boxes_meet(b, avoid[a]);
        if (clear) { bd_free = d; best_free = k; }
    }
    return best_free >= 0 ? best_free : best;
}

void rc_plot_draw_contours(cairo_t *cr, const frame *fr, const contour *c, const rc_box *avoid, int n_avoid)
{
    int max = 4 * c->nx * c->ny;
    rc_segment *seg = malloc((size_t)max * sizeof *seg);
    if (!seg) { rc_text_nomem = true; return; } /* the map without its lines: the writer fails instead */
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
        char lab[32];
        rc_plot_format_number(c->levels[l], fabs(c->levels[l]) >= 100 ? 1 : 0.1, lab, sizeof lab);
        double tw, th;
        text_size(cr, lab, FONT_SIZE - 1, &tw, &th);
        rc_box b = label_box(fr, &seg[label_segment(fr, seg, n, gx, gy, tw, th, avoid, n_avoid)], tw, th);
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_rectangle(cr, b.x, b.y, b.w, b.h);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        text(cr, lab, FONT_SIZE - 1, b.x + b.w / 2, b.y + b.h / 2, 0.5, 0.5, 0, false);
    }
    free(seg);
}
