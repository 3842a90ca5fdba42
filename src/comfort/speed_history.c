/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A reference speed history whose time spent at each speed follows a mission
 * density, or a replayed speed log, with bounded acceleration; smoothed by a
 * triangular kernel so the planned acceleration is continuous. */
#include "ridecomfort/ride.h"

#include <math.h>
#include <stdlib.h>

#define GRID 2000 /* speed intervals per sweep */
#define SMOOTH_S 1.0 /* s, half-width of the triangular kernel */

void rc_speed_history_destroy(rc_speed_history *h)
{
    if (!h) return;
    free(h->t);
    free(h->v);
    free(h->P);
    free(h->Q);
    free(h);
}

static rc_speed_history *history_alloc(int n)
{
    rc_speed_history *h = calloc(1, sizeof *h);
    if (!h) return NULL;
    size_t un = (size_t)n;
    h->t = malloc(sizeof(double) * un);
    h->v = malloc(sizeof(double) * un);
    h->P = malloc(sizeof(double) * un);
    h->Q = malloc(sizeof(double) * un);
    if (!h->t || !h->v || !h->P || !h->Q) { rc_speed_history_destroy(h); return NULL; }
    h->smooth = SMOOTH_S;
    return h;
}

/* The integrals P (of v) and Q (of P) at the knots, exact for piecewise-linear v. */
static void integrals(rc_speed_history *h)
{
    h->P[0] = h->Q[0] = 0;
    for (int i = 1; i < h->n; i++) {
        double u = h->t[i] - h->t[i - 1], v0 = h->v[i - 1], a = u > 0 ? (h->v[i] - v0) / u : 0;
        h->P[i] = h->P[i - 1] + v0 * u + a * u * u / 2;
        h->Q[i] = h->Q[i - 1] + h->P[i - 1] * u + v0 * u * u / 2 + a * u * u * u / 6;
    }
}

/* The history's knot count and bounds, its integrals, into *out. */
static rc_status finish(rc_speed_history *h, int n, double lead_in, double a_max, double duration,
                        rc_speed_history **out)
{
    h->n = n;
    h->lead_in = lead_in;
    h->a_max = a_max;
    h->duration = duration;
    integrals(h);
    *out = h;
    return RC_OK;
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
    rc_speed_history *h = history_alloc(1 + (lead_in > 0) + sweeps * GRID);
    if (!h) return RC_ERR_NOMEM;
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
    return finish(h, k, lead_in, a_max, duration, out);
}

rc_status rc_speed_history_from_knots(const double *t, const double *v, int n, double lead_in,
                                      double a_max, rc_speed_history **out)
{
    *out = NULL;
    if (n < 2 || t[0] != 0 || !(lead_in >= 0) || !(a_max > 0)) return RC_ERR_INPUT;
    for (int i = 1; i < n; i++)
        if (!(t[i] > t[i - 1]) || !(v[i] > 0)) return RC_ERR_INPUT;
    rc_speed_history *h = history_alloc(n);
    if (!h) return RC_ERR_NOMEM;
    for (int i = 0; i < n; i++) { h->t[i] = t[i]; h->v[i] = v[i]; }
    return finish(h, n, lead_in, a_max, t[n - 1] - lead_in, out);
}

/* Knots of the mirrored log from time t0 until t0 + duration, into t, v
 * (capacity cap); returns the count. */
static int mirror(const rc_speed_log *log, double t0, double duration, double *t, double *v, int cap)
{
    double span = log->t[log->n - 1], end = t0 + duration;
    int k = 0;
    for (int pass = 0; k < cap; pass++) {
        for (int j = 0; j < log->n && k < cap; j++) {
            int i = pass % 2 == 0 ? j : log->n - 1 - j;
            if (j == 0 && pass > 0) continue; /* the turning sample is already there */
            double ti = t0 + pass * span + (pass % 2 == 0 ? log->t[i] : span - log->t[i]);
            if (ti >= end) {
                double tp = t[k - 1], vp = v[k - 1];
                t[k] = end;
                v[k++] = vp + (log->v[i] - vp) * (end - tp) / (ti - tp);
                return k;
            }
            t[k] = ti;
            v[k++] = log->v[i];
        }
    }
    return k;
}

/* Knots at most DT_FINE apart (linear between the given ones), so the
 * acceleration bound can act within a long interval of the log. */
#define DT_FINE 0.05 /* s */

static int fine_count(const double *t, int n)
{
    long c = 1;
    for (int i = 1; i < n; i++) c += (long)ceil((t[i] - t[i - 1]) / DT_FINE - 1e-9);
    return c > 200000000L ? -1 : (int)c;
}

