/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A reference speed history whose time spent at each speed follows a mission
 * density, with bounded acceleration. */
#include "ridecomfort/ride.h"

#include <math.h>
#include <stdlib.h>

#define GRID 2000 /* speed intervals per sweep */

void rc_speed_history_destroy(rc_speed_history *h)
{
    if (!h) return;
    free(h->t);
    free(h->v);
    free(h);
}

/* Mean density over [a, b] by Simpson's rule on the interval (the grid is fine). */
static double mean_pdf(const rc_speed_density *d, double a, double b)
{
    return (rc_speed_pdf(d, a) + 4 * rc_speed_pdf(d, 0.5 * (a + b)) + rc_speed_pdf(d, b)) / 6;
}

/* Time per sweep at scale T: sum over the grid of max(T p, 1/a_max) dV. */
static double sweep_time(const double *pm, double dv, double T, double a_max)
{
    double s = 0;
    for (int i = 0; i < GRID; i++) s += fmax(T * pm[i], 1.0 / a_max) * dv;
    return s;
}

rc_status rc_speed_history_create(const rc_speed_density *d, double duration, double lead_in,
                                  double a_max, int sweeps, rc_speed_history **out)
{
    *out = NULL;
    double span = d->vmax - d->vmin;
    if (!(duration > 0) || !(a_max > 0) || sweeps < 1 || !(span > 0) || !(lead_in >= 0)) return RC_ERR_INPUT;
    double per = duration / sweeps, dv = span / GRID;
    if (span / a_max >= per) return RC_ERR_INPUT;
    double pm[GRID];
    for (int i = 0; i < GRID; i++) pm[i] = mean_pdf(d, d->vmin + i * dv, d->vmin + (i + 1) * dv);
    /* sweep_time rises monotonically in T from span/a_max to infinity: bisect */
    double lo = 0, hi = per;
    while (sweep_time(pm, dv, hi, a_max) < per) hi *= 2;
    for (int it = 0; it < 200; it++) {
        double mid = 0.5 * (lo + hi);
        if (sweep_time(pm, dv, mid, a_max) < per) lo = mid; else hi = mid;
    }
    double T = 0.5 * (lo + hi);
    rc_speed_history *h = calloc(1, sizeof *h);
    int n = 1 + (lead_in > 0) + sweeps * GRID;
    if (h) { h->t = malloc(sizeof(double) * (size_t)n); h->v = malloc(sizeof(double) * (size_t)n); }
    if (!h || !h->t || !h->v) { rc_speed_history_destroy(h); return RC_ERR_NOMEM; }
    int k = 0;
    h->t[k] = 0; h->v[k++] = d->vmin;
    double t = 0;
    if (lead_in > 0) { t = lead_in; h->t[k] = t; h->v[k++] = d->vmin; }
    double scale = per / sweep_time(pm, dv, T, a_max); /* rounding of the bisection: exact length */
    for (int s = 0; s < sweeps; s++)
        for (int i = 0; i < GRID; i++) {
            int j = (s % 2 == 0) ? i : GRID - 1 - i;
            t += fmax(T * pm[j], 1.0 / a_max) * dv * scale;
            h->t[k] = t;
            h->v[k++] = (s % 2 == 0) ? d->vmin + (i + 1) * dv : d->vmax - (i + 1) * dv;
        }
    h->n = k;
    h->lead_in = lead_in;
    h->a_max = a_max;
    h->duration = duration;
    *out = h;
    return RC_OK;
}

void rc_speed_history_eval(const void *hv, double t, double *v, double *a)
{
    const rc_speed_history *h = hv;
    if (t <= h->t[0]) { *v = h->v[0]; *a = 0; return; }
    if (t >= h->t[h->n - 1]) { *v = h->v[h->n - 1]; *a = 0; return; }
    int lo = 0, hi = h->n - 1;
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (h->t[mid] <= t) lo = mid; else hi = mid;
    }
    double dt = h->t[hi] - h->t[lo];
    *a = dt > 0 ? (h->v[hi] - h->v[lo]) / dt : 0;
    *v = h->v[lo] + *a * (t - h->t[lo]);
}
