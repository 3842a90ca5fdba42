/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Time-domain simulation of the non-linear model against the linear theory. */
#include <complex.h>
#include <stdbool.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "check.h"
#include "ridecomfort/ridecomfort.h"
#include "ridecomfort/frf.h"
#include "ridecomfort/ride.h"

/* RC_TEST_SIM_SECONDS=S (set only by `meson test --setup valgrind`, where the
 * 46 s of integration take about an hour under memcheck): every ride of the
 * statistical tests (rc_ride: Welch PSDs, speed control, replay, friction and
 * stop journeys) longer than S s is cut to S s of record, the same code paths
 * on a shorter journey. The checks of a statistic whose tolerance was set for
 * the long record (PSD ratios, Monte Carlo error, KS, the asymmetric damper's
 * mean shift, the stop's peak-penetration ratio) are then
 * counted and not applied (STAT); every other check is. The normal suite runs
 * the full durations and applies every check. */
static double short_s;
static int stat_skipped;

static double ride_s(double d)
{
    return short_s > 0 && d > short_s ? short_s : d;
}

#define STAT(check) do { if (short_s > 0) stat_skipped++; else { check; } } while (0)

static rc_model *load(const char *name, rc_vehicle *v)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", RC_SOURCE_DIR, name);
    rc_diag_list dl;
    memset(&dl, 0, sizeof dl);
    if (rc_config_load_vehicle(path, v, &dl) != RC_OK) { fprintf(stderr, "cannot load %s\n", path); exit(1); }
    rc_diag_list_clear(&dl);
    rc_model *m;
    rc_model_create(v, &m);
    return m;
}

/* Sum of a PSD over the Welch bins in [lo, hi) Hz; axis a (0 x, 1 z). */
static double band(const rc_ride_result *r, int a, double lo, double hi, bool sim)
{
    double s = 0;
    int o = a ? r->saddle_z : r->saddle_x;
    for (int i = 0; i < r->n_f; i++) {
        double f = i * r->df;
        if (f >= lo && f < hi) s += sim ? r->welch[o * r->n_f + i] : r->fd_psd[a * r->n_f + i];
    }
    return s;
}

/* Expected value of the Welch estimate (Hann, r->segments' length) of a
 * stationary signal whose one-sided PSD is the frequency-domain mission mean
 * on its fine grid (0.05 Hz): E[G_w(f)] = int_0^inf G(f') [K(f - f') +
 * K(f + f')] df', K(d) = |W(d)|^2 / (fs sum w^2), W the window's DTFT
 * (Bendat & Piersol, Random Data, 4th ed., section 11.5.2: the estimate is
 * the true spectrum smoothed by the window's spectral window). Where the PSD
 * rises steeply (saddle x from 1 Hz to the pitch resonance) the smoothing
 * alone lifts the estimate by 10-15 % above the PSD's own value. Fills
 * e[a * r->n_f + i] for the Welch bins, axis a (0 x, 1 z). */
static void expected_welch(const rc_ride_result *r, double *e)
{
    const rc_results *fd = r->fd;
    int nseg = (int)floor(r->sim->sample_rate / r->df + 0.5), nk = 2 * fd->n_f + r->n_f * 8;
    double fs = r->sim->sample_rate, u = 0, *K = malloc(sizeof(double) * (size_t)nk);
    for (int i = 0; i < nseg; i++) u += pow(0.5 - 0.5 * cos(2 * M_PI * i / nseg), 2);
    for (int m = 0; m < nk; m++) { /* K at offsets m * fd->df, m >= 0 (K is even) */
        double complex W = 0;
        for (int i = 0; i < nseg; i++) W += (0.5 - 0.5 * cos(2 * M_PI * i / nseg)) * cexp(-I * 2 * M_PI * m * fd->df * i / fs);
        K[m] = creal(W * conj(W)) / (fs * u);
    }
    int k = (int)floor(r->df / fd->df + 0.5);
    for (int a = 0; a < 2; a++) {
        const double *G = &fd->missions[0].psd_mean[(size_t)(a ? fd->saddle_z : fd->saddle_x) * fd->n_f];
        for (int i = 0; i < r->n_f; i++) {
            double s = 0;
            for (int j = 0; j < fd->n_f; j++) {
                int dm = abs(i * k - j), sm = i * k + j;
                double w = (j == 0 || j == fd->n_f - 1) ? 0.5 : 1;
                s += w * G[j] * (K[dm] + (sm < nk ? K[sm] : 0)) * fd->df;
            }
            e[a * r->n_f + i] = s;
        }
    }
    free(K);
}

/* Sum of the simulated (sim) or expected Welch PSD over the bins in [lo, hi) Hz; axis a (0 x, 1 z). */
static double band_e(const rc_ride_result *r, const double *e, int a, double lo, double hi, bool sim)
{
    double s = 0;
    int o = a ? r->saddle_z : r->saddle_x;
    for (int i = 0; i < r->n_f; i++) {
        double f = i * r->df;
        if (f >= lo && f < hi) s += sim ? r->welch[o * r->n_f + i] : e[a * r->n_f + i];
    }
    return s;
}

/* Linear vehicle (the scooter with symmetric damping, no friction) at a
 * constant 20 m/s (a uniform density over 19.95-20.05 m/s: the sweep's
 * acceleration is 0.1 m/s over the journey), very good road, wavelengths
 * down to 0.2 m (100 Hz at 20 m/s), 60 s and 240 s, seed 1: the simulated
 * Welch PSDs of the saddle against the frequency-domain mission PSD of the
 * same model linearised at 20 m/s, as the Welch estimator sees it
 * (expected_welch). Measured (seeds 1, 2, 3): PSD summed over 1-15 Hz,
 * simulated / expected, x 1.031, 0.997, 1.036 and z 1.075, 0.960, 1.044 at
 * 60 s; x 1.003, 1.003, 1.001 and z 1.003, 1.004, 0.996 at 240 s; x on
 * 1-2 Hz at 240 s 1.236, 1.179, 1.160 of the frequency-domain PSD itself,
 * 1.114 of the expected Welch (seed 1; rms of the log ratio over 1-15 Hz
 * 0.140 at 60 s, 0.055 at 240 s). Tested, seed 1:
 * - 1-15 Hz within 10 % at 60 s and within 5 % at 240 s, both axes (one bin's
 *   Welch standard error at 240 s, 119 segments: about 0.09; the band's 57
 *   correlated bins average it to about 0.02);
 * - x on 1-2 Hz within 20 % of the expected Welch at 240 s (4 bins: standard
 *   error about 0.05; the 1 Hz bin also leaks the sub-Hz excess of the
 *   simulated surge under speed control, 64 times the linear PSD at 0.25 Hz);
 * - Monte Carlo error: the rms of log(sim / expected) over the 1-15 Hz bins
 *   of both axes shrinks like 1/sqrt(T): 60 s against 240 s a ratio of at
 *   least 1.5 (2 expected);
 * - I from the ISO time-domain filters within 5 % of the frequency-domain I
 *   at 240 s. */
