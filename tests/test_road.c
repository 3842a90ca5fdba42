/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Road PSDs from first principles (conventions.md, Road): G(n) per cycle/m,
 * the paper's Table 2 at Omega0 = 1/(2 pi) cycle/m and ISO 8608 at 0.1
 * cycle/m, slopes, continuity, eq. 19 read per Hz against the paper's Fig. 5
 * axes, the same variance in the spatial, wavenumber and temporal forms, and
 * the variance of a profile synthesised with FFTW. Every expected value is
 * computed here from the definitions, not taken from an earlier run. */
#include <complex.h>
#include <math.h>

#include <fftw3.h>
#include <gsl/gsl_rng.h>

#include "check.h"
#include "ridecomfort/road.h"

static const double OMEGA0 = 1 / (2 * M_PI); /* cycle/m: k0 = 1 rad/m (paper eq. 18) */

/* closed form of int_a^b S0 (n/n0)^-w dn for one exponent w != 1 */
static double power_integral(double S0, double n0, double w, double a, double b)
{
    return S0 * pow(n0, w) * (pow(b, 1 - w) - pow(a, 1 - w)) / (1 - w);
}

/* closed form of int_a^b G(n) dn for the paper's two-slope road (2 below n0, 1.5 above) */
static double paper_variance(double S0, double a, double b)
{
    if (b <= OMEGA0) return power_integral(S0, OMEGA0, 2, a, b);
    if (a >= OMEGA0) return power_integral(S0, OMEGA0, 1.5, a, b);
    return power_integral(S0, OMEGA0, 2, a, OMEGA0) + power_integral(S0, OMEGA0, 1.5, OMEGA0, b);
}

static double loglog_slope(const rc_road *r, double n)
{
    return log(rc_road_spatial_psd(r, 1.01 * n) / rc_road_spatial_psd(r, n)) / log(1.01);
}

static void test_classes(void)
{
    rc_road r;
    static const char *const paper[] = { "very_good", "good", "average", "poor", "very_poor" };
    for (int i = 0; i < 5; i++) {
        CHECK(rc_road_from_class(paper[i], &r) == RC_OK, "%s", paper[i]);
        double table2 = 4e-6 * pow(4, i); /* Table 2: 4, 16, 64, 256, 1024 e-6 m^3 at Omega0 */
        CHECK_NEAR(rc_road_spatial_psd(&r, OMEGA0), table2, 1e-12, 0);
        CHECK_NEAR(rc_road_reference_level(&r), table2, 1e-12, 0);
        CHECK_NEAR(rc_road_wavenumber_psd(&r, 1.0), table2 / (2 * M_PI), 1e-12, 0); /* per rad/m at k0 */
    }
    /* ISO 8608 class centres 16e-6 * 4^i m^3 at n0 = 0.1 cycle/m, slope -2 */
    const char *iso = "ABCDEFGH";
    for (int i = 0; i < 8; i++) {
        char name[2] = { iso[i], 0 };
        CHECK(rc_road_from_class(name, &r) == RC_OK, "%s", name);
        double Gd = 16e-6 * pow(4, i);
        CHECK_NEAR(rc_road_spatial_psd(&r, 0.1), Gd, 1e-12, 0);
        CHECK_NEAR(rc_road_spatial_psd(&r, 0.2), Gd / 4, 1e-12, 0);
        /* I0 reference level: Gd (Omega0 / 0.1)^-2 = Gd (0.2 pi)^2 */
        CHECK_NEAR(rc_road_reference_level(&r), Gd * 0.04 * M_PI * M_PI, 1e-12, 0);
    }
    /* the paper's "average" road is ISO 8608 class C ("average"): its G at
     * 0.1 cycle/m, 64e-6 (0.1/Omega0)^-2 = 162e-6 m^3, lies in class C's
     * band [128e-6, 512e-6) m^3 (ISO 8608 class limits: half and twice the
     * class centre 256e-6) */
    rc_road_from_class("average", &r);
    double G01 = rc_road_spatial_psd(&r, 0.1);
    CHECK(G01 >= 128e-6 && G01 < 512e-6, "average road in ISO class C, G(0.1) = %g", G01);
    CHECK(rc_road_from_class("I", &r) == RC_ERR_INPUT, "class I does not exist");
    CHECK(rc_road_from_class("medium", &r) == RC_ERR_INPUT, "unknown name");
    CHECK(rc_road_from_class("AB", &r) == RC_ERR_INPUT, "two letters");
}

static void test_slopes(void)
{
    rc_road r;
    rc_road_from_class("average", &r);
    CHECK_NEAR(r.n0, OMEGA0, 1e-15, 0);
    /* eq. 18: log-log slope -2 below Omega0 and -1.5 above */
    CHECK_NEAR(loglog_slope(&r, 0.01), -2, 1e-12, 0);
    CHECK_NEAR(loglog_slope(&r, 0.1), -2, 1e-12, 0);
    CHECK_NEAR(loglog_slope(&r, 0.5), -1.5, 1e-12, 0);
    CHECK_NEAR(loglog_slope(&r, 5), -1.5, 1e-12, 0);
    /* continuous at Omega0: both sides within (1e-9)^2 relative of S0 */
    CHECK_NEAR(rc_road_spatial_psd(&r, OMEGA0 * (1 - 1e-9)), 64e-6, 3e-9, 0);
    CHECK_NEAR(rc_road_spatial_psd(&r, OMEGA0 * (1 + 1e-9)), 64e-6, 3e-9, 0);
    CHECK_NEAR(rc_road_spatial_psd(&r, 0), 0, 0, 0);
    rc_road_from_class("C", &r);
    CHECK_NEAR(loglog_slope(&r, 0.01), -2, 1e-12, 0);
    CHECK_NEAR(loglog_slope(&r, 3), -2, 1e-12, 0);
}