static void refine(const double *t, const double *v, int n, double *ft, double *fv)
{
    int k = 0;
    ft[k] = t[0]; fv[k++] = v[0];
    for (int i = 1; i < n; i++) {
        int m = (int)ceil((t[i] - t[i - 1]) / DT_FINE - 1e-9);
        if (m < 1) m = 1;
        for (int j = 1; j <= m; j++) {
            double u = (double)j / m;
            ft[k] = j == m ? t[i] : t[i - 1] + u * (t[i] - t[i - 1]);
            fv[k++] = j == m ? v[i] : v[i - 1] + u * (v[i] - v[i - 1]);
        }
    }
}

rc_status rc_speed_history_replay(const rc_speed_log *log, double duration, double lead_in, double a_max,
                                  rc_speed_history **out)
{
    *out = NULL;
    if (!log || log->n < 2 || log->t[0] != 0 || !(duration > 0) || !(lead_in >= 0) || !(a_max > 0))
        return RC_ERR_INPUT;
    for (int i = 0; i < log->n; i++)
        if (!(log->v[i] > 0) || (i > 0 && !(log->t[i] > log->t[i - 1]))) return RC_ERR_INPUT;
    double passes = ceil(duration / log->t[log->n - 1]) + 1;
    if (passes * log->n > 2e8) return RC_ERR_INPUT;
    int cap = (int)(passes * log->n) + 2;
    double *t = malloc(sizeof(double) * (size_t)cap), *v = malloc(sizeof(double) * (size_t)cap);
    if (!t || !v) { free(t); free(v); return RC_ERR_NOMEM; }
    int k = 0;
    t[k] = 0; v[k++] = log->v[0];
    if (lead_in > 0) k += mirror(log, lead_in, duration, t + 1, v + 1, cap - 1);
    else k = mirror(log, 0, duration, t, v, cap);
    int nf = fine_count(t, k);
    rc_speed_history *h = nf > 0 ? history_alloc(nf) : NULL;
    if (!h) { free(t); free(v); return nf > 0 ? RC_ERR_NOMEM : RC_ERR_INPUT; }
    refine(t, v, k, h->t, h->v);
    free(t);
    free(v);
    for (int i = 1; i < nf; i++) { /* the acceleration bound */
        double dv = a_max * (h->t[i] - h->t[i - 1]);
        h->v[i] = fmin(fmax(h->v[i], h->v[i - 1] - dv), h->v[i - 1] + dv);
    }
    return finish(h, nf, lead_in, a_max, duration, out);
}

/* The knots' piecewise-linear v(t), its integral P and P's integral Q at any
 * t (held at the end values outside the knots). */
static double raw(const rc_speed_history *h, double t, double *v, double *P, double *Q)
{
    int lo, last = h->n - 1;
    if (t <= h->t[0]) lo = 0;
    else if (t >= h->t[last]) lo = last;
    else {
        int hi = last;
        lo = 0;
        while (hi - lo > 1) {
            int mid = (lo + hi) / 2;
            if (h->t[mid] <= t) lo = mid; else hi = mid;
        }
    }
    double u = t - h->t[lo], v0 = h->v[lo], a = 0;
    if (lo < last && t > h->t[0]) a = (h->v[lo + 1] - v0) / (h->t[lo + 1] - h->t[lo]);
    *v = v0 + a * u;
    *P = h->P[lo] + v0 * u + a * u * u / 2;
    *Q = h->Q[lo] + h->P[lo] * u + v0 * u * u / 2 + a * u * u * u / 6;
    return a;
}

void rc_speed_history_eval(const void *hv, double t, double *v, double *a)
{
    const rc_speed_history *h = hv;
    double tau = h->smooth;
    if (!(tau > 0)) {
        double P, Q;
        *a = raw(h, t, v, &P, &Q);
        return;
    }
    /* triangular kernel (1 - |s|/tau)/tau on [-tau, tau]: the second
     * difference of Q over tau^2 is the smoothed v, that of P its derivative */
    double vm, Pm, Qm, v0, P0, Q0, vp, Pp, Qp;
    raw(h, t - tau, &vm, &Pm, &Qm);
    raw(h, t, &v0, &P0, &Q0);
    raw(h, t + tau, &vp, &Pp, &Qp);
    *v = (Qp - 2 * Q0 + Qm) / (tau * tau);
    *a = (Pp - 2 * P0 + Pm) / (tau * tau);
}
