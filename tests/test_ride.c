/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Road synthesis, Welch PSDs, ISO time-domain weighting filters, speed histories. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "check.h"
#include "ridecomfort/ride.h"

/* Variance: exactly the sum of the cosines' mean squares (Parseval over the
 * period), and that sum within 1 % of its closed form: below O0 = 1/(2 pi)
 * (n1 = 2) the lines j/L give S0 O0^2 L sum_{j<=J} 1/j^2 with
 * sum 1/j^2 = pi^2/6 - 1/(J + 1/2) + O(J^-3), J = floor(O0 L); above O0 the
 * lines are dense and the power law's integral (n2 = 1.5) is used. */
static void test_road_variance(void)
{
    rc_road r;
    rc_road_from_class("very_good", &r);
    rc_road_synth_options o = rc_road_synth_defaults();
    o.length = 2000;
    rc_road_profile *p;
    CHECK(rc_road_synthesize(&r, &o, &p) == RC_OK, "synthesis");
    double s2 = 0, mean = 0;
    for (int i = 0; i < p->n; i++) mean += p->w[i];
    mean /= p->n;
    for (int i = 0; i < p->n; i++) s2 += (p->w[i] - mean) * (p->w[i] - mean);
    CHECK_NEAR(s2 / p->n, p->variance, 1e-9, 0);
    CHECK_NEAR(mean, 0, 0, 1e-12);
    double O0 = 1 / (2 * M_PI), L = p->length, b = p->omega_max;
    double S0 = rc_road_psd_cycle(&r, O0);
    double J = floor(O0 * L), Oj = (J + 0.5) / L;
    double low = S0 * O0 * O0 * L * (M_PI * M_PI / 6 - 1 / (J + 0.5));
    double high = S0 * pow(O0, 1.5) * 2 * (1 / sqrt(Oj) - 1 / sqrt(b + 0.5 / L));
    CHECK_NEAR(p->variance, low + high, 0.01, 0);
    rc_road_profile_destroy(p);
}

/* Welch estimate of the profile (distance as "time", fs = 1/ds) against the
 * target in octave bands 0.0625-4 cycle/m: 64 m segments (bin 1/64 cycle/m),
 * band means within 15 % (about 3 standard errors of the lowest band). */
static void test_road_welch(void)
{
    rc_road r;
    rc_road_from_class("average", &r);
    rc_road_synth_options o = rc_road_synth_defaults();
    o.length = 4000;
    o.seed = 7;
    rc_road_profile *p;
    CHECK(rc_road_synthesize(&r, &o, &p) == RC_OK, "synthesis");
    int nseg = (int)(64 / p->ds);
    double *psd = malloc(sizeof(double) * (size_t)(nseg / 2 + 1));
    int segs = rc_welch(p->w, p->n, 1 / p->ds, nseg, nseg / 2, psd);
    CHECK(segs > 100, "segments %d", segs);
    double dO = 1 / (nseg * p->ds);
    for (double lo = 0.0625; lo < 4; lo *= 2) {
        double est = 0, want = 0;
        int k = 0;
        for (int i = (int)ceil(lo / dO); i * dO < 2 * lo; i++, k++) {
            est += psd[i];
            want += rc_road_psd_cycle(&r, i * dO);
        }
        CHECK_NEAR(est / k, want / k, 0.15, 0);
    }
    free(psd);
    rc_road_profile_destroy(p);
}

/* Same seed: identical profile; another seed: a different one. The slope
 * returned by the evaluator is the derivative of its elevation (central
 * difference, 1e-6 relative). */
static void test_road_seed(void)
{
    rc_road r;
    rc_road_from_class("good", &r);
    rc_road_synth_options o = rc_road_synth_defaults();
    o.length = 300;
    rc_road_profile *a, *b, *c;
    rc_road_synthesize(&r, &o, &a);
    rc_road_synthesize(&r, &o, &b);
    o.seed = 2;
    rc_road_synthesize(&r, &o, &c);
    CHECK(a->n == b->n && !memcmp(a->w, b->w, sizeof(double) * (size_t)a->n), "same seed");
    CHECK(memcmp(a->w, c->w, sizeof(double) * (size_t)a->n) != 0, "other seed");
    for (double s = 1.013; s < 20; s += 1.37) {
        double w1, w2, w, sl, d;
        rc_road_profile_eval(a, s + 1e-6, &w1, &d);
        rc_road_profile_eval(a, s - 1e-6, &w2, &d);
        rc_road_profile_eval(a, s, &w, &sl);
        CHECK_NEAR(sl, (w1 - w2) / 2e-6, 1e-4, 1e-8);
    }
    double w0, s0;
    rc_road_profile_eval(a, 3 * a->ds, &w0, &s0);
    CHECK_NEAR(w0, a->w[3], 0, 1e-15); /* interpolating */
    rc_road_profile_destroy(a);
    rc_road_profile_destroy(b);
    rc_road_profile_destroy(c);
}