static void test_linear_psd(const rc_model *m)
{
    rc_mission ms = rc_mission_defaults();
    ms.speed.vmin = 19.95;
    ms.speed.vmax = 20.05;
    ms.speed.a = ms.speed.b = 1;
    rc_road_from_class("very_good", &ms.road);
    double rms[2], I_t = 0, I_f = 0;
    const double dur[2] = { 60, 240 }, tol[2] = { 0.10, 0.05 };
    for (int k = 0; k < 2; k++) {
        rc_ride_options o = rc_ride_defaults();
        o.duration = ride_s(dur[k]);
        o.linear_elements = true;
        rc_ride_result *r;
        char why[256];
        rc_status st = rc_ride(m, &ms, &o, &r, why, sizeof why);
        CHECK(st == RC_OK, "ride: %s %s", rc_status_str(st), why);
        if (st != RC_OK) return;
        double *e = malloc(sizeof(double) * 2 * (size_t)r->n_f), s2 = 0, q[2], q12;
        int n = 0;
        expected_welch(r, e);
        for (int i = 0; i < r->n_f; i++) {
            double f = i * r->df;
            if (f < 1 || f >= 15.01) continue;
            for (int a = 0; a < 2; a++) {
                double l = log(r->welch[(a ? r->saddle_z : r->saddle_x) * r->n_f + i] / e[a * r->n_f + i]);
                s2 += l * l;
                n++;
            }
        }
        rms[k] = sqrt(s2 / n);
        for (int a = 0; a < 2; a++) q[a] = band_e(r, e, a, 1, 15.01, true) / band_e(r, e, a, 1, 15.01, false);
        q12 = band_e(r, e, 0, 1, 2, true) / band_e(r, e, 0, 1, 2, false);
        fprintf(stderr, "constant 20 m/s, %g s: 1-15 Hz simulated / expected Welch x %.4f z %.4f, x 1-2 Hz %.4f "
                "(%.4f of the PSD itself), rms log ratio %.4f, I time %.4f frequency %.4f\n", dur[k], q[0], q[1], q12,
                band_e(r, e, 0, 1, 2, true) / band(r, 0, 1, 2, false), rms[k], r->I_time, r->I_frequency);
        STAT(CHECK_NEAR(q[0], 1, tol[k], 0));
        STAT(CHECK_NEAR(q[1], 1, tol[k], 0));
        if (k == 1) STAT(CHECK_NEAR(q12, 1, 0.20, 0));
        I_t = r->I_time;
        I_f = r->I_frequency;
        free(e);
        rc_ride_result_destroy(r);
    }
    STAT(CHECK(rms[0] / rms[1] > 1.5, "Monte Carlo error 60 s %g, 240 s %g", rms[0], rms[1]));
    STAT(CHECK_NEAR(I_t, I_f, 0.05, 0));
}

/* Same seed: byte-identical histories; another seed: different. */
static void test_seed(const rc_model *m)
{
    rc_mission ms = rc_mission_defaults();
    ms.speed.vmin = 15;
    ms.speed.vmax = 20;
    rc_road_from_class("good", &ms.road);
    rc_ride_options o = rc_ride_defaults();
    o.duration = 4;
    o.lead_in = 1;
    o.segment_s = 1;
    o.frequency_domain = false;
    rc_ride_result *a, *b, *c;
    char why[256];
    rc_ride(m, &ms, &o, &a, why, sizeof why);
    rc_ride(m, &ms, &o, &b, why, sizeof why);
    o.seed = 2;
    rc_ride(m, &ms, &o, &c, why, sizeof why);
    size_t bytes = sizeof(double) * (size_t)a->sim->n * (size_t)a->sim->n_out;
    CHECK(!memcmp(a->sim->acc, b->sim->acc, bytes), "same seed");
    CHECK(memcmp(a->sim->acc, c->sim->acc, bytes) != 0, "other seed");
    rc_ride_result_destroy(a);
    rc_ride_result_destroy(b);
    rc_ride_result_destroy(c);
}

typedef struct { double amp, wavelength; } sine_road;

static void sine_eval(const void *ctx, double s, double *w, double *slope)
{
    const sine_road *r = ctx;
    double k = 2 * M_PI / r->wavelength;
    *w = r->amp * sin(k * s);
    *slope = r->amp * k * cos(k * s);
}

static void const_speed(const void *ctx, double t, double *v, double *a)
{
    *v = *(const double *)ctx;
    *a = 0;
}

/* Simulation options for a sine road at constant speed *V: the road starts
 * 3.3 m ahead of the trim's contact points (the same road_start for every sine
 * test), `duration` s. */
static rc_sim_options sine_options(const sine_road *road, const double *V, double duration)
{
    rc_sim_options o = rc_sim_defaults();
    o.duration = duration;
    o.road = sine_eval;
    o.road_ctx = road;
    o.road_start = 3.3;
    o.speed = const_speed;
    o.speed_ctx = V;
    return o;
}

/* A 1 mm sine road of 5 m wavelength at 20 m/s (4 Hz): after 4 s the saddle's
 * vertical acceleration is A Im((H_f e^{i th_f} + H_r e^{i th_r}) e^{i w t}),
 * th the road phase at each wheel's start position, H the linear FRF at the
 * trim (rc_frf): amplitude within 2 %, phase within 0.03 rad, fitted over
 * 20 periods. The same at 12 Hz (1.67 m at 20 m/s), where the front hop acts. */
static void test_sine(const rc_model *m, double wavelength)
{
    double V = 20;
    sine_road road = { 1e-3, wavelength };
    rc_sim_options o = sine_options(&road, &V, 9);
    o.linear_elements = true;
    rc_trim t;
    rc_trim_solve(m, V, &t);
    rc_linear lin;
    rc_linearize(m, &t, RC_LINEARIZE_STEP, &lin);
    rc_frf *frf;
    CHECK(rc_frf_create(&lin, &frf) == RC_OK, "frf");
    double f = V / wavelength, x0[2];
    rc_model_contact_x(m, t.state.q, NULL, x0, NULL);
    /* the simulation starts on the sine: start from the trim and let the
     * transient (slowest mode 30 % damped at 2.7 Hz) die out for 4 s */
    double complex H[2 * RC_FRF_MAX_OUT];
    rc_frf_eval(frf, f, H);
    int zo = -1;
    for (int i = 0; i < lin.n_out; i++) if (!strcmp(lin.out_name[i], "saddle_z")) zo = i;
    double complex Z = road.amp * (H[zo * 2 + 0] * cexp(I * 2 * M_PI * (o.road_start + x0[RC_FRONT]) / wavelength)
                                 + H[zo * 2 + 1] * cexp(I * 2 * M_PI * (o.road_start + x0[RC_REAR]) / wavelength));
    rc_sim_result *r;
    char why[256];
    rc_status st = rc_simulate(m, &o, &r, why, sizeof why);
    CHECK(st == RC_OK, "simulate %s", why);
    if (st != RC_OK) return;
    int i0 = (int)(4 * r->sample_rate), n = (int)(20 / f * r->sample_rate + 0.5);
    double a = 0, b = 0;
    int sim_z = 1; /* saddle is the first comfort point */
    for (int i = i0; i < i0 + n; i++) {
        double tt = i / r->sample_rate, y = r->acc[sim_z * r->n + i];
        a += 2.0 / n * y * sin(2 * M_PI * f * tt);
        b += 2.0 / n * y * cos(2 * M_PI * f * tt);
    }
    double complex got = a + I * b;
    fprintf(stderr, "sine road %.2f Hz: |a| simulated %.5g, linear %.5g m/s^2, phase difference %.4f rad\n", f, cabs(got), cabs(Z), carg(got / Z));
    CHECK_NEAR(cabs(got), cabs(Z), 0.02, 0);
    CHECK_NEAR(carg(got / Z), 0, 0, 0.03);
    rc_sim_result_destroy(r);
    rc_frf_destroy(frf);
}

/* Mechanical energy of the model at a sample: kinetic 1/2 q'M q', gravity,
 * linear springs (no preload), tyres and the stops (model.c: k_b (c - stroke)
 * beyond the stroke, k_b c below travel 0, so 1/2 k_b (c - stroke)^2 and
 * 1/2 k_b c^2); the stops' share into *stop unless NULL. */
