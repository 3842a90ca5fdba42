/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Road profile synthesis: random phases, PSD amplitudes, one FFTW c2r transform. */
#include <complex.h>
#include "ridecomfort/road_synth.h"

#include <fftw3.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_rng.h>

rc_road_synth_options rc_road_synth_defaults(void)
{
    rc_road_synth_options o = { .length = 1000, .ds = 0.02, .lambda_min = 0.2, .seed = 1 };
    return o;
}

double rc_road_psd_cycle(const rc_road *r, double omega)
{
    /* the temporal PSD per Hz at 1 m/s is the spatial one per cycle/m */
    return rc_road_psd_hz(r, omega, 1.0);
}

void rc_road_profile_destroy(rc_road_profile *p)
{
    if (!p) return;
    free(p->w);
    free(p);
}

/* Fill the half spectrum X[0 .. n/2] for fftw's c2r (which sums
 * X_j e^{+2πi jk/n} over the full Hermitian spectrum): X_j = (A_j / 2) e^{iφ_j}
 * gives A_j cos(2π Ω_j s + φ_j). Phases are drawn for every line in order,
 * the band-limited ones included, so the band does not reshuffle them. */
static double fill_spectrum(const rc_road *r, const rc_road_synth_options *o, int n,
                            fftw_complex *X)
{
    gsl_rng *g = gsl_rng_alloc(gsl_rng_mt19937);
    if (!g) return -1;
    gsl_rng_set(g, (unsigned long)(o->seed & 0xffffffffu));
    double L = n * o->ds, dO = 1.0 / L, omax = 1.0 / o->lambda_min, var = 0;
    for (int j = 0; j <= n / 2; j++) {
        double phi = 2 * M_PI * gsl_rng_uniform(g);
        double om = j * dO;
        if (j == 0 || j == n / 2 || om > omax) { X[j] = 0; continue; }
        double A = sqrt(2 * rc_road_psd_cycle(r, om) * dO);
        X[j] = 0.5 * A * cexp(I * phi);
        var += 0.5 * A * A;
    }
    gsl_rng_free(g);
    return var;
}

rc_status rc_road_synthesize(const rc_road *r, const rc_road_synth_options *o, rc_road_profile **out)
{
    *out = NULL;
    if (!(o->ds > 0) || !(o->length > o->ds) || !(o->lambda_min >= 2 * o->ds)) return RC_ERR_INPUT;
    int n = 2;
    while (n * o->ds < o->length) {
        if (n > (1 << 28)) return RC_ERR_INPUT;
        n *= 2;
    }
    rc_road_profile *p = calloc(1, sizeof *p);
    fftw_complex *X = fftw_malloc(sizeof(fftw_complex) * (size_t)(n / 2 + 1));
    double *w = fftw_malloc(sizeof(double) * (size_t)n);
    rc_status st = RC_ERR_NOMEM;
    if (p && X && w) {
        double var = fill_spectrum(r, o, n, X);
        /* FFTW_ESTIMATE: the plan (and so the result) does not depend on timing */
        fftw_plan plan = var >= 0 ? fftw_plan_dft_c2r_1d(n, X, w, FFTW_ESTIMATE) : NULL;
        p->w = malloc(sizeof(double) * (size_t)n);
        if (plan && p->w) {
            fftw_execute(plan);
            memcpy(p->w, w, sizeof(double) * (size_t)n);
            p->n = n;
            p->ds = o->ds;
            p->length = n * o->ds;
            p->omega_min = 1.0 / p->length;
            p->omega_max = fmin(1.0 / o->lambda_min, 0.5 / o->ds);
            p->variance = var;
            st = RC_OK;
        }
        if (plan) fftw_destroy_plan(plan);
    }
    fftw_free(X);
    fftw_free(w);
    if (st != RC_OK) { rc_road_profile_destroy(p); return st; }
    *out = p;
    return RC_OK;
}

void rc_road_profile_eval(const void *profile, double s, double *w, double *slope)
{
    const rc_road_profile *p = profile;
    double u = s / p->ds;
    double fl = floor(u);
    double t = u - fl;
    long i = (long)fl % p->n;
    if (i < 0) i += p->n;
    const double *y = p->w;
    int n = p->n;
    double y0 = y[(i - 1 + n) % n], y1 = y[i], y2 = y[(i + 1) % n], y3 = y[(i + 2) % n];
    /* Catmull-Rom: tangents (y2 - y0)/2 and (y3 - y1)/2 at the ends of the interval */
    double m1 = 0.5 * (y2 - y0), m2 = 0.5 * (y3 - y1);
    double t2 = t * t, t3 = t2 * t;
    double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
    *w = h00 * y1 + h10 * m1 + h01 * y2 + h11 * m2;
    double d00 = 6 * t2 - 6 * t, d10 = 3 * t2 - 4 * t + 1, d01 = -6 * t2 + 6 * t, d11 = 3 * t2 - 2 * t;
    *slope = (d00 * y1 + d10 * m1 + d01 * y2 + d11 * m2) / p->ds;
}
