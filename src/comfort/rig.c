/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Measured FRFs on another frequency grid. Between two measured points the
 * FRF is interpolated geometrically, H = H_i (H_{i+1} / H_i)^t with the
 * principal logarithm: log-magnitude and phase are linear in frequency and
 * the phase takes the short way round (the unwrapping assumption: less than
 * half a turn between neighbouring points). Where either end is zero the
 * interpolation is linear in the complex plane. */
#include "ridecomfort/rig.h"

#include <complex.h>
#include <math.h>
#include <stddef.h>

static double complex geometric(double complex a, double complex b, double t)
{
    if (a == 0 || b == 0) return a + t * (b - a);
    return a * cexp(t * clog(b / a));
}

/* Channel (out, pad) of t: n points at x, values at H[i * stride], coherence at coh[i * stride]. */
typedef struct {
    int n;
    size_t stride;
    const double *x, *coh;
    const double complex *H;
} channel;

static channel channel_of(const rc_rig_test *t, int out, int pad)
{
    int q = out * 2 + pad;
    if (t->ch_freq) {
        int a = t->ch_off[q];
        return (channel){ t->ch_off[q + 1] - a, 1, t->ch_freq + a, t->ch_coh + a, t->ch_H + a };
    }
    return (channel){ t->n_f, (size_t)t->n_out * 2, t->freq, t->coh + q, t->H + q };
}

bool rc_rig_interp(const rc_rig_test *t, int out, int pad, double f, double complex *H, double *coh)
{
    channel c = channel_of(t, out, pad);
    int n = c.n;
    const double *x = c.x;
    if (!(f <= x[n - 1] * (1 + 1e-12))) return false;
#define AT(i) ((size_t)(i) * c.stride)
    if (f <= x[0]) {
        /* below the band: the quasi-static limit of a response per pad
         * displacement (acceleration and dynamic load vanish as f^2) */
        if (x[0] > t->low_band_max) return false;
        double r = x[0] > 0 ? f / x[0] : 1;
        *H = c.H[AT(0)] * r * r;
        *coh = c.coh[AT(0)];
        return true;
    }
    int lo = 0, hi = n - 1;
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (x[mid] <= f) lo = mid;
        else hi = mid;
    }
    double s = (f - x[lo]) / (x[hi] - x[lo]);
    *H = geometric(c.H[AT(lo)], c.H[AT(hi)], s);
    *coh = c.coh[AT(lo)] + s * (c.coh[AT(hi)] - c.coh[AT(lo)]);
#undef AT
    return true;
}