static double energy(const rc_model *m, const rc_sim_result *r, int i, double *stop)
{
    const rc_vehicle *v = rc_model_vehicle(m);
    const double *q = &r->q[(size_t)i * RC_NQ], *qd = &r->qd[(size_t)i * RC_NQ];
    double M[RC_NQ * RC_NQ], T = 0, U = 0, S = 0;
    rc_model_mass_matrix(m, q, M);
    for (int a = 0; a < RC_NQ; a++)
        for (int b = 0; b < RC_NQ; b++) T += 0.5 * qd[a] * M[a * RC_NQ + b] * qd[b];
    rc_body_kin bk[RC_NBODY];
    rc_model_bodies(m, q, bk);
    for (int b = 0; b < RC_NBODY; b++) U += bk[b].mass * 9.80665 * bk[b].com[1];
    const rc_suspension *s[2] = { &v->front, &v->rear };
    const rc_tyre *ty[2] = { &v->front_tyre, &v->rear_tyre };
    for (int w = 0; w < 2; w++) {
        double c = r->travel[w * r->n + i], d = r->tyre_deflection[w * r->n + i];
        double e = s[w]->bumper_stiffness, p = c > s[w]->stroke ? c - s[w]->stroke : (c < 0 ? c : 0);
        U += 0.5 * s[w]->stiffness * c * c + 0.5 * e * p * p;
        S += 0.5 * e * p * p;
        if (d > 0) U += 0.5 * ty[w]->radial_stiffness * d * d;
    }
    if (stop) *stop = S;
    return T + U;
}

/* Free decay of the 2-DOF test vehicle with real unsprung masses, released
 * 8 mm above its trim at 10 m/s on a flat road, no longitudinal forces:
 * undamped, the energy stays within 1e-4 of the released excess; damped,
 * the energy lost equals the damper work, sum of c v^2 dt (trapezoid at
 * 400 Hz), within 1 %; with Coulomb friction alone (30 N, smoothed over
 * 0.01 m/s) the energy lost equals the friction work, sum of
 * F tanh(v/vs) v dt, within 1 %. */
static void test_energy(double damping, double friction)
{
    rc_vehicle v;
    rc_model *m0 = load("tests/data/twodof.yaml", &v);
    rc_model_destroy(m0);
    v.front_wheel.mass = v.rear_wheel.mass = 6;
    v.swingarm.mass = v.fork.mass = 2;
    v.front_tyre.radial_stiffness = v.rear_tyre.radial_stiffness = 1.5e5;
    v.front.damping = v.rear.damping = damping;
    v.front.friction = v.rear.friction = friction;
    v.front.friction_velocity = v.rear.friction_velocity = 0.01;
    rc_model *m;
    rc_model_create(&v, &m);
    double V = 10;
    rc_trim t;
    CHECK(rc_trim_solve(m, V, &t) == RC_OK, "trim");
    rc_state s0 = t.state;
    s0.q[RC_Q_Z] += 0.008;
    rc_sim_options o = rc_sim_defaults();
    o.duration = 3;
    o.speed = const_speed;
    o.speed_ctx = &V;
    o.speed_gain = o.speed_igain = 0;
    o.initial = &s0;
    o.rtol = 1e-8;
    o.atol = 1e-10;
    rc_sim_result *r;
    char why[256];
    CHECK(rc_simulate(m, &o, &r, why, sizeof why) == RC_OK, "simulate %s", why);
    double e0 = energy(m, r, 0, NULL), e1 = energy(m, r, r->n - 1, NULL);
    rc_sim_result *rt;
    rc_sim_options ot = o;
    ot.initial = &t.state;
    ot.duration = 0.01;
    rc_simulate(m, &ot, &rt, why, sizeof why);
    double excess = e0 - energy(m, rt, 0, NULL);
    double work = 0, dt = 1 / r->sample_rate;
    for (int i = 0; i < r->n; i++) {
        double p = 0;
        for (int w = 0; w < 2; w++) {
            double u = r->travel_rate[w * r->n + i];
            p += damping * u * u + friction * tanh(u / 0.01) * u;
        }
        work += (i == 0 || i == r->n - 1 ? 0.5 : 1.0) * p * dt;
    }
    fprintf(stderr, "free decay, damping %g, friction %g: released %.6g J, lost %.6g J, damper work %.6g J\n",
            damping, friction, excess, e0 - e1, work);
    CHECK(excess > 1, "released energy %g J", excess);
    if (damping == 0 && friction == 0) CHECK_NEAR(e1, e0, 0, 1e-4 * excess);
    else CHECK_NEAR(e0 - e1, work, 0.01, 0);
    rc_sim_result_destroy(r);
    rc_sim_result_destroy(rt);
    rc_model_destroy(m);
}

/* The 2-DOF vehicle with real unsprung masses (test_energy's), both bump
 * stops 15 mm above the static travel, undamped, dropped from h above its
 * trim at 10 m/s: `duration` s from the release; the stops at bump_stiffness. */
static rc_sim_result *drop(double h, double bump_stiffness, rc_model **mout, double stroke[2], double *e_static)
{
    rc_vehicle v;
    rc_model_destroy(load("tests/data/twodof.yaml", &v));
    v.front_wheel.mass = v.rear_wheel.mass = 6;
    v.swingarm.mass = v.fork.mass = 2;
    v.front_tyre.radial_stiffness = v.rear_tyre.radial_stiffness = 1.5e5;
    rc_model *m;
    rc_model_create(&v, &m);
    double V = 10;
    rc_trim t;
    CHECK(rc_trim_solve(m, V, &t) == RC_OK, "trim");
    rc_forces f;
    rc_model_forces(m, &t.state, &f);
    rc_model_destroy(m);
    v.front.stroke = stroke[0] = f.travel[0] + 0.015;
    v.rear.stroke = stroke[1] = f.travel[1] + 0.015;
    v.front.bumper_stiffness = v.rear.bumper_stiffness = bump_stiffness;
    rc_model_create(&v, &m);
    rc_state s0 = t.state;
    s0.q[RC_Q_Z] += h;
    rc_sim_options o = rc_sim_defaults();
    o.speed = const_speed;
    o.speed_ctx = &V;
    o.speed_gain = o.speed_igain = 0;
    o.rtol = 1e-8;
    o.atol = 1e-10;
    o.initial = &t.state; /* the energy at rest first */
    o.duration = 0.01;
    rc_sim_result *r;
    char why[256];
    CHECK(rc_simulate(m, &o, &r, why, sizeof why) == RC_OK, "simulate %s", why);
    *e_static = energy(m, r, 0, NULL);
    rc_sim_result_destroy(r);
    o.initial = &s0;
    o.duration = 1.5;
    CHECK(rc_simulate(m, &o, &r, why, sizeof why) == RC_OK, "simulate %s", why);
    *mout = m;
    return r;
}

/* Drop onto the stops: released 0.1 m above its trim (the tyres 0.1 m off
 * the road less their static deflection), the 2-DOF vehicle (200 kg sprung,
 * springs 1e5 and 1.2e5 N/m, tyres 1.5e5 N/m) lands with 204 J more than
 * at rest, which its springs cannot store within the 15 mm left to the bump
 * stops (1/2 k (c_s + 15 mm)^2 - 1/2 k c_s^2 is a few tens of J per
 * suspension), so the stops (1e6 N/m) engage and share it with the tyres in
 * series. Measured: energy within 6.2e-5 J of the release over 1.5 s, the
 * stops' peak energy 50.9 J, penetration 8.26 mm front and 10.09 mm rear
 * (energy bound 20.2 mm), without the stops 36.8 and 31.5 mm past the
 * stroke. Physical checks, undamped:
 * - the stops engage, front and rear;
 * - energy (kinetic, gravity, springs, tyres and the stops' 1/2 k_b p^2)
 *   stays the released energy within 1e-4 of the excess over the whole
 *   1.5 s of landings and rebounds (the top-out stop is hit in the air), while
 *   the stops' own share at its peak is more than 100 times that error:
 *   a stop force that were not the gradient of 1/2 k_b p^2, or missing,
 *   would break the balance;
 * - the peak penetration p of each stop within what the energy allows,
 *   1/2 k_b p^2 <= the excess;
 * - without the stops (bumper_stiffness 0) the same drop goes deeper past
 *   the stroke, by more than 1.5 times the penetration (the springs alone
 *   must absorb it). */
