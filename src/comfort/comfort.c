/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <complex.h>
#include "ridecomfort/comfort.h"

#include <math.h>
#include <stdbool.h>
#include <stddef.h>

#include "trapezoid.h"

void rc_mean_psd(int n, const double complex *hf, const double complex *hr, const double *wa,
                 const double complex *w, double *psd, double *psd_nowb)
{
    for (int i = 0; i < n; i++) {
        double af = creal(hf[i]) * creal(hf[i]) + cimag(hf[i]) * cimag(hf[i]);
        double ar = creal(hr[i]) * creal(hr[i]) + cimag(hr[i]) * cimag(hr[i]);
        double complex c = hf[i] * conj(hr[i]);
        psd[i] = (af + ar) * wa[i] + 2 * (creal(c) * creal(w[i]) - cimag(c) * cimag(w[i]));
        if (psd[i] < 0) psd[i] = 0; /* rounding only: the exact value is a mean of |.|^2 */
        if (psd_nowb) {
            double complex s = hf[i] + hr[i];
            psd_nowb[i] = (creal(s) * creal(s) + cimag(s) * cimag(s)) * wa[i];
        }
    }
}

void rc_speed_psd(int n, double df, const double complex *hf, const double complex *hr,
                  double wheelbase, double speed, const rc_road *road, double *psd)
{
    for (int i = 0; i < n; i++) {
        double f = i * df;
        double complex h = hf[i] + hr[i] * cexp(-I * 2 * M_PI * f * wheelbase / speed);
        psd[i] = (creal(h) * creal(h) + cimag(h) * cimag(h)) * rc_road_psd_hz(road, f, speed);
    }
}

rc_indices rc_indices_compute(const rc_mission *m, int n, double df, const double *gxx,
                              const double *gzz)
{
    return rc_indices_compute_w(m, n, df, NULL, NULL, gxx, gzz);
}

/* The trapezoid sums of rc_indices_compute_w over [0, fmax] (trapezoid.h):
 * the weighted PSDs ax = kx^2 Wx^2 Gxx, az (the same for z), l = ax + az,
 * q = ax^2 + az^2 at every frequency i df; interval [f0, f0 + h] ending at
 * f = i df (the last one cut at fmax, its end value interpolated) adds
 * 0.5 h (p + p + t (y - p)) to the sum of y (p its value at f0). */
void rc_index_plan_init(rc_index_plan *p, const rc_mission *m, int n, double df, const double *wx2,
                        const double *wz2, const double *gxx, const double *gzz)
{
    *p = (rc_index_plan){ m->kx * m->kx, m->kz * m->kz, df, m->freq_max, 0, 0, wx2, wz2, gxx, gzz, m };
    p->end = rc_trapezoid_first(n, df, p->fmax, false);
    p->cut = rc_trapezoid_first(n, df, p->fmax, true);
}

static void index_values(const rc_index_plan *in, int i, double *ax, double *az)
{
    double f = i * in->df, Wx2, Wz2;
    if (in->wx2) {
        Wx2 = in->wx2[i];
        Wz2 = in->wz2[i];
    } else {
        double wx = rc_weighting_mag(in->m->weight_x, f), wz = rc_weighting_mag(in->m->weight_z, f);
        Wx2 = wx * wx;
        Wz2 = wz * wz;
    }
    *ax = in->kx2 * Wx2 * in->gxx[i];
    *az = in->kz2 * Wz2 * in->gzz[i];
}

static bool past(int i, double df, double fmax, bool cut) { return cut ? i * df > fmax : i * df - df >= fmax; }

/* f - df and f = i df grow with i: a guess moved to where the test changes. */
int rc_trapezoid_first(int n, double df, double fmax, bool cut)
{
    if (n <= 1) return n;
    double g = fmax / df + (cut ? 0 : 1);
    int e = g >= n ? n : g >= 1 ? (int)g : 1; /* NaN: 1 */
    while (e > 1 && past(e - 1, df, fmax, cut)) e--;
    while (e < n && !past(e, df, fmax, cut)) e++;
    return e;
}

