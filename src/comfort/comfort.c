/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <complex.h>
#include "ridecomfort/comfort.h"

#include <math.h>
#include <stddef.h>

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

rc_indices rc_indices_compute_w(const rc_mission *m, int n, double df, const double *wx2,
                                const double *wz2, const double *gxx, const double *gzz)
{
    rc_indices r = { 0 };
    double lin = 0, quad = 0, ix = 0, iz = 0, prev_l = 0, prev_q = 0, prev_x = 0, prev_z = 0;
    double kx2 = m->kx * m->kx, kz2 = m->kz * m->kz, fmax = m->freq_max;
    for (int i = 0; i < n; i++) {
        double f = i * df;
        double Wx2, Wz2;
        if (wx2) {
            Wx2 = wx2[i];
            Wz2 = wz2[i];
        } else {
            double wx = rc_weighting_mag(m->weight_x, f), wz = rc_weighting_mag(m->weight_z, f);
            Wx2 = wx * wx;
            Wz2 = wz * wz;
        }
        double ax = kx2 * Wx2 * gxx[i], az = kz2 * Wz2 * gzz[i];
        double l = ax + az, q = ax * ax + az * az;
        if (i > 0) {
            double f0 = f - df;
            if (f0 >= fmax) break;
            double h = df, t = 1;
            if (f > fmax) { h = fmax - f0; t = h / df; }
            /* trapezoid on [f0, f0 + h], the end value interpolated */
            lin += 0.5 * h * (prev_l + prev_l + t * (l - prev_l));
            quad += 0.5 * h * (prev_q + prev_q + t * (q - prev_q));
            ix += 0.5 * h * (prev_x + prev_x + t * (ax - prev_x));
            iz += 0.5 * h * (prev_z + prev_z + t * (az - prev_z));
        }
        prev_l = l; prev_q = q; prev_x = ax; prev_z = az;
    }
    r.index_I = sqrt(lin);
    r.index_Q = pow(quad, 0.25);
    /* normalised by the road's level at Omega0 = 1/(2 pi) cycle/m, m^3, for every road type */
    double level = rc_road_reference_level(&m->road);
    r.index_I0 = r.index_I / sqrt(level);
    r.index_Q0 = r.index_Q / sqrt(level);
    r.rms_x = sqrt(ix);
    r.rms_z = sqrt(iz);
    return r;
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