/* eq. 19 read per Hz: G(f, V) = (S0 / V) (V k0 / omega)^n, k0 = 1 rad/m */
static void test_temporal(void)
{
    rc_road r;
    rc_road_from_class("average", &r);
    const double fs[] = { 0.1, 1, 3, 7.5, 20 }, Vs[] = { 5, 20, 35 };
    for (int i = 0; i < 5; i++)
        for (int j = 0; j < 3; j++) {
            double f = fs[i], V = Vs[j], w = 2 * M_PI * f, n = w / V <= 1 ? 2 : 1.5;
            CHECK_NEAR(rc_road_psd_hz(&r, f, V), 64e-6 / V * pow(V / w, n), 1e-12, 0);
        }
    /* paper Fig. 5 (average road, 0.1-20 Hz, 5-35 m/s) has axes 1e-7 to 1e-2 m^2/Hz:
     * the largest value (0.1 Hz, 35 m/s) is 5.7e-3 and the smallest (20 Hz,
     * 5 m/s) is 1.0e-7; the per-rad/m reading (2 pi larger) would pass 1e-2 */
    double top = rc_road_psd_hz(&r, 0.1, 35), bottom = rc_road_psd_hz(&r, 20, 5);
    CHECK(top > 1e-3 && top < 1e-2 && 2 * M_PI * top > 1e-2, "Fig. 5 top %g", top);
    CHECK(bottom > 1e-7 && bottom < 1e-6, "Fig. 5 bottom %g", bottom);
    /* grows with speed (Fig. 5): at 1 Hz the n = 2 branch holds above 2 pi m/s, G ∝ V */
    CHECK_NEAR(rc_road_psd_hz(&r, 1, 35) / rc_road_psd_hz(&r, 1, 20), 35.0 / 20, 1e-12, 0);
    CHECK_NEAR(rc_road_psd_hz(&r, 0, 20), 0, 0, 0);
    CHECK_NEAR(rc_road_psd_hz(&r, -1, 20), 0, 0, 0);
}

/* The same variance in the three forms: int G(n) dn (closed form), int S(k) dk
 * over k = 2 pi n, int G(f, V) df over f = V n (midpoint rule, 2e5 points
 * per decade-ish: error below 1e-8 relative). */
static void test_variance_forms(void)
{
    rc_road r;
    rc_road_from_class("poor", &r);
    const double a = 0.02, b = 4, V = 17;
    double exact = paper_variance(256e-6, a, b);
    int N = 400000;
    double sk = 0, sf = 0, la = log(a), lb = log(b);
    for (int i = 0; i < N; i++) { /* midpoint in log n */
        double u = la + (i + 0.5) * (lb - la) / N, n = exp(u), dn = n * (lb - la) / N;
        sk += rc_road_wavenumber_psd(&r, 2 * M_PI * n) * 2 * M_PI * dn;
        sf += rc_road_psd_hz(&r, V * n, V) * V * dn;
    }
    CHECK_NEAR(sk, exact, 1e-8, 0);
    CHECK_NEAR(sf, exact, 1e-8, 0);
}

/* A profile synthesised in space by FFTW from G(n) (cosines of amplitude
 * sqrt(2 G(n_j) dn) with random phases, dn = 1/L) has the variance of the
 * PSD's integral over the band. The sum of the squared amplitudes is a
 * midpoint rule of int G dn over [(j1 - 1/2) dn, (j2 + 1/2) dn], relative
 * error about (dn / n_lo)^2 / 24 = 5e-6 here; the rest is rounding. */
static void test_synthesis(void)
{
    rc_road r;
    rc_road_from_class("average", &r);
    const int N = 1 << 17;
    const double L = 4096, dn = 1 / L; /* 4 km of road, 3.1 cm spacing: Nyquist 16 cycle/m */
    const int j1 = 100, j2 = 40960;    /* 0.024 to 10 cycle/m */
    fftw_complex *X = fftw_malloc(sizeof(fftw_complex) * (N / 2 + 1));
    double *z = fftw_malloc(sizeof(double) * N);
    fftw_plan plan = fftw_plan_dft_c2r_1d(N, X, z, FFTW_ESTIMATE);
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 2006);
    for (int j = 0; j <= N / 2; j++) {
        double amp = j >= j1 && j <= j2 ? sqrt(2 * rc_road_spatial_psd(&r, j * dn) * dn) : 0;
        /* c2r sums X_j e^{i..} + conj: a cosine of amplitude amp needs X_j = amp/2 e^{i phi} */
        X[j] = 0.5 * amp * cexp(I * 2 * M_PI * gsl_rng_uniform(rng));
    }
    fftw_execute(plan);
    double mean = 0, var = 0;
    for (int i = 0; i < N; i++) mean += z[i] / N;
    for (int i = 0; i < N; i++) var += (z[i] - mean) * (z[i] - mean) / N;
    double exact = paper_variance(64e-6, (j1 - 0.5) * dn, (j2 + 0.5) * dn);
    CHECK_NEAR(var, exact, 2e-5, 0);
    /* the rms is of order 1 cm for an average road over 0.024-10 cycle/m */
    CHECK(sqrt(var) > 3e-3 && sqrt(var) < 3e-2, "rms %g m", sqrt(var));
    fftw_destroy_plan(plan);
    fftw_free(X);
    fftw_free(z);
    gsl_rng_free(rng);
}

int main(void)
{
    test_classes();
    test_slopes();
    test_temporal();
    test_variance_forms();
    test_synthesis();
    return CHECK_DONE();
}