/* The values and terms frequency by frequency in arrays, so that they
 * vectorise, then as rows of four. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__ELF__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
static void index_terms(const rc_index_plan *in, int c0, int c1, double t[][4])
{
    double ax[RC_INDEX_CHUNK + 1], az[RC_INDEX_CHUNK + 1], l[RC_INDEX_CHUNK + 1], q[RC_INDEX_CHUNK + 1];
    double tl[RC_INDEX_CHUNK], tq[RC_INDEX_CHUNK], tx[RC_INDEX_CHUNK], tz[RC_INDEX_CHUNK];
    const int m = c1 - c0;
    if (in->wx2) {
        const int i0 = c0 - 1;
        const double kx2 = in->kx2, kz2 = in->kz2;
        for (int k = 0; k <= m; k++) {
            ax[k] = kx2 * in->wx2[i0 + k] * in->gxx[i0 + k];
            az[k] = kz2 * in->wz2[i0 + k] * in->gzz[i0 + k];
        }
    } else {
        for (int k = 0; k <= m; k++) index_values(in, c0 - 1 + k, &ax[k], &az[k]);
    }
    for (int k = 0; k <= m; k++) {
        l[k] = ax[k] + az[k];
        q[k] = ax[k] * ax[k] + az[k] * az[k];
    }
    const double df = in->df, fmax = in->fmax;
    const int kc = in->cut < c0 ? 0 : in->cut > c1 ? m : in->cut - c0;
    for (int k = 0; k < kc; k++) { /* whole intervals: h = df, t = 1 (t y = y exactly) */
        tl[k] = 0.5 * df * (l[k] + l[k] + (l[k + 1] - l[k]));
        tq[k] = 0.5 * df * (q[k] + q[k] + (q[k + 1] - q[k]));
        tx[k] = 0.5 * df * (ax[k] + ax[k] + (ax[k + 1] - ax[k]));
        tz[k] = 0.5 * df * (az[k] + az[k] + (az[k + 1] - az[k]));
    }
    for (int k = kc; k < m; k++) { /* cut at fmax */
        double f = (c0 + k) * df, f0 = f - df, h = fmax - f0, tt = h / df;
        tl[k] = 0.5 * h * (l[k] + l[k] + tt * (l[k + 1] - l[k]));
        tq[k] = 0.5 * h * (q[k] + q[k] + tt * (q[k + 1] - q[k]));
        tx[k] = 0.5 * h * (ax[k] + ax[k] + tt * (ax[k + 1] - ax[k]));
        tz[k] = 0.5 * h * (az[k] + az[k] + tt * (az[k + 1] - az[k]));
    }
    for (int k = 0; k < m; k++) {
        t[k][0] = tl[k];
        t[k][1] = tq[k];
        t[k][2] = tx[k];
        t[k][3] = tz[k];
    }
}

/* (the clones of a function with external linkage would be exported) */
void rc_index_terms(const rc_index_plan *p, int c0, int c1, double t[][4]) { index_terms(p, c0, c1, t); }

rc_indices rc_indices_from_sums(const rc_mission *m, const double s[4])
{
    rc_indices r = { 0 };
    r.index_I = sqrt(s[0]);
    r.index_Q = pow(s[1], 0.25);
    /* normalised by the road's level at Omega0 = 1/(2 pi) cycle/m, m^3, for every road type */
    double level = rc_road_reference_level(&m->road);
    r.index_I0 = r.index_I / sqrt(level);
    r.index_Q0 = r.index_Q / sqrt(level);
    r.rms_x = sqrt(s[2]);
    r.rms_z = sqrt(s[3]);
    return r;
}

rc_indices rc_indices_compute_w(const rc_mission *m, int n, double df, const double *wx2,
                                const double *wz2, const double *gxx, const double *gzz)
{
    rc_index_plan in;
    rc_index_plan_init(&in, m, n, df, wx2, wz2, gxx, gzz);
    double s[4] = { 0, 0, 0, 0 }; /* lin, quad, ix, iz: each in the order of the frequencies */
    for (int c0 = 1; c0 < in.end; c0 += RC_INDEX_CHUNK) {
        const int c1 = in.end - c0 < RC_INDEX_CHUNK ? in.end : c0 + RC_INDEX_CHUNK;
        double t[RC_INDEX_CHUNK][4];
        rc_index_terms(&in, c0, c1, t);
        for (int k = 0; k < c1 - c0; k++)
            for (int c = 0; c < 4; c++) s[c] += t[k][c];
    }
    return rc_indices_from_sums(m, s);
}

double rc_weighted_rms(int n, double df, const double *psd, rc_weighting w, double fmax)
{
    double s = 0, prev = 0;
    for (int i = 0; i < n; i++) {
        /* |W| of RC_W_NONE is 1 exactly: the PSD itself, without the weighting call */
        double f = i * df, wm = w == RC_W_NONE ? 1 : rc_weighting_mag(w, f), y = wm * wm * psd[i];
        if (i > 0) {
            double f0 = f - df;
            if (f0 >= fmax) break;
            double h = df, t = 1;
            if (f > fmax) { h = fmax - f0; t = h / df; }
            s += 0.5 * h * (2 * prev + t * (y - prev));
        }
        prev = y;
    }
    return sqrt(s);
}

const char *rc_comfort_band(double aw)
{
    /* ISO 2631-1:1997 C.2.3, with its overlapping ranges */
    if (aw < 0.315) return "not uncomfortable";
    if (aw < 0.5) return "a little uncomfortable";
    if (aw <= 0.63) return "a little uncomfortable / fairly uncomfortable";
    if (aw < 0.8) return "fairly uncomfortable";
    if (aw <= 1.0) return "fairly uncomfortable / uncomfortable";
    if (aw < 1.25) return "uncomfortable";
    if (aw <= 1.6) return "uncomfortable / very uncomfortable";
    if (aw < 2.0) return "very uncomfortable";
    if (aw <= 2.5) return "very uncomfortable / extremely uncomfortable";
    return "extremely uncomfortable";
}

double rc_estimated_vdv(double aw, double duration_s) { return 1.4 * aw * pow(duration_s, 0.25); }