static void test_stop_drop(void)
{
    rc_model *m, *mf;
    double stroke[2], es, esf, kb = 1e6;
    rc_sim_result *r = drop(0.1, kb, &m, stroke, &es), *rf = drop(0.1, 0, &mf, stroke, &esf);
    double e0 = energy(m, r, 0, NULL), excess = e0 - es, dev = 0, stop_max = 0, pen[2] = { -1, -1 }, pf[2] = { -1, -1 };
    for (int i = 0; i < r->n; i++) {
        double st, e = energy(m, r, i, &st);
        dev = fmax(dev, fabs(e - e0));
        stop_max = fmax(stop_max, st);
        for (int w = 0; w < 2; w++) {
            pen[w] = fmax(pen[w], r->travel[w * r->n + i] - stroke[w]);
            pf[w] = fmax(pf[w], rf->travel[w * rf->n + i] - stroke[w]);
        }
    }
    fprintf(stderr, "drop 0.1 m onto the stops: excess %.5g J, energy within %.3g J, stops' peak energy %.4g J; "
            "penetration front %.4g rear %.4g m (energy bound %.4g m), without the stops %.4g, %.4g m\n",
            excess, dev, stop_max, pen[0], pen[1], sqrt(2 * excess / kb), pf[0], pf[1]);
    CHECK(excess > 150, "released energy %g J", excess);
    CHECK(dev < 1e-4 * excess, "energy error %g J of %g J", dev, excess);
    CHECK(stop_max > 100 * dev, "stop energy %g J against the error %g J", stop_max, dev);
    for (int w = 0; w < 2; w++) {
        CHECK(pen[w] > 0, "stop %d did not engage (%g m)", w, pen[w]);
        CHECK(0.5 * kb * pen[w] * pen[w] <= excess, "penetration %g m beyond the energy's bound", pen[w]);
        CHECK(pf[w] > 1.5 * pen[w], "without the stop %g m, with %g m", pf[w], pen[w]);
    }
    rc_sim_result_destroy(r);
    rc_sim_result_destroy(rf);
    rc_model_destroy(m);
    rc_model_destroy(mf);
}

/* Bump and rebound damping: the simulation's damper force follows the bump
 * slope in compression and the rebound slope in extension (one-sided
 * differences of the fork equation's residual in the fork rate, against the
 * linear model's mean damping: ratios 500/750 and 1000/750 to 2e-3), while
 * trim and linearisation keep the mean (rc_state.nonlinear false). */
static void test_damper_curve(void)
{
    rc_vehicle v;
    rc_model *m0 = load("vehicles/scooter150.yaml", &v);
    rc_trim t;
    rc_trim_solve(m0, 20, &t);
    rc_model_destroy(m0);
    v.front.damping_bump = 500;
    v.front.damping_rebound = 1000;
    v.front_tyre.slip_stiffness = 0;
    v.front_tyre.radial_damping = 0; /* no tyre damping or slip: the fork rate then meets only the fork damper (and
                                        velocity products of order h, 1e-3 relative) */
    rc_model *m;
    rc_model_create(&v, &m);
    const double h = 1e-3;
    double r0[RC_NQ], rp[RC_NQ], rm[RC_NQ], lp[RC_NQ], lm[RC_NQ];
    rc_state s = t.state;
    rc_model_residual(m, &s, NULL, r0);
    s.qd[RC_Q_FORK] = h; rc_model_residual(m, &s, NULL, lp);
    s.qd[RC_Q_FORK] = -h; rc_model_residual(m, &s, NULL, lm);
    s.nonlinear = true;
    s.qd[RC_Q_FORK] = h; rc_model_residual(m, &s, NULL, rp);
    s.qd[RC_Q_FORK] = -h; rc_model_residual(m, &s, NULL, rm);
    int f = RC_Q_FORK;
    CHECK_NEAR((rp[f] - r0[f]) / (lp[f] - r0[f]), 500.0 / 750, 2e-3, 0);
    CHECK_NEAR((rm[f] - r0[f]) / (lm[f] - r0[f]), 1000.0 / 750, 2e-3, 0);
    rc_model_destroy(m);
}

static rc_ride_result *ride_linear(const rc_model *m, const rc_mission *ms, double duration, double lambda_min)
{
    rc_ride_options o = rc_ride_defaults();
    o.duration = ride_s(duration);
    o.linear_elements = true;
    o.road.lambda_min = lambda_min;
    rc_ride_result *r;
    char why[256];
    rc_status st = rc_ride(m, ms, &o, &r, why, sizeof why);
    CHECK(st == RC_OK, "ride: %s %s", rc_status_str(st), why);
    return st == RC_OK ? r : NULL;
}

/* Power of a one-sided PSD (per Hz, spacing df) over [lo, hi) Hz. */
static double power_in(const double *psd, int n, double df, double lo, double hi)
{
    double s = 0;
    for (int i = 0; i < n; i++)
        if (i * df >= lo && i * df < hi) s += psd[i] * df;
    return s;
}

/* The speed history's own contribution to the saddle's x PSD: the planned
 * acceleration a_ref(t) of the analysed samples, its 4 s Welch power on
 * 1-2 Hz (*w4) and its whole-record Hann periodogram's (*whole: the
 * journey's length as one segment, resolution 1/60 Hz, so its sub-Hz power
 * cannot reach 1 Hz through the window). */
static void history_power(const rc_ride_result *r, double *w4, double *whole)
{
    const rc_sim_result *s = r->sim;
    int n = s->n - 1 - r->first, nseg = (int)floor(s->sample_rate / r->df + 0.5);
    double *a = malloc(sizeof(double) * (size_t)n), *p = malloc(sizeof(double) * (size_t)(n / 2 + 1)), v;
    for (int i = 0; i < n; i++) rc_speed_history_eval(r->history, (r->first + i) / s->sample_rate, &v, &a[i]);
    rc_welch(a, n, s->sample_rate, nseg, nseg / 2, p);
    *w4 = power_in(p, nseg / 2 + 1, r->df, 1, 2);
    rc_welch(a, n, s->sample_rate, n, 0, p);
    *whole = power_in(p, n / 2 + 1, s->sample_rate / n, 1, 2);
    free(a);
    free(p);
}

/* The default run (60 s, seed 1, beta 4, 4 on 5-35 m/s, wavelengths down to
 * 0.2 m) of the linear vehicle on the very good road against the
 * frequency-domain mission PSD. Measured (seeds 1, 2, 3), ratio simulated /
 * frequency domain of the PSD summed over each band:
 *   1-15 Hz  x 1.023, 1.040, 1.038   z 1.069, 0.986, 1.093
 *   2-4 Hz   x 1.100, 0.926, 1.067   z 1.085, 0.993, 1.168
 *   4-8 Hz   x 1.130, 0.984, 1.066   z 1.140, 0.975, 0.943
 *   8-15 Hz  x 1.003, 1.052, 1.032   z 0.991, 0.998, 1.118
 *   1-2 Hz   x 2.798, 2.234, 2.441   z 1.425, 0.793, 0.884
 * so: 1-15 Hz within 15 %, each octave from 2 Hz within 30 % (the Monte
 * Carlo spread of one 60 s run, 29 Welch segments), 1-2 Hz z within 50 %
 * (few independent long wavelengths at each speed: 240 s gives 1.005).
 * The x axis on 1-2 Hz is not the road's: the same journey on the road at
 * 1e-10 of its S0 (the speed history alone) gives 1.492 of the linear PSD
 * there, 0.001 of it on z; the PSD of the road run minus that of the flat
 * run is 1.306, 0.742, 0.949 (seeds 1-3) of the linear one: tested within
 * 50 % like z. The flat run's x power on 1-2 Hz is the Welch power of the
 * planned acceleration a_ref (the surge; 1.12 of it measured: pitch from the
 * load transfer adds some; tested within 30 %), and that is leakage: a_ref
 * has 0.036 (m/s^2)^2/Hz at 0.25 Hz, 1e6 times the road's x PSD there, and
 * the 4 s Hann window's sidelobes carry a part of it to 1-2 Hz, while the
 * whole-record periodogram (no leakage that far) finds 1e-4 of the 4 s
 * Welch power on 1-2 Hz (tested below 1e-2): the smoothed history has
 * essentially no content there of its own. */
