/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "ridecomfort/forced.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <fftw3.h>

#include "ridecomfort/frf.h"

#define BUMP_HARMONICS 256
#define BUMP_SAMPLES 2048
#define BUMP_START 3.5   /* m ahead of the rear contact at t = 0: the right edge of the pictures */

struct rc_forced {
    rc_road_input road;
    double speed, wheelbase, x_front, period;
    int nh;
    double complex (*Q)[RC_NQ];  /* nh + 1 harmonics (index 0 unused) of the coordinates */
};

double rc_forced_period(const rc_forced *f) { return f->period; }

double rc_forced_road(const rc_forced *f, double x, double t)
{
    double s = x + f->speed * t; /* distance along the road */
    if (!f->road.bump) return f->road.height_m * sin(2 * M_PI * f->road.frequency_hz * s / f->speed);
    double L = f->speed * f->period;
    double u = fmod(s - BUMP_START, L);
    if (u < 0) u += L;
    if (u > f->road.length_m) return 0;
    return 0.5 * f->road.height_m * (1 - cos(2 * M_PI * u / f->road.length_m));
}

rc_status rc_forced_create(const rc_linear *lin, const rc_road_input *road, double x_front, rc_forced **out)
{
    *out = NULL;
    if (!(road->height_m > 0) || (road->bump ? !(road->length_m > 0) : !(road->frequency_hz > 0)) || !(lin->speed > 0))
        return RC_ERR_INPUT;
    rc_forced *f = calloc(1, sizeof *f);
    if (!f) return RC_ERR_NOMEM;
    f->road = *road;
    f->speed = lin->speed;
    f->wheelbase = lin->wheelbase;
    f->x_front = x_front;
    /* bump: long enough to cross the 5.5 m shown and settle; sine: one period */
    f->period = road->bump ? fmax(1.0, (5.5 + road->length_m) / f->speed + 0.6) : 1 / road->frequency_hz;
    f->nh = road->bump ? BUMP_HARMONICS : 1;
    f->Q = calloc((size_t)f->nh + 1, sizeof *f->Q);
    double complex *F = NULL;
    if (road->bump) {
        /* harmonics of the elevation under the front wheel over one period */
        double *in = fftw_malloc(sizeof(double) * BUMP_SAMPLES);
        fftw_complex *spec = fftw_malloc(sizeof(fftw_complex) * (BUMP_SAMPLES / 2 + 1));
        F = malloc((size_t)(f->nh + 1) * sizeof *F);
        if (in && spec && F) {
            fftw_plan p = fftw_plan_dft_r2c_1d(BUMP_SAMPLES, in, spec, FFTW_ESTIMATE);
            for (int j = 0; j < BUMP_SAMPLES; j++) in[j] = rc_forced_road(f, x_front, f->period * j / BUMP_SAMPLES);
            fftw_execute(p);
            fftw_destroy_plan(p);
            for (int h = 0; h <= f->nh; h++) F[h] = spec[h] / BUMP_SAMPLES;
        }
        fftw_free(in);
        fftw_free(spec);
        if (!in || !spec || !F) { free(F); rc_forced_destroy(f); return RC_ERR_NOMEM; }
    }
    if (!f->Q) { free(F); rc_forced_destroy(f); return RC_ERR_NOMEM; }
    for (int h = 1; h <= f->nh; h++) {
        double fr = h / f->period;
        /* sin(w (x_f + V t) / V) = Re(-i e^{i w x_f / V} e^{i w t}) */
        double complex Ff = road->bump ? F[h] : road->height_m * -I * cexp(I * 2 * M_PI * fr * x_front / f->speed);
        double complex Fr = Ff * cexp(-I * 2 * M_PI * fr * f->wheelbase / f->speed);
        double complex R[RC_NQ * 2];
        if (rc_linear_response(lin, fr, R) != RC_OK) { free(F); rc_forced_destroy(f); return RC_ERR_SINGULAR; }
        for (int c = 0; c < RC_NQ; c++) f->Q[h][c] = R[c * 2] * Ff + R[c * 2 + 1] * Fr;
    }
    free(F);
    *out = f;
    return RC_OK;
}

void rc_forced_destroy(rc_forced *f)
{
    if (!f) return;
    free(f->Q);
    free(f);
}

void rc_forced_motion(const rc_forced *f, double t, double *dq)
{
    /* one-sided series of a real signal: the sine road is its own first
     * harmonic (amplitude Q), a bump's harmonics come in pairs (2 Re) */
    double k = f->road.bump ? 2 : 1;
    for (int c = 0; c < RC_NQ; c++) {
        double x = 0;
        for (int h = 1; h <= f->nh; h++) x += k * creal(f->Q[h][c] * cexp(I * 2 * M_PI * h * t / f->period));
        dq[c] = x;
    }
}
