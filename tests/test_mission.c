/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Missions: speed densities, the weights w_a, w_r, w_i against a direct
 * adaptive quadrature of eq. 22, their wheelbase series, the ideal
 * symmetric vehicle of eq. 14-17, and Parseval with a synthesised road. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <fftw3.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_randist.h>

#include "check.h"
#include "ridecomfort/ridecomfort.h"
#include "ridecomfort/comfort.h"

static rc_mission load_mission(const char *rel)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", RC_SOURCE_DIR, rel);
    rc_mission m;
    rc_diag_list d = { 0 };
    rc_status st = rc_config_load_mission(path, &m, &d);
    for (size_t i = 0; i < d.n; i++) fprintf(stderr, "%s\n", rc_diag_format(&d, i));
    CHECK(st == RC_OK, "%s", rel);
    rc_diag_list_clear(&d);
    return m;
}

/* ---- direct quadrature of eq. 22 ---- */
typedef struct {
    const rc_mission *m;
    double f, p;
    double complex hf, hr;
} integrand_ctx;

static double integrand(double V, void *params)
{
    const integrand_ctx *c = params;
    double complex h = c->hf + c->hr * cexp(-I * 2 * M_PI * c->f * c->p / V);
    return creal(h * conj(h)) * rc_road_psd_hz(&c->m->road, c->f, V) * rc_speed_pdf(&c->m->speed, V);
}

static double direct_mean(const rc_mission *m, double f, double p, double complex hf, double complex hr)
{
    integrand_ctx c = { m, f, p, hf, hr };
    gsl_function fn = { integrand, &c };
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(2000);
    double pts[3 + RC_MAX_BINS], res, err;
    size_t np = 0;
    pts[np++] = m->speed.vmin;
    double corner = f / m->road.n0; /* V where f / V = n0 */
    if (m->speed.kind == RC_SPEED_HISTOGRAM)
        for (int i = 1; i < m->speed.n_bins; i++) pts[np++] = m->speed.edges[i];
    if (corner > m->speed.vmin && corner < m->speed.vmax) {
        size_t i = np;
        while (i > 1 && pts[i - 1] > corner) { pts[i] = pts[i - 1]; i--; }
        pts[i] = corner;
        np++;
    }
    pts[np++] = m->speed.vmax;
    gsl_integration_qagp(&fn, pts, np, 0, 1e-12, 2000, w, &res, &err);
    gsl_integration_workspace_free(w);
    return res;
}