static void test_default_run(const rc_model *m)
{
    rc_mission ms = rc_mission_defaults();
    ms.speed.a = ms.speed.b = 4;
    rc_road_from_class("very_good", &ms.road);
    rc_ride_result *r = ride_linear(m, &ms, 60, 0.2);
    rc_mission flat_ms = ms;
    flat_ms.road.S0 *= 1e-10;
    rc_ride_result *flat = ride_linear(m, &flat_ms, 60, 0.2);
    if (!r || !flat) return;
    static const double lo[4] = { 2, 4, 8, 1 }, hi[4] = { 4, 8, 15.01, 2 };
    for (int a = 0; a < 2; a++) {
        double q = band(r, a, 1, 15.01, true) / band(r, a, 1, 15.01, false);
        fprintf(stderr, "default run, saddle %c: 1-15 Hz %.3f", a ? 'z' : 'x', q);
        STAT(CHECK_NEAR(q, 1, 0.15, 0));
        for (int k = 0; k < 4; k++) {
            double b = band(r, a, lo[k], hi[k], true) / band(r, a, lo[k], hi[k], false);
            fprintf(stderr, ", %g-%g Hz %.3f", lo[k], hi[k], b);
            if (k < 3) STAT(CHECK_NEAR(b, 1, 0.30, 0));
            else if (a == 1) STAT(CHECK_NEAR(b, 1, 0.50, 0));
        }
        fprintf(stderr, "\n");
    }
    double fd_x = band(r, 0, 1, 2, false), hx = band(flat, 0, 1, 2, true), hz = band(flat, 1, 1, 2, true);
    double excess = (band(r, 0, 1, 2, true) - hx) / fd_x, w4, whole;
    history_power(r, &w4, &whole);
    fprintf(stderr, "default run, x 1-2 Hz: speed history alone %.4f of the linear PSD (z %.4g), road run minus it "
            "%.4f; flat x power %.4g against a_ref's 4 s Welch %.4g and whole-record %.4g (m/s^2)^2\n",
            hx / fd_x, hz / band(r, 1, 1, 2, false), excess, hx * r->df, w4, whole);
    STAT(CHECK_NEAR(excess, 1, 0.50, 0));
    STAT(CHECK(hx / fd_x > 0.5, "the speed history's x PSD on 1-2 Hz %g of the linear one", hx / fd_x));
    STAT(CHECK(hz / band(r, 1, 1, 2, false) < 0.01, "the speed history's z PSD on 1-2 Hz"));
    STAT(CHECK_NEAR(hx * r->df, w4, 0.30, 0));
    STAT(CHECK(whole < 1e-2 * w4, "a_ref's own 1-2 Hz power %g against the 4 s Welch %g", whole, w4));
    rc_ride_result_destroy(r);
    rc_ride_result_destroy(flat);
}

/* The short wavelengths at low speed: uniform 5-8 m/s, where 8-15 Hz comes
 * from wavelengths of 0.33-1 m. With the default 0.2 m band the simulated z
 * PSD on 8-15 Hz is 1.061 (seed 1) and 1.052 (seed 2) of the linear one:
 * within 20 %. With the band cut at 1 m (the old test band) it is 1e-4 of it,
 * which this check catches (below 0.5). The profile's band reaches 20 Hz at
 * the lowest speed: omega_max * vmin >= 20 Hz. */
static void test_low_speed_band(const rc_model *m)
{
    rc_mission ms = rc_mission_defaults();
    ms.speed.vmin = 5;
    ms.speed.vmax = 8;
    rc_road_from_class("very_good", &ms.road);
    const double lambda[2] = { 0.2, 1.0 };
    for (int k = 0; k < 2; k++) {
        rc_ride_result *r = ride_linear(m, &ms, 60, lambda[k]);
        if (!r) return;
        double q = band(r, 1, 8, 15.01, true) / band(r, 1, 8, 15.01, false);
        fprintf(stderr, "5-8 m/s, shortest wavelength %g m: z 8-15 Hz ratio %.4g, band to %.3g Hz at 5 m/s\n",
                lambda[k], q, r->profile->omega_max * ms.speed.vmin);
        if (k == 0) {
            STAT(CHECK_NEAR(q, 1, 0.20, 0));
            CHECK(r->profile->omega_max * ms.speed.vmin >= 20 - 1e-9, "band %g Hz", r->profile->omega_max * 5);
        } else {
            STAT(CHECK(q < 0.5, "1 m band: ratio %g", q));
        }
        rc_ride_result_destroy(r);
    }
}

/* Fraction of the analysed samples whose forward speed is outside [vmin, vmax]. */
static double outside(const rc_ride_result *r, const rc_speed_density *d, double *dev)
{
    const rc_sim_result *s = r->sim;
    int n = 0;
    *dev = 0;
    for (int i = r->first; i < s->n; i++) {
        n += s->speed[i] < d->vmin || s->speed[i] > d->vmax;
        *dev = fmax(*dev, fabs(s->speed[i] - s->speed_ref[i]));
    }
    return (double)n / (s->n - r->first);
}

/* Speed controller: the full (non-linear) scooter on the very good road,
 * mean-speed mission, 20 s (a sweep at the 2 m/s^2 bound over most of it) and
 * 60 s. Before the reference went through the same low-pass as the measured
 * speed, 5.4 % (20 s) and 1.6 % (60 s) of the time was outside 5-35 m/s;
 * now 0 of the samples (measured): bound 0.5 %; the speed within 0.5 m/s of
 * the reference (measured 0.21 and 0.24 m/s; the ride's own surge is in it). */
static void test_speed_control(const rc_model *m)
{
    rc_mission ms = rc_mission_defaults();
    ms.speed.a = ms.speed.b = 4;
    rc_road_from_class("very_good", &ms.road);
    const double dur[2] = { 20, 60 };
    for (int k = 0; k < 2; k++) {
        rc_ride_options o = rc_ride_defaults();
        o.duration = ride_s(dur[k]);
        o.frequency_domain = false;
        rc_ride_result *r;
        char why[256];
        rc_status st = rc_ride(m, &ms, &o, &r, why, sizeof why);
        CHECK(st == RC_OK, "ride %s", why);
        if (st != RC_OK) return;
        double dev, out = outside(r, &ms.speed, &dev);
        fprintf(stderr, "speed control, %g s: outside the range %.4f of the time, max |v - v_ref| %.3f m/s\n",
                dur[k], out, dev);
        CHECK(out < 0.005, "outside %g", out);
        CHECK(dev < 0.5, "deviation %g m/s", dev);
        rc_ride_result_destroy(r);
    }
}

/* Coulomb friction, single element: in the simulation the fork equation's
 * residual gains friction tanh(v / friction_velocity) at fork rate v, the
 * closed form of the smoothing; as a ratio to the linear damper's
 * contribution c v at the same rate (which cancels the fork's geometric
 * factor): F tanh(v/vs) / (c v), at v = vs/2, vs and 3 vs, within 2e-3
 * (velocity products of order v, 1e-3 relative at these rates). */
static void test_friction_force(void)
{
    rc_vehicle v;
    rc_model *m0 = load("vehicles/scooter150.yaml", &v);
    rc_trim t;
    rc_trim_solve(m0, 20, &t);
    rc_model_destroy(m0);
    v.front.friction = 40;
    v.front.friction_velocity = 0.01;
    v.front_tyre.slip_stiffness = 0;
    v.front_tyre.radial_damping = 0;
    rc_model *m;
    rc_model_create(&v, &m);
    const double mult[3] = { 0.5, 1, 3 };
    int f = RC_Q_FORK;
    for (int k = 0; k < 3; k++) {
        double u = mult[k] * v.front.friction_velocity, r0[RC_NQ], rl[RC_NQ], rn[RC_NQ];
        rc_state s = t.state;
        rc_model_residual(m, &s, NULL, r0);
        s.qd[f] = u;
        rc_model_residual(m, &s, NULL, rl);
        s.nonlinear = true;
        rc_model_residual(m, &s, NULL, rn);
        double got = (rn[f] - rl[f]) / (rl[f] - r0[f]);
        double want = v.front.friction * tanh(mult[k]) / (v.front.damping * u);
        fprintf(stderr, "friction at %g vs: %.6g, closed form %.6g\n", mult[k], got, want);
        CHECK_NEAR(got, want, 2e-3, 0);
    }
    rc_model_destroy(m);
}

