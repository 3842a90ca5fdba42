/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Figures of simulated journeys: Fig. 11, time-history excerpts, speed histogram. */
#include "sim_figures.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

rc_figure *rc_simfig_psd(const char *name, double w, int n_runs, const rc_ride_result *const *runs,
                         const char *const *labels)
{
    rc_figure *f = rc_figure_create(name, w, 300, 1, 2);
    if (!f) return NULL;
    static const char *const title[2] = { "a) horizontal (saddle x)", "b) vertical (saddle z)" };
    static const char *const csv[2] = { "PSD saddle_x [(m/s^2)^2/Hz]", "PSD saddle_z [(m/s^2)^2/Hz]" };
    for (int a = 0; a < 2; a++) {
        rc_panel *p = rc_figure_panel(f, 0, a);
        rc_panel_title(p, title[a]);
        rc_panel_x_axis(p, "Frequency [Hz]", "frequency [Hz]", RC_SCALE_LINEAR, 0, 20);
        rc_panel_y_axis(p, a ? "mean PSD of vertical acceleration [(m/s<sup>2</sup>)<sup>2</sup>/Hz]"
                             : "mean PSD of horizontal acceleration [(m/s<sup>2</sup>)<sup>2</sup>/Hz]",
                        csv[a], RC_SCALE_LOG, NAN, NAN);
        for (int k = 0; k < n_runs; k++) {
            const rc_ride_result *r = runs[k];
            int n = r->n_f - 1; /* from the first bin above 0 Hz: log axis */
            double *x = malloc(sizeof(double) * (size_t)n);
            if (!x) { rc_figure_destroy(f); return NULL; }
            for (int i = 0; i < n; i++) x[i] = (i + 1) * r->df;
            int o = a ? r->saddle_z : r->saddle_x;
            char lab[160];
            snprintf(lab, sizeof lab, "%s, non-linear", labels[k]);
            rc_panel_series(p, lab, n, x, &r->welch[(size_t)o * r->n_f + 1], k, RC_LINE_SOLID);
            if (r->fd_psd) {
                snprintf(lab, sizeof lab, "%s, linear", labels[k]);
                rc_panel_series(p, lab, n, x, &r->fd_psd[(size_t)a * r->n_f + 1], k, RC_LINE_DASHED);
            }
            free(x);
        }
    }
    return f;
}

rc_figure *rc_simfig_history(const char *name, double w, const rc_ride_result *r, double t0, double t1)
{
    const rc_sim_result *s = r->sim;
    int i0 = (int)fmax(0, floor(t0 * s->sample_rate)), i1 = (int)fmin(s->n - 1, ceil(t1 * s->sample_rate));
    int n = i1 - i0 + 1;
    if (n < 2) return NULL;
    rc_figure *f = rc_figure_create(name, w, 420, 3, 1);
    double *t = malloc(sizeof(double) * (size_t)n);
    if (!f || !t) { free(t); rc_figure_destroy(f); return NULL; }
    rc_figure_align_columns(f, true); /* one time axis for the three panels */
    for (int i = 0; i < n; i++) t[i] = (i0 + i) / s->sample_rate;
    rc_panel *pa = rc_figure_panel(f, 0, 0), *pb = rc_figure_panel(f, 1, 0), *pc = rc_figure_panel(f, 2, 0);
    rc_panel_title(pa, "a) saddle accelerations");
    rc_panel_x_axis(pa, "Time [s]", "time [s]", RC_SCALE_LINEAR, t[0], t[n - 1]);
    rc_panel_y_axis(pa, "Acceleration [m/s<sup>2</sup>]", "acceleration [m/s^2]", RC_SCALE_LINEAR, NAN, NAN);
    rc_panel_series(pa, "saddle z", n, t, &s->acc[(size_t)r->saddle_z * s->n + i0], 0, RC_LINE_SOLID);
    rc_panel_series(pa, "saddle x", n, t, &s->acc[(size_t)r->saddle_x * s->n + i0], 1, RC_LINE_SOLID);
    rc_panel_title(pb, "b) radial tyre loads (0: off the road)");
    rc_panel_x_axis(pb, "Time [s]", "time [s]", RC_SCALE_LINEAR, t[0], t[n - 1]);
    rc_panel_y_axis(pb, "Load [N]", "load [N]", RC_SCALE_LINEAR, NAN, NAN);
    rc_panel_series(pb, "front", n, t, &s->tyre_load[i0], 4, RC_LINE_SOLID);
    rc_panel_series(pb, "rear", n, t, &s->tyre_load[s->n + i0], 5, RC_LINE_SOLID);
    rc_panel_title(pc, "c) suspension travel (bump positive)");
    rc_panel_x_axis(pc, "Time [s]", "time [s]", RC_SCALE_LINEAR, t[0], t[n - 1]);
    rc_panel_y_axis(pc, "Travel [m]", "travel [m]", RC_SCALE_LINEAR, NAN, NAN);
    rc_panel_series(pc, "fork", n, t, &s->travel[i0], 4, RC_LINE_SOLID);
    rc_panel_series(pc, "shock", n, t, &s->travel[s->n + i0], 5, RC_LINE_SOLID);
    free(t);
    return f;
}

/* A step curve through the bins: 2 points per bin. */
static void steps(int n, const double *edges, const double *v, double *x, double *y)
{
    for (int i = 0; i < n; i++) {
        x[2 * i] = edges[i];
        x[2 * i + 1] = edges[i + 1];
        y[2 * i] = y[2 * i + 1] = v[i];
    }
}

rc_figure *rc_simfig_speed(const char *name, double w, const rc_ride_result *r)
{
    int n = r->hist_n;
    rc_figure *f = rc_figure_create(name, w, 260, 1, 1);
    double *x = malloc(sizeof(double) * 4 * (size_t)n), *y = x ? x + 2 * n : NULL;
    if (!f || !x) { free(x); rc_figure_destroy(f); return NULL; }
    rc_panel *p = rc_figure_panel(f, 0, 0);
    char title[160];
    snprintf(title, sizeof title, "Speed: simulated time fraction against the mission density (KS distance %.3f)",
             r->ks_distance);
    rc_panel_title(p, title);
    rc_panel_x_axis(p, "Speed [m/s]", "speed [m/s]", RC_SCALE_LINEAR, r->hist_edges[0], r->hist_edges[n]);
    rc_panel_y_axis(p, "Density [1/(m/s)]", "density [1/(m/s)]", RC_SCALE_LINEAR, 0, NAN);
    steps(n, r->hist_edges, r->hist_density, x, y);
    rc_panel_series(p, "simulated", 2 * n, x, y, 0, RC_LINE_SOLID);
    steps(n, r->hist_edges, r->mission_density, x, y);
    rc_panel_series(p, "mission density", 2 * n, x, y, 1, RC_LINE_DASHED);
    free(x);
    return f;
}