static void test_weights_vs_direct(void)
{
    static const char *const files[] = { "vehicles/missions/uniform.yaml", "vehicles/missions/mean-speed.yaml",
                                         "vehicles/missions/main-road.yaml", "vehicles/missions/urban.yaml",
                                         "tests/data/missions/histogram.yaml" };
    static const double freqs[] = { 0.5, 2, 3.3, 7.05, 13.2, 19.95 };
    /* arbitrary front/rear FRF values with a phase difference */
    const double complex hf = 300 * cexp(I * 0.7), hr = 450 * cexp(-I * 2.1);
    rc_grid g = { 401, 0.05 };
    double wa[401];
    double complex w[401];
    for (size_t k = 0; k < sizeof files / sizeof *files; k++) {
        rc_mission m = load_mission(files[k]);
        rc_mission_weights *mw;
        CHECK(rc_mission_weights_create(&m, g, 1.3, &mw) == RC_OK, "weights");
        rc_mission_weights_eval(mw, 1.3, wa, w);
        for (size_t j = 0; j < sizeof freqs / sizeof *freqs; j++) {
            int i = (int)lround(freqs[j] / g.df);
            double complex hfi = hf, hri = hr;
            double psd;
            rc_mean_psd(1, &hfi, &hri, &wa[i], &w[i], &psd, NULL);
            double want = direct_mean(&m, i * g.df, 1.3, hf, hr);
            if (fabs(psd - want) > 1e-8 * fabs(want))
                fprintf(stderr, "%s at %g Hz: ", files[k], i * g.df);
            CHECK_NEAR(psd, want, 1e-8, 0);
        }
        /* the wheelbase series: weights at p = 1.33 from moments at 1.30
         * equal weights computed at 1.33 directly */
        rc_mission_weights *mw2;
        double wa2[401];
        double complex w2[401], w3[401];
        rc_mission_weights_create(&m, g, 1.33, &mw2);
        rc_mission_weights_eval(mw2, 1.33, wa2, w2);
        rc_mission_weights_eval(mw, 1.33, wa, w3);
        double worst = 0;
        for (int i = 0; i < g.n; i++) worst = fmax(worst, cabs(w3[i] - w2[i]) / fmax(wa2[i], 1e-300));
        CHECK(worst < 1e-9, "%s: wheelbase series error %g", files[k], worst);
        /* and inside the series' range (2 pi f_max |dp| / v_min = 0.50 at
         * dp = 0.02, f_max = 20 Hz, v_min = 5 m/s), without recomputing: the
         * series' remainder is 0.5^12/12! = 5e-12 of wa (mission.h); the
         * quadratures at 1.30 and 1.32 differ by up to 1.7e-10 of wa (their
         * panels follow the wheelbase), hence the 1e-9 of the check above
         * (a 4-term series fails it by 1e-7) */
        rc_mission_weights *mw4;
        double wa4[401];
        double complex w4[401];
        CHECK(rc_mission_weights_covers(mw, 1.32), "%s: the series covers dp = 0.02", files[k]);
        rc_mission_weights_create(&m, g, 1.32, &mw4);
        rc_mission_weights_eval(mw4, 1.32, wa4, w4);
        rc_mission_weights_eval(mw, 1.32, wa, w3);
        worst = 0;
        for (int i = 0; i < g.n; i++) worst = fmax(worst, cabs(w3[i] - w4[i]) / fmax(wa4[i], 1e-300));
        CHECK(worst < 1e-9, "%s: wheelbase series error %g at dp = 0.02", files[k], worst);
        rc_mission_weights_destroy(mw4);
        rc_mission_weights_destroy(mw);
        rc_mission_weights_destroy(mw2);
    }
}