/* A ride of the scooter v (non-linear elements unless `linear`), mean-speed
 * mission on road `road` scaled by `scale` in S0, 20 s, seed 1. */
static rc_ride_result *ride_vehicle(const rc_vehicle *v, const char *road, double scale, bool linear, double dur)
{
    rc_model *m;
    if (rc_model_create(v, &m) != RC_OK) return NULL;
    rc_mission ms = rc_mission_defaults();
    ms.speed.a = ms.speed.b = 4;
    rc_road_from_class(road, &ms.road);
    ms.road.S0 *= scale;
    rc_ride_options o = rc_ride_defaults();
    o.duration = ride_s(dur);
    o.linear_elements = linear;
    o.frequency_domain = false;
    rc_ride_result *r = NULL;
    char why[256];
    rc_status st = rc_ride(m, &ms, &o, &r, why, sizeof why);
    CHECK(st == RC_OK, "ride %s", why);
    rc_model_destroy(m);
    return r;
}

static double rms_of(const rc_ride_result *r, int out)
{
    const rc_sim_result *s = r->sim;
    double s2 = 0;
    for (int i = r->first; i < s->n; i++) s2 += s->acc[(size_t)out * s->n + i] * s->acc[(size_t)out * s->n + i];
    return sqrt(s2 / (s->n - r->first));
}

/* Friction at small amplitude: with |v| << vs the smoothed Coulomb force
 * F tanh(v/vs) is the viscous F/vs (closed form: tanh x = x - x^3/3), so the
 * scooter with 50 N of friction (vs 0.1 m/s) in fork and shock, on the very
 * good road scaled to 1e-4 of its S0 (travel rates up to 0.0124 m/s), gives
 * the saddle z rms of the friction-free linear vehicle whose dampers have
 * F/vs = 500 N s/m more: measured 0.00854152 against 0.00854155 m/s^2, tested
 * within 0.1 % (tanh's cubic term at v/vs = 0.12 is 0.5 % of the force at the
 * peaks only); friction raises the small-amplitude rms here (extra damping
 * above the bounce frequency): the vehicle without it gives 0.00803745, which
 * the test must tell apart (more than 3 %). */
static void test_friction_small_amplitude(void)
{
    rc_vehicle v, veq;
    /* the first refit, kept unchanged: the 3 % separation below was designed on it (on the
     * reproducible refit, vehicles/scooter150.yaml, friction moves the rms by 2.7 % only) */
    rc_model_destroy(load("vehicles/scooter150-refit1.yaml", &v));
    veq = v;
    rc_suspension *sp[2] = { &v.front, &v.rear }, *se[2] = { &veq.front, &veq.rear };
    for (int w = 0; w < 2; w++) {
        sp[w]->friction = 50;
        sp[w]->friction_velocity = 0.1;
        se[w]->damping += 50 / 0.1;
    }
    rc_ride_result *a = ride_vehicle(&v, "very_good", 1e-4, false, 20);
    rc_ride_result *b = ride_vehicle(&veq, "very_good", 1e-4, true, 20);
    rc_ride_result *c = ride_vehicle(&v, "very_good", 1e-4, true, 20);
    if (!a || !b || !c) return;
    double ra = rms_of(a, a->saddle_z), rb = rms_of(b, b->saddle_z), rcl = rms_of(c, c->saddle_z);
    double vmax = 0;
    for (int i = a->first; i < a->sim->n; i++)
        for (int w = 0; w < 2; w++) vmax = fmax(vmax, fabs(a->sim->travel_rate[w * a->sim->n + i]));
    fprintf(stderr, "friction, small amplitude: saddle z rms %.6g, equivalent viscous %.6g, no friction %.6g m/s^2 "
            "(max travel rate %.3g m/s)\n", ra, rb, rcl, vmax);
    CHECK(vmax < 0.03, "travel rate %g not small against vs", vmax);
    CHECK_NEAR(ra, rb, 1e-3, 0);
    CHECK(fabs(rcl / rb - 1) > 0.03, "no friction %g, equivalent %g: the test cannot tell", rcl, rb);
    rc_ride_result_destroy(a);
    rc_ride_result_destroy(b);
    rc_ride_result_destroy(c);
}

/* First harmonic at f Hz of x (n samples from i0 at fs): amplitude and phase as a + i b. */
static double complex harmonic(const double *x, int i0, int n, double fs, double f)
{
    double a = 0, b = 0;
    for (int i = i0; i < i0 + n; i++) {
        a += 2.0 / n * x[i] * sin(2 * M_PI * f * i / fs);
        b += 2.0 / n * x[i] * cos(2 * M_PI * f * i / fs);
    }
    return a + I * b;
}

/* Describing function of the smoothed Coulomb force F tanh(u / vs) for
 * u = U sin(theta): the viscous coefficient whose force has the same first
 * harmonic, c_eq = (F / (pi U)) int_0^2pi tanh(U sin(theta) / vs) sin(theta)
 * dtheta (harmonic balance; for U >> vs it tends to Den Hartog's 4 F / (pi U),
 * the equivalent viscous damping of dry friction: Den Hartog, "Forced
 * vibrations with combined Coulomb and viscous friction", Trans. ASME 53,
 * 1931; Den Hartog, Mechanical Vibrations, 4th ed., section 8.2). */
static double friction_ceq(double F, double vs, double U)
{
    const int n = 4000;
    double s = 0;
    for (int i = 0; i < n; i++) {
        double th = 2 * M_PI * (i + 0.5) / n;
        s += tanh(U * sin(th) / vs) * sin(th) * 2 * M_PI / n;
    }
    return F * s / (M_PI * U);
}

typedef struct { double complex u[2], z; } sine_response;

/* The 2-DOF test vehicle with real unsprung masses (test_energy's) on a 3 mm
 * sine road at f Hz, 10 m/s, 8 s: first harmonics over the last 4 s of the
 * travel rates and the saddle's vertical acceleration. */
static sine_response friction_sine(const double damping[2], double friction, double vs, double f, double amp)
{
    rc_vehicle v;
    rc_model_destroy(load("tests/data/twodof.yaml", &v));
    v.front_wheel.mass = v.rear_wheel.mass = 6;
    v.swingarm.mass = v.fork.mass = 2;
    v.front_tyre.radial_stiffness = v.rear_tyre.radial_stiffness = 1.5e5;
    v.front.damping = damping[0];
    v.rear.damping = damping[1];
    v.front.friction = v.rear.friction = friction;
    v.front.friction_velocity = v.rear.friction_velocity = vs;
    rc_model *m;
    rc_model_create(&v, &m);
    double V = 10;
    sine_road road = { amp, V / f };
    rc_sim_options o = sine_options(&road, &V, 8);
    o.speed_gain = o.speed_igain = 0;
    o.linear_elements = friction == 0;
    rc_sim_result *r;
    char why[256];
    sine_response out = { { 0, 0 }, 0 };
    rc_status st = rc_simulate(m, &o, &r, why, sizeof why);
    CHECK(st == RC_OK, "simulate %s", why);
    if (st == RC_OK) {
        int n = (int)floor(4 * f + 0.5) * (int)floor(r->sample_rate / f + 0.5), i0 = r->n - 1 - n;
        for (int w = 0; w < 2; w++) out.u[w] = harmonic(&r->travel_rate[w * r->n], i0, n, r->sample_rate, f);
        out.z = harmonic(&r->acc[1 * r->n], i0, n, r->sample_rate, f);
        rc_sim_result_destroy(r);
    }
    rc_model_destroy(m);
    return out;
}

