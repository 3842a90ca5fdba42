/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Time-series processing for simulated journeys: Welch PSDs and the ISO 2631-1
 * weightings as digital filters. */
#include <complex.h>
#include "ridecomfort/ride.h"

#include <fftw3.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

int rc_welch(const double *x, int n, double fs, int nseg, int overlap, double *psd)
{
    if (nseg < 2 || overlap < 0 || overlap >= nseg || n < nseg) return 0;
    int nf = nseg / 2 + 1, step = nseg - overlap;
    double *buf = fftw_malloc(sizeof(double) * (size_t)nseg);
    fftw_complex *X = fftw_malloc(sizeof(fftw_complex) * (size_t)nf);
    double *win = malloc(sizeof(double) * (size_t)nseg);
    fftw_plan p = (buf && X) ? fftw_plan_dft_r2c_1d(nseg, buf, X, FFTW_ESTIMATE) : NULL;
    int count = -1;
    if (p && win) {
        double u = 0;
        for (int i = 0; i < nseg; i++) {
            win[i] = 0.5 - 0.5 * cos(2 * M_PI * i / nseg); /* periodic Hann */
            u += win[i] * win[i];
        }
        memset(psd, 0, sizeof(double) * (size_t)nf);
        count = 0;
        for (int s0 = 0; s0 + nseg <= n; s0 += step, count++) {
            double mean = 0;
            for (int i = 0; i < nseg; i++) mean += x[s0 + i];
            mean /= nseg;
            for (int i = 0; i < nseg; i++) buf[i] = (x[s0 + i] - mean) * win[i];
            fftw_execute(p);
            for (int k = 0; k < nf; k++) {
                double a = creal(X[k]) * creal(X[k]) + cimag(X[k]) * cimag(X[k]);
                bool edge = k == 0 || (nseg % 2 == 0 && k == nf - 1);
                psd[k] += (edge ? 1.0 : 2.0) * a / (fs * u);
            }
        }
        for (int k = 0; k < nf; k++) psd[k] /= count;
    }
    if (p) fftw_destroy_plan(p);
    fftw_free(buf);
    fftw_free(X);
    free(win);
    return count;
}

/* Bilinear transform of (b2 s^2 + b1 s + b0) / (a2 s^2 + a1 s + a0) with
 * s = c (1 - z^-1) / (1 + z^-1), c = w / tan(w / (2 fs)): exact at w. */
static void bilinear(rc_iir *f, const double b[3], const double a[3], double w, double fs, double gain)
{
    double c = w / tan(w / (2 * fs)), c2 = c * c;
    double B[3] = { b[2] * c2 + b[1] * c + b[0], 2 * (b[0] - b[2] * c2), b[2] * c2 - b[1] * c + b[0] };
    double A[3] = { a[2] * c2 + a[1] * c + a[0], 2 * (a[0] - a[2] * c2), a[2] * c2 - a[1] * c + a[0] };
    int k = f->n++;
    for (int i = 0; i < 3; i++) {
        f->b[k][i] = gain * B[i] / A[0];
        f->a[k][i] = A[i] / A[0];
    }
}

rc_iir rc_weighting_iir(rc_weighting w, double fs)
{
    rc_iir f;
    memset(&f, 0, sizeof f);
    const rc_weighting_params *p = rc_weighting_get_params(w);
    if (!p) {
        f.n = 1;
        f.b[0][0] = f.a[0][0] = 1;
        return f;
    }
    double wmax = 2 * M_PI * 0.4 * fs; /* prewarp no stage beyond 0.4 fs */
    double w1 = 2 * M_PI * p->f1, w2 = 2 * M_PI * p->f2, w3 = 2 * M_PI * p->f3, w4 = 2 * M_PI * p->f4;
    bilinear(&f, (double[3]){ 0, 0, 1 }, (double[3]){ w1 * w1, M_SQRT2 * w1, 1 }, fmin(w1, wmax), fs, p->K);
    bilinear(&f, (double[3]){ w2 * w2, 0, 0 }, (double[3]){ w2 * w2, M_SQRT2 * w2, 1 }, fmin(w2, wmax), fs, 1);
    bilinear(&f, (double[3]){ 1, 1 / w3, 0 }, (double[3]){ 1, 1 / (p->Q4 * w4), 1 / (w4 * w4) },
             fmin(w4, wmax), fs, 1);
    if (p->f5 > 0) {
        double w5 = 2 * M_PI * p->f5, w6 = 2 * M_PI * p->f6;
        bilinear(&f, (double[3]){ w5 * w5, w5 / p->Q5, 1 }, (double[3]){ w6 * w6, w6 / p->Q6, 1 },
                 fmin(sqrt(w5 * w6), wmax), fs, 1);
    }
    return f;
}

void rc_iir_filter(const rc_iir *f, const double *x, double *y, int n)
{
    if (y != x) memcpy(y, x, sizeof(double) * (size_t)n);
    for (int k = 0; k < f->n; k++) {
        const double *b = f->b[k], *a = f->a[k];
        double z1 = 0, z2 = 0; /* transposed direct form II */
        for (int i = 0; i < n; i++) {
            double in = y[i], out = b[0] * in + z1;
            z1 = b[1] * in - a[1] * out + z2;
            z2 = b[2] * in - a[2] * out;
            y[i] = out;
        }
    }
}

double complex rc_iir_response(const rc_iir *f, double fs, double freq_hz)
{
    double complex z1 = cexp(-I * 2 * M_PI * freq_hz / fs), z2 = z1 * z1, h = 1;
    for (int k = 0; k < f->n; k++)
        h *= (f->b[k][0] + f->b[k][1] * z1 + f->b[k][2] * z2) / (f->a[k][0] + f->a[k][1] * z1 + f->a[k][2] * z2);
    return h;
}