static void test_densities(void)
{
    rc_mission u = load_mission("vehicles/missions/uniform.yaml");
    rc_mission b = load_mission("vehicles/missions/mean-speed.yaml");
    rc_mission mr = load_mission("vehicles/missions/main-road.yaml");
    rc_mission ur = load_mission("vehicles/missions/urban.yaml");
    /* beta mean Vmin + (Vmax - Vmin) a / (a + b): 20, 20, 25.99, 14.01 m/s (paper: 20, 26, 14) */
    CHECK_NEAR(rc_speed_mean(&u.speed), 20, 1e-14, 0);
    CHECK_NEAR(rc_speed_mean(&b.speed), 20, 1e-14, 0);
    CHECK_NEAR(rc_speed_mean(&mr.speed), 5 + 30 * 4.59 / 6.56, 1e-14, 0);
    CHECK_NEAR(rc_speed_mean(&ur.speed), 5 + 30 * 1.97 / 6.56, 1e-14, 0);
    /* uniform density 1/30; beta(4,4) at the centre: 0.5^6 / B(4,4) / 30 = 0.015625 * 140 / 30 */
    CHECK_NEAR(rc_speed_pdf(&u.speed, 12.3), 1.0 / 30, 1e-14, 0);
    CHECK_NEAR(rc_speed_pdf(&b.speed, 20), 0.015625 * 140 / 30, 1e-12, 0);
    /* the quadrature nodes integrate the density to 1 and give the mean */
    double v[RC_MAX_SPEED_NODES], w[RC_MAX_SPEED_NODES];
    const rc_mission *all[4] = { &u, &b, &mr, &ur };
    for (int k = 0; k < 4; k++) {
        int n = rc_speed_nodes(all[k], 3.3, 1.3, v, w);
        double s0 = 0, s1 = 0;
        for (int j = 0; j < n; j++) { s0 += w[j]; s1 += w[j] * v[j]; }
        CHECK_NEAR(s0, 1, 1e-10, 0);
        CHECK_NEAR(s1, rc_speed_mean(&all[k]->speed), 1e-10, 0);
    }
    /* beta by mean and standard deviation gives back a and b */
    rc_mission ms = load_mission("tests/data/missions/mean-std.yaml");
    CHECK_NEAR(ms.speed.a, 4.59, 1e-9, 0);
    CHECK_NEAR(ms.speed.b, 1.97, 1e-9, 0);
    /* histogram: weights 1, 2, 1 on [5, 15, 25, 35] -> densities 0.025, 0.05, 0.025 per m/s */
    rc_mission h = load_mission("tests/data/missions/histogram.yaml");
    CHECK_NEAR(rc_speed_pdf(&h.speed, 10), 0.025, 1e-14, 0);
    CHECK_NEAR(rc_speed_pdf(&h.speed, 20), 0.05, 1e-14, 0);
    CHECK_NEAR(rc_speed_mean(&h.speed), 20, 1e-14, 0);
    /* CSV speed log: 10 samples, 5 bins of 2 m/s on 10-20 m/s, counts 1, 2, 3, 2, 2 */
    rc_mission lg = load_mission("tests/data/missions/log.yaml");
    CHECK(lg.speed.kind == RC_SPEED_HISTOGRAM && lg.speed.n_bins == 5, "log histogram");
    static const double counts[5] = { 1, 2, 3, 2, 2 };
    for (int i = 0; i < 5; i++) CHECK_NEAR(lg.speed.density[i], counts[i] / (10 * 2.0), 1e-14, 0);
    CHECK(!strcmp(lg.name, "log"), "name defaults to the file stem, got %s", lg.name);
    CHECK_NEAR(lg.road.S0, 256e-6, 1e-12, 0); /* ISO 8608 class C centre, m^3 at n0 = 0.1 cycle/m */
    /* explicit road: S0 in m^3 at n0 = 1/(2 pi) cycle/m by default, the same PSD as "average" */
    rc_mission ex = load_mission("tests/data/missions/explicit-road.yaml");
    rc_road avg;
    rc_road_from_class("average", &avg);
    CHECK_NEAR(ex.road.n0, 1 / (2 * M_PI), 1e-15, 0);
    for (double f = 0.25; f < 30; f *= 1.7)
        CHECK_NEAR(rc_road_psd_hz(&ex.road, f, 13), rc_road_psd_hz(&avg, f, 13), 1e-15, 0);
}

/* Eq. 14-17: front and rear inputs opposite in x and equal in z. */
static void test_ideal_symmetric(void)
{
    enum { N = 401 };
    double df = 0.05, p = 1.3, V = 13; /* modulation V/p = 10 Hz */
    double complex hx[N], mhx[N], hz[N];
    double gx[N], gz[N];
    rc_road r;
    rc_road_from_class("average", &r);
    for (int i = 0; i < N; i++) {
        double f = i * df;
        hx[i] = (50 + 10 * f) * cexp(I * 0.3 * f);
        mhx[i] = -hx[i];
        hz[i] = (400 - 15 * f) * cexp(-I * 0.2 * f);
    }
    rc_speed_psd(N, df, hx, mhx, p, V, &r, gx);
    rc_speed_psd(N, df, hz, hz, p, V, &r, gz);
    for (int i = 1; i < N; i++) {
        double f = i * df, w = 2 * M_PI * f, G = rc_road_psd_hz(&r, f, V);
        double ax = cabs(hx[i]) * cabs(hx[i]) * 2 * (1 - cos(p * w / V)) * G; /* eq. 16 squared */
        double az = cabs(hz[i]) * cabs(hz[i]) * 2 * (1 + cos(p * w / V)) * G; /* eq. 17 squared */
        double scale = 4 * G * (cabs(hx[i]) * cabs(hx[i]) + cabs(hz[i]) * cabs(hz[i]));
        CHECK_NEAR(gx[i], ax, 0, 1e-12 * scale);
        CHECK_NEAR(gz[i], az, 0, 1e-12 * scale);
    }
    /* horizontal response vanishes at f = V/p = 10 Hz, vertical at V/(2p) = 5 Hz */
    CHECK_NEAR(gx[200], 0, 0, 1e-20);
    CHECK_NEAR(gz[100], 0, 0, 1e-20);
    CHECK(gx[100] > 0 && gz[200] > 0, "maxima of one are minima of the other");
    /* mission mean: with Hf = Hr = Hz, eq. 24 gives |Hz|^2 (2 wa + 2 wr) */
    rc_mission m = load_mission("vehicles/missions/mean-speed.yaml");
    rc_grid g = { N, df };
    rc_mission_weights *mw;
    double wa[N], psd[N];
    double complex w[N];
    rc_mission_weights_create(&m, g, p, &mw);
    rc_mission_weights_eval(mw, p, wa, w);
    rc_mean_psd(N, hz, hz, wa, w, psd, NULL);
    for (int i = 1; i < N; i++)
        CHECK_NEAR(psd[i], cabs(hz[i]) * cabs(hz[i]) * 2 * (wa[i] + creal(w[i])), 1e-10, 1e-14);
    rc_mission_weights_destroy(mw);
}