/* Digital ISO weightings against the analogue ones of weighting.c at the ISO
 * 2631-1 Table 3 frequencies, fs = 400 Hz: within 1 % in magnitude. */
static void test_iir(void)
{
    const double f[] = { 0.5, 1, 2, 4, 5, 6.3, 8, 10, 16 };
    rc_weighting w[] = { RC_WK, RC_WD };
    for (int k = 0; k < 2; k++) {
        rc_iir d = rc_weighting_iir(w[k], 400);
        for (size_t i = 0; i < sizeof f / sizeof *f; i++)
            CHECK_NEAR(cabs(rc_iir_response(&d, 400, f[i])), rc_weighting_mag(w[k], f[i]), 0.01, 0);
    }
    /* the filter realises its response: a 4 Hz sine through Wk comes out scaled by |Wk(4)| */
    int n = 8000;
    double *x = malloc(sizeof(double) * (size_t)n);
    for (int i = 0; i < n; i++) x[i] = sin(2 * M_PI * 4 * i / 400.0);
    rc_iir d = rc_weighting_iir(RC_WK, 400);
    rc_iir_filter(&d, x, x, n);
    double s2 = 0;
    for (int i = n / 2; i < n; i++) s2 += x[i] * x[i];
    CHECK_NEAR(sqrt(2 * s2 / (n / 2)), cabs(rc_iir_response(&d, 400, 4)), 1e-3, 0);
    free(x);
}

/* Welch of a sine of amplitude A plus nothing: the PSD integrates to A^2/2
 * (Parseval with the Hann window's noise bandwidth), peak at its bin. */
static void test_welch_sine(void)
{
    int n = 40000, nseg = 1600;
    double fs = 400, A = 0.3, f0 = 5.0;
    double *x = malloc(sizeof(double) * (size_t)n), *psd = malloc(sizeof(double) * (size_t)(nseg / 2 + 1));
    for (int i = 0; i < n; i++) x[i] = A * sin(2 * M_PI * f0 * i / fs);
    rc_welch(x, n, fs, nseg, nseg / 2, psd);
    double s = 0;
    for (int i = 0; i <= nseg / 2; i++) s += psd[i] * fs / nseg;
    CHECK_NEAR(s, A * A / 2, 1e-6, 0);
    int imax = 0;
    for (int i = 0; i <= nseg / 2; i++) if (psd[i] > psd[imax]) imax = i;
    CHECK_NEAR(imax * fs / nseg, f0, 0, 1e-9);
    free(x);
    free(psd);
}

/* Speed history for the mean-speed mission (beta 4, 4 on 5-35 m/s), 60 s at
 * 2 m/s^2: |a| <= 2, the time spent follows the density (KS distance of
 * 0.1 s samples below 0.03: only the tails, where the bound forbids
 * lingering, carry more time than the density), the sweep lasts 60 s. */
static void test_speed_history(void)
{
    rc_speed_density d = { .kind = RC_SPEED_BETA, .vmin = 5, .vmax = 35, .a = 4, .b = 4 };
    rc_speed_history *h;
    CHECK(rc_speed_history_create(&d, 60, 3, 2, 1, &h) == RC_OK, "history");
    CHECK_NEAR(h->t[h->n - 1], 63, 1e-9, 0);
    double amax = 0;
    int n = 600;
    double *v = malloc(sizeof(double) * (size_t)n);
    for (int i = 0; i < n; i++) {
        double a;
        rc_speed_history_eval(h, 3 + (i + 0.5) * 0.1, &v[i], &a);
        amax = fmax(amax, fabs(a));
    }
    CHECK(amax <= 2 + 1e-9, "acceleration %g", amax);
    /* KS against the beta CDF by Simpson integration of the pdf */
    double ks = 0;
    for (int i = 0; i < n; i++) {
        int below = 0;
        for (int j = 0; j < n; j++) below += v[j] <= v[i];
        double F = 0, dv = (v[i] - 5) / 200;
        for (int k = 0; k < 200; k++) {
            double a = 5 + k * dv;
            F += dv / 6 * (rc_speed_pdf(&d, a) + 4 * rc_speed_pdf(&d, a + dv / 2) + rc_speed_pdf(&d, a + dv));
        }
        ks = fmax(ks, fabs(F - (double)below / n));
    }
    CHECK(ks < 0.03, "KS distance %g", ks);
    /* too short for the bound: 30 m/s at 2 m/s^2 needs 15 s */
    rc_speed_history *bad;
    CHECK(rc_speed_history_create(&d, 10, 0, 2, 1, &bad) == RC_ERR_INPUT, "too short");
    free(v);
    rc_speed_history_destroy(h);
}

int main(void)
{
    test_road_variance();
    test_road_welch();
    test_road_seed();
    test_iir();
    test_welch_sine();
    test_speed_history();
    return CHECK_DONE();
}