/* Coulomb friction by harmonic balance: 40 N of friction in both
 * suspensions of the 2-DOF vehicle beside 400 N s/m of damping, 3 mm sine
 * road at 4 Hz (at the bounce modes, 3.9 and 4.4 Hz) and 6 Hz (above them),
 * friction smoothed over vs = 5 mm/s. The friction run's travel-rate
 * amplitudes U_w (0.09-0.35 m/s, 18-70 vs: dry friction nearly everywhere in
 * the cycle) give each suspension its equivalent viscous coefficient
 * c_eq(U_w) (friction_ceq, within 0.1 % of Den Hartog's 4 F / (pi U) here);
 * the friction-free vehicle with 400 + c_eq then has the same first
 * harmonics. Measured: 4 Hz U 0.1243, 0.1106 against 0.1245, 0.1087 m/s,
 * saddle z 5.145 against 5.065 m/s^2, phase 0.043 rad; 6 Hz U 0.351, 0.0925
 * against 0.3456, 0.0926 m/s, saddle 3.715 against 3.773, phase 0.017 rad.
 * Tested: amplitudes within 3 %, phase within 0.08 rad (harmonic balance
 * drops the friction force's odd harmonics, a third of the first's amplitude
 * for a square wave, filtered by the masses). Friction must matter and its
 * sign is the damping's: at the modes it lowers the saddle's amplitude
 * (9.415 without it), above them it raises it (2.756 without it); tested
 * more than 10 % apart, each in its direction. Where c_eq is many times the
 * viscous damping (2 Hz, 10 mm road, vs 1 mm/s: c_eq 4720 N s/m at the
 * front) the motion is far from sinusoidal and the front travel rate is 12 %
 * off (the saddle still within 1 %): the limit of the method, not tested. */
static void test_friction_harmonic(double f, double amp, double vs, bool raises)
{
    const double F = 40, c0[2] = { 400, 400 };
    sine_response fr = friction_sine(c0, F, vs, f, amp), lin0 = friction_sine(c0, 0, vs, f, amp);
    double ceq[2], c1[2];
    for (int w = 0; w < 2; w++) {
        ceq[w] = friction_ceq(F, vs, cabs(fr.u[w]));
        c1[w] = c0[w] + ceq[w];
    }
    sine_response eq = friction_sine(c1, 0, vs, f, amp);
    fprintf(stderr, "friction, %g Hz sine: travel-rate amplitudes %.4g, %.4g m/s (c_eq %.4g, %.4g N s/m; Coulomb limit "
            "%.4g, %.4g), equivalent viscous %.4g, %.4g m/s; saddle z %.4g against %.4g m/s^2 (phase %.4f rad), "
            "without friction %.4g\n", f, cabs(fr.u[0]), cabs(fr.u[1]), ceq[0], ceq[1], 4 * F / (M_PI * cabs(fr.u[0])),
            4 * F / (M_PI * cabs(fr.u[1])), cabs(eq.u[0]), cabs(eq.u[1]), cabs(fr.z), cabs(eq.z), carg(fr.z / eq.z),
            cabs(lin0.z));
    for (int w = 0; w < 2; w++) {
        CHECK(cabs(fr.u[w]) > 10 * vs, "travel rate %g not large against vs", cabs(fr.u[w]));
        CHECK_NEAR(cabs(eq.u[w]), cabs(fr.u[w]), 0.03, 0);
    }
    CHECK_NEAR(cabs(eq.z), cabs(fr.z), 0.03, 0);
    CHECK_NEAR(carg(fr.z / eq.z), 0, 0, 0.08);
    double q = cabs(lin0.z) / cabs(fr.z);
    CHECK(raises ? q < 0.9 : q > 1.1, "friction-free %g against %g: friction should %s the saddle's amplitude",
          cabs(lin0.z), cabs(fr.z), raises ? "raise" : "lower");
}

/* Bump/rebound asymmetry: fork bump 500, rebound 1000 N s/m (mean 750, the
 * reference) against the symmetric 750, very good road, 20 s. The mean front
 * tyre load is the static share whatever the damper (the mean vertical
 * acceleration is 0), so the mean spring force along the fork is fixed and a
 * change of the damper's mean force <f_d> = <c(v) v> moves the mean travel by
 * -Δ<f_d>/k (closed form; k = 17650 N/m; the top-out stop, touched by 1 mm at
 * the extremes, is counted with the damper). With rebound stiffer than bump
 * <f_d> < 0: the fork packs down (mean travel up). Measured: shift 0.8018 mm
 * against 0.7701 mm from the runs' own rates and travels (0.8003 mm with the
 * damper alone, without the top-out's 0.8 N of mean force: the 400 Hz samples
 * resolve the brief top-out contacts only roughly); tested within 5 %, both
 * positive. */
static void test_asymmetric_damper(void)
{
    rc_vehicle v, vs;
    rc_model_destroy(load("vehicles/scooter150.yaml", &v));
    vs = v;
    v.front.damping_bump = 500;
    v.front.damping_rebound = 1000;
    rc_ride_result *a = ride_vehicle(&v, "very_good", 1, false, 20);
    rc_ride_result *b = ride_vehicle(&vs, "very_good", 1, false, 20);
    if (!a || !b) return;
    const rc_sim_result *sa = a->sim, *sb = b->sim;
    double ma = 0, mb = 0, fd = 0, fb = 0, kb = v.front.bumper_stiffness, st = v.front.stroke;
    int n = sa->n - a->first;
    for (int i = a->first; i < sa->n; i++) {
        double u = sa->travel_rate[i], ub = sb->travel_rate[i], ca = sa->travel[i], cb = sb->travel[i];
        ma += ca / n;
        mb += cb / n;
        /* damper and stop forces (model.c: k_b (c - stroke) beyond the stroke, k_b c below 0) */
        fd += ((u > 0 ? 500 : 1000) * u + kb * (fmin(ca, 0) + fmax(ca - st, 0))) / n;
        fb += (750 * ub + kb * (fmin(cb, 0) + fmax(cb - st, 0))) / n;
    }
    double want = -(fd - fb) / v.front.stiffness;
    fprintf(stderr, "asymmetric fork damper: mean travel %.5g against %.5g m: shift %.4g m, closed form %.4g m "
            "(<f_d> %.4g N), travel %.4g to %.4g m\n", ma, mb, ma - mb, want, fd, a->travel_min[0], a->travel_max[0]);
    CHECK(want > 0 && ma - mb > 0, "the fork should pack down: shift %g, expected %g", ma - mb, want);
    STAT(CHECK_NEAR(ma - mb, want, 0.05, 0));
    rc_ride_result_destroy(a);
    rc_ride_result_destroy(b);
}

/* Stops: the fork's bump stop moved to 2 mm above the static travel at 5 m/s,
 * average road, 20 s. The stop engages (peak travel beyond the stroke) but
 * holds: at the deepest point the stop force k_b (c_max - stroke) is at most
 * the peak fork force the front tyre can push through, its peak load (the
 * unsprung mass's own inertia aside: allowed 1.5 times; measured 736 N against
 * 2582 N); without the stop (bumper_stiffness 0) the same journey goes beyond
 * the stroke by more than 1.5 times the stop's penetration (measured 6.94 mm
 * against 3.68 mm: the tyre in series limits what the stop can hold back).
 * The energy check of the stops is test_stop_drop. */
static void test_bump_stop(void)
{
    rc_vehicle v;
    rc_model *m = load("vehicles/scooter150.yaml", &v);
    rc_trim t;
    rc_trim_solve(m, 5, &t);
    rc_forces f;
    rc_model_forces(m, &t.state, &f);
    rc_model_destroy(m);
    v.front.stroke = f.travel[0] + 0.002;
    rc_vehicle vn = v;
    vn.front.bumper_stiffness = 0;
    vn.rear.bumper_stiffness = v.rear.bumper_stiffness;
    rc_ride_result *a = ride_vehicle(&v, "average", 1, false, 20);
    rc_ride_result *b = ride_vehicle(&vn, "average", 1, false, 20);
    if (!a || !b) return;
    double load_max = 0;
    for (int i = a->first; i < a->sim->n; i++) load_max = fmax(load_max, a->sim->tyre_load[i]);
    double pen = a->travel_max[0] - v.front.stroke, pen_free = b->travel_max[0] - v.front.stroke;
    fprintf(stderr, "bump stop at %.4g m: penetration %.4g m (stop force %.4g N, peak front load %.4g N); "
            "without the stop %.4g m\n", v.front.stroke, pen, v.front.bumper_stiffness * pen, load_max, pen_free);
    CHECK(pen > 0, "the stop did not engage (%g)", pen);
    CHECK(v.front.bumper_stiffness * pen <= 1.5 * load_max, "stop force %g, peak load %g",
          v.front.bumper_stiffness * pen, load_max);
    STAT(CHECK(pen_free > 1.5 * pen, "without the stop %g, with %g", pen_free, pen));
    rc_ride_result_destroy(a);
    rc_ride_result_destroy(b);
}