/* Parseval: a road synthesised in space from S(k) (random phases, inverse
 * FFT), travelled at speed V and passed through an FRF, has the time-domain
 * variance that the PSD route gives: int |H|^2 G(f, V) df. */
static void test_parseval(void)
{
    rc_road r;
    rc_road_from_class("average", &r);
    const double V = 15, L = 2048, dk = 2 * M_PI / L; /* 2 km of road */
    const int N = 1 << 16;                          /* 3.1 cm spacing */
    const double m = 100, k = 1e4, c = 400;
    fftw_complex *X = fftw_malloc(sizeof(fftw_complex) * (N / 2 + 1));
    double *x = fftw_malloc(sizeof(double) * N);
    fftw_plan plan = fftw_plan_dft_c2r_1d(N, X, x, FFTW_ESTIMATE);
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 12345);
    /* band 0.5-20 Hz at 15 m/s: k from 2 pi 0.5 / 15 to 2 pi 20 / 15 */
    double f_lo = 0.5, f_hi = 20, var_psd = 0;
    for (int j = 0; j <= N / 2; j++) {
        double kj = j * dk, f = kj * V / (2 * M_PI);
        double complex a = 0;
        if (f >= f_lo && f <= f_hi) {
            double w = 2 * M_PI * f;
            double complex H = -w * w * (k + I * w * c) / (k - m * w * w + I * w * c);
            double amp = sqrt(2 * rc_road_wavenumber_psd(&r, kj) * dk); /* cosine amplitude, S per rad/m */
            a = 0.5 * amp * H * cexp(I * 2 * M_PI * gsl_rng_uniform(rng));
        }
        X[j] = a; /* fftw_complex is double _Complex after <complex.h> */
    }
    fftw_execute(plan);
    double mean = 0, var = 0;
    for (int i = 0; i < N; i++) mean += x[i] / N;
    for (int i = 0; i < N; i++) var += (x[i] - mean) * (x[i] - mean) / N;
    /* PSD route on a fine grid: int |H|^2 G(f, V) df over the same band */
    int nf = 200000;
    double dfq = (f_hi - f_lo) / nf;
    for (int i = 0; i < nf; i++) {
        double f = f_lo + (i + 0.5) * dfq, w = 2 * M_PI * f;
        double complex H = -w * w * (k + I * w * c) / (k - m * w * w + I * w * c);
        var_psd += creal(H * conj(H)) * rc_road_psd_hz(&r, f, V) * dfq;
    }
    /* the synthesis is a Riemann sum with dk = 2 pi / 2048 m: 1e-3 relative */
    CHECK_NEAR(var, var_psd, 1e-3, 0);
    fftw_destroy_plan(plan);
    fftw_free(X);
    fftw_free(x);
    gsl_rng_free(rng);
}

int main(void)
{
    test_densities();
    test_weights_vs_direct();
    test_ideal_symmetric();
    test_parseval();
    return CHECK_DONE();
}