/* Speed-log replay: tests/data/missions/replay.csv (10 Hz for 60 s,
 * v = 15 + 4 sin(2 pi t/30) + 1.5 sin(2 pi t/9), |a| <= 1.885 m/s^2 within the
 * 2 m/s^2 bound) replayed by the scooter on the very good road. The simulated
 * speed follows the log, interpolated in time: max |v - v_log| below
 * 0.35 m/s (measured 0.308: where the log starts accelerating at 1.885 m/s^2
 * from the lead-in, the 1 s triangular kernel's value at a kink is a tau/6 =
 * 0.314 m/s off; elsewhere it takes 4 % off the 9 s component, 0.06 m/s); the KS distance of
 * the simulated speed to the log's own samples below 0.03 (both cover the
 * same 60 s). A log that steps by 6 m/s in 0.1 s is followed within the
 * bound: the reference's |a| <= 2 m/s^2 and the speed reaches the step's
 * level 3 s later (6 m/s at 2 m/s^2) within 0.5 m/s. */
static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double log_at(const rc_speed_log *g, double t)
{
    if (t <= 0) return g->v[0];
    for (int i = 1; i < g->n; i++)
        if (g->t[i] >= t) return g->v[i - 1] + (g->v[i] - g->v[i - 1]) * (t - g->t[i - 1]) / (g->t[i] - g->t[i - 1]);
    return g->v[g->n - 1];
}

static void test_replay(const rc_model *m)
{
    char path[512];
    snprintf(path, sizeof path, "%s/tests/data/missions/replay.yaml", RC_SOURCE_DIR);
    rc_mission ms;
    rc_speed_log g;
    rc_diag_list dl;
    memset(&dl, 0, sizeof dl);
    rc_status st = rc_config_load_mission_log(path, &ms, &g, &dl);
    rc_diag_list_clear(&dl);
    CHECK(st == RC_OK && g.n == 601, "replay mission: %s, %d samples", rc_status_str(st), g.n);
    if (st != RC_OK || g.n != 601) return;
    CHECK_NEAR(g.t[600], 60, 0, 1e-12);
    /* the same log timed by `sample_rate: 10` instead: the same times (i / 10 s) */
    snprintf(path, sizeof path, "%s/tests/data/missions/replay-rate.yaml", RC_SOURCE_DIR);
    rc_mission ms2;
    rc_speed_log g2;
    st = rc_config_load_mission_log(path, &ms2, &g2, &dl);
    rc_diag_list_clear(&dl);
    CHECK(st == RC_OK && g2.n == 601, "sample-rate mission: %s, %d samples", rc_status_str(st), g2.n);
    double dt_max = 0;
    for (int i = 0; i < g2.n && i < g.n; i++) dt_max = fmax(dt_max, fabs(g2.t[i] - g.t[i]) + fabs(g2.v[i] - g.v[i]));
    CHECK_NEAR(dt_max, 0, 0, 1e-12);
    rc_speed_log_free(&g2);
    /* a log without a time is not timed: nothing to replay */
    snprintf(path, sizeof path, "%s/tests/data/missions/log.yaml", RC_SOURCE_DIR);
    st = rc_config_load_mission_log(path, &ms2, &g2, &dl);
    rc_diag_list_clear(&dl);
    CHECK(st == RC_OK && g2.n == 0 && !g2.t, "untimed log: %s, %d samples", rc_status_str(st), g2.n);
    rc_ride_options o = rc_ride_defaults();
    o.duration = ride_s(60);
    o.replay = &g;
    rc_ride_result *r;
    char why[256];
    st = rc_ride(m, &ms, &o, &r, why, sizeof why);
    CHECK(st == RC_OK, "replay ride %s", why);
    if (st != RC_OK) { rc_speed_log_free(&g); return; }
    const rc_sim_result *s = r->sim;
    int n = s->n - r->first;
    double dev = 0, *v = malloc(sizeof(double) * (size_t)n), *lv = malloc(sizeof(double) * (size_t)g.n);
    for (int i = 0; i < n; i++) {
        double t = (r->first + i) / s->sample_rate - o.lead_in;
        v[i] = s->speed[r->first + i];
        dev = fmax(dev, fabs(v[i] - log_at(&g, t)));
    }
    memcpy(lv, g.v, sizeof(double) * (size_t)g.n);
    qsort(v, (size_t)n, sizeof *v, cmp_d);
    qsort(lv, (size_t)g.n, sizeof *lv, cmp_d);
    double ks = 0;
    for (int i = 0, j = 0; i < n; i++) { /* empirical CDFs at the simulated samples */
        while (j < g.n && lv[j] <= v[i]) j++;
        ks = fmax(ks, fabs((double)(i + 1) / n - (double)j / g.n));
    }
    fprintf(stderr, "replay: max |v - v_log| %.4f m/s, KS to the log %.4f, to the mission histogram %.4f\n",
            dev, ks, r->ks_distance);
    CHECK(dev < 0.35, "deviation %g m/s", dev);
    STAT(CHECK(ks < 0.03, "KS %g", ks));
    free(v);
    free(lv);
    rc_ride_result_destroy(r);
    /* a step beyond the bound */
    double st_t[4] = { 0, 10, 10.1, 30 }, st_v[4] = { 10, 10, 16, 16 };
    rc_speed_log step = { 4, st_t, st_v };
    rc_speed_history *h;
    CHECK(rc_speed_history_replay(&step, 30, 3, 2, &h) == RC_OK, "step history");
    double amax = 0, vr, a;
    for (int i = 0; i < 3300; i++) {
        rc_speed_history_eval(h, i * 0.01, &vr, &a);
        amax = fmax(amax, fabs(a));
    }
    rc_speed_history_eval(h, 3 + 10 + 3 + h->smooth, &vr, &a);
    fprintf(stderr, "replayed step: max |a_ref| %.4f m/s^2, v_ref 3 s after the step %.4f m/s\n", amax, vr);
    CHECK(amax <= 2 + 1e-9, "step acceleration %g", amax);
    CHECK_NEAR(vr, 16, 0, 1e-9);
    rc_speed_history_destroy(h);
    rc_speed_log_free(&g);
}

int main(void)
{
    const char *ss = getenv("RC_TEST_SIM_SECONDS");
    short_s = ss ? atof(ss) : 0;
    test_damper_curve();
    test_friction_force();
    test_friction_small_amplitude();
    test_friction_harmonic(4, 3e-3, 0.005, false);
    test_friction_harmonic(6, 3e-3, 0.005, true);
    test_asymmetric_damper();
    test_bump_stop();
    test_stop_drop();
    rc_vehicle v;
    rc_model *m = load("vehicles/scooter150.yaml", &v);
    test_energy(0, 0);
    test_energy(400, 0);
    test_energy(0, 30);
    test_sine(m, 5.0);
    test_sine(m, 20.0 / 12);
    test_seed(m);
    test_linear_psd(m);
    test_default_run(m);
    test_low_speed_band(m);
    test_speed_control(m);
    test_replay(m);
    rc_model_destroy(m);
    if (short_s > 0)
        fprintf(stderr, "RC_TEST_SIM_SECONDS=%g: rides cut to %g s, %d statistical check(s) of the long records not "
                "applied\n", short_s, short_s, stat_skipped);
    return CHECK_DONE();
}
