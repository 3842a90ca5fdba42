/* SPDX-License-Identifier: GPL-3.0-or-later */
/* FRFs against closed forms (1-DOF base-excited oscillator, 2-DOF quarter
 * car), the modal form against the direct solve, and the PSD and rms of the
 * 1-DOF system under a road whose acceleration is white. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "ridecomfort/ridecomfort.h"
#include "ridecomfort/frf.h"
#include "ridecomfort/comfort.h"

/* Decoupled unit dynamics for every coordinate (cyclic ones without
 * stiffness, as the model guarantees), one output: heave. */
static void base_linear(rc_linear *l)
{
    memset(l, 0, sizeof *l);
    l->n = RC_NQ;
    for (int i = 0; i < RC_NQ; i++) {
        l->M[i * RC_NQ + i] = 1;
        l->C[i * RC_NQ + i] = 1;
        l->K[i * RC_NQ + i] = rc_coord_is_cyclic(i) ? 0 : 1;
    }
    l->n_out = 1;
    snprintf(l->out_name[0], sizeof l->out_name[0], "saddle_z");
    l->D[RC_Q_Z] = 1;
    l->static_load[0] = l->static_load[1] = 1;
}

static const double m = 100, k = 1e4, c = 400;

static void one_dof(rc_linear *l)
{
    base_linear(l);
    l->M[RC_Q_Z * RC_NQ + RC_Q_Z] = m;
    l->C[RC_Q_Z * RC_NQ + RC_Q_Z] = c;
    l->K[RC_Q_Z * RC_NQ + RC_Q_Z] = k;
    l->K_road[RC_Q_Z * 2 + 0] = k;
    l->C_road[RC_Q_Z * 2 + 0] = c;
}

static void test_one_dof(void)
{
    rc_linear l;
    one_dof(&l);
    rc_frf *f;
    CHECK(rc_frf_create(&l, &f) == RC_OK, "create");
    double complex H[RC_FRF_MAX_OUT * 2], Hd[RC_FRF_MAX_OUT * 2];
    for (double fr = 0.1; fr < 50; fr *= 1.3) {
        double w = 2 * M_PI * fr;
        /* m z'' + c z' + k z = c f' + k f:  acceleration / f = -w^2 (k + iwc) / (k - m w^2 + iwc) */
        double complex want = -w * w * (k + I * w * c) / (k - m * w * w + I * w * c);
        rc_frf_eval(f, fr, H);
        rc_frf_direct(&l, fr, Hd);
        CHECK_NEAR(creal(H[0]), creal(want), 1e-9, 1e-9 * cabs(want));
        CHECK_NEAR(cimag(H[0]), cimag(want), 1e-9, 1e-9 * cabs(want));
        CHECK_NEAR(creal(Hd[0]), creal(want), 1e-12, 1e-12 * cabs(want));
        CHECK_NEAR(cabs(H[1]), 0, 0, 1e-12); /* no rear input */
    }
    rc_frf_eval(f, 0, H);
    CHECK(H[0] == 0 && H[1] == 0, "FRF at 0 Hz is 0 by convention");

    /* Road with n1 = n2 = 4 and n0 = 1 cycle/m: G(f) = G(f/V)/V = S0 n0^4 V^3 / f^4
     * per Hz, so the road acceleration is white with one-sided PSD
     * Sa = (2 pi f)^4 G(f) = (2 pi)^4 S0 n0^4 V^3. Then the acceleration
     * variance is Sa * int_0^inf |T|^2 df, T = (k + cs)/(ms^2 + cs + k), and
     * (1/2pi) int_-inf^inf |T|^2 dw = (c^2 k + k^2 m)/(2 k c m) (table of
     * rational integrals, e.g. Newland, Random Vibrations, App. 1), so
     * int_0^inf |T|^2 df = (c^2 + k m) / (4 c m). On the grid: minus the tail
     * beyond F (~ c^2 / (4 pi^2 m^2 F)) and minus Sa df / 2 for the convention
     * H(0) = 0 in the first trapezoid. */
    rc_road road = { "white acceleration", 1e-6, 1, 4, 4 };
    double V = 20, Sa = pow(2 * M_PI, 4) * road.S0 * pow(road.n0, 4) * V * V * V, F = 500, df = 0.005;
    int n = (int)(F / df) + 1;
    double complex *hf = malloc((size_t)n * sizeof *hf), *hr = calloc((size_t)n, sizeof *hr);
    double *psd = malloc((size_t)n * sizeof *psd);
    for (int i = 0; i < n; i++) {
        rc_frf_eval(f, i * df, H);
        hf[i] = H[0];
    }
    rc_speed_psd(n, df, hf, hr, 1.3, V, &road, psd);
    /* PSD at 2 Hz: |H|^2 G */
    double w2 = 2 * M_PI * 2;
    double complex h2 = -w2 * w2 * (k + I * w2 * c) / (k - m * w2 * w2 + I * w2 * c);
    CHECK_NEAR(psd[400], cabs(h2) * cabs(h2) * Sa / pow(w2, 4), 1e-9, 0);
    double rms = rc_weighted_rms(n, df, psd, RC_W_NONE, F);
    double var = Sa * ((c * c + k * m) / (4 * c * m) - c * c / (4 * M_PI * M_PI * m * m * F)) - Sa * df / 2;
    CHECK_NEAR(rms * rms, var, 1e-6, 0);
    free(hf); free(hr); free(psd);
    rc_frf_destroy(f);
}

/* Quarter car: sprung mass on z, unsprung on the fork coordinate, tyre to the
 * front road. Closed form by Cramer's rule on the 2x2 dynamic stiffness. */
static void test_two_dof(void)
{
    const double ms = 150, mu = 15, ks = 2e4, cs = 1500, kt = 1.5e5, ct = 200;
    rc_linear l;
    base_linear(&l);
    int s = RC_Q_Z, u = RC_Q_FORK;
    l.M[s * RC_NQ + s] = ms;
    l.M[u * RC_NQ + u] = mu;
    l.K[s * RC_NQ + s] = ks; l.K[s * RC_NQ + u] = -ks; l.K[u * RC_NQ + s] = -ks; l.K[u * RC_NQ + u] = ks + kt;
    l.C[s * RC_NQ + s] = cs; l.C[s * RC_NQ + u] = -cs; l.C[u * RC_NQ + s] = -cs; l.C[u * RC_NQ + u] = cs + ct;
    l.K_road[u * 2] = kt;
    l.C_road[u * 2] = ct;
    /* dynamic tyre load kt (f - zu) + ct (f' - zu') */
    l.Lq[u] = -kt;
    l.Lqd[u] = -ct;
    l.Lf[0] = kt;
    l.Lfd[0] = ct;
    rc_frf *f;
    CHECK(rc_frf_create(&l, &f) == RC_OK, "create");
    double complex H[RC_FRF_MAX_OUT * 2];
    for (double fr = 0.2; fr < 40; fr *= 1.25) {
        double w = 2 * M_PI * fr;
        double complex A11 = ks - ms * w * w + I * w * cs, A12 = -(ks + I * w * cs);
        double complex A22 = ks + kt - mu * w * w + I * w * (cs + ct), b = kt + I * w * ct;
        double complex det = A11 * A22 - A12 * A12;
        double complex zs = -A12 * b / det, zu = A11 * b / det;
        double complex acc = -w * w * zs, load = b * (1 - zu);
        rc_frf_eval(f, fr, H);
        CHECK_NEAR(cabs(H[0] - acc), 0, 0, 1e-9 * cabs(acc));
        CHECK_NEAR(cabs(H[2 * 1] - load), 0, 0, 1e-9 * cabs(load)); /* output 1: front tyre load */
        CHECK_NEAR(cabs(H[2 * 2]), 0, 0, 1e-9); /* rear tyre: no load */
    }
    rc_frf_destroy(f);
}

/* The reference scooter: modal form equals the direct complex solve. */
static void test_modal_vs_direct(void)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/vehicles/scooter150.yaml", RC_SOURCE_DIR);
    rc_vehicle v;
    rc_diag_list d = { 0 };
    CHECK(rc_config_load_vehicle(path, &v, &d) == RC_OK, "load");
    rc_model *mo;
    rc_model_create(&v, &mo);
    rc_trim t;
    rc_trim_solve(mo, 20, &t);
    rc_linear l;
    rc_linearize(mo, &t, RC_LINEARIZE_STEP, &l);
    rc_frf *f;
    CHECK(rc_frf_create(&l, &f) == RC_OK, "create");
    int no = rc_frf_n_outputs(f);
    double complex H[RC_FRF_MAX_OUT * 2], Hd[RC_FRF_MAX_OUT * 2];
    double worst = 0;
    for (int i = 1; i <= 400; i++) {
        rc_frf_eval(f, 0.05 * i, H);
        rc_frf_direct(&l, 0.05 * i, Hd);
        for (int o = 0; o < no * 2; o++) worst = fmax(worst, cabs(H[o] - Hd[o]) / fmax(cabs(Hd[o]), 1e-3));
    }
    CHECK(worst < 1e-8, "modal vs direct: %g", worst);
    rc_frf_destroy(f);
    /* the engine's FRF (compact QR, distinct eigenvalues here) likewise */
    CHECK(rc_frf_create_fast(&l, &f) == RC_OK, "create fast");
    worst = 0;
    for (int i = 1; i <= 400; i++) {
        rc_frf_eval(f, 0.05 * i, H);
        rc_frf_direct(&l, 0.05 * i, Hd);
        for (int o = 0; o < no * 2; o++) worst = fmax(worst, cabs(H[o] - Hd[o]) / fmax(cabs(Hd[o]), 1e-3));
    }
    CHECK(worst < 1e-8, "fast modal vs direct: %g", worst);
    rc_frf_destroy(f);
    rc_model_destroy(mo);
}

/* Named numerical errors: a growing mode (negative damping on heave) and a
 * mass matrix that is not positive definite. */
static void test_named_errors(void)
{
    rc_linear l;
    one_dof(&l);
    l.C[RC_Q_Z * RC_NQ + RC_Q_Z] = -50;
    rc_frf *f = NULL;
    CHECK(rc_frf_create(&l, &f) == RC_ERR_UNSTABLE, "unstable system accepted");
    rc_frf_destroy(f);
    one_dof(&l);
    l.M[RC_Q_PITCH * RC_NQ + RC_Q_PITCH] = -1;
    CHECK(rc_frf_create(&l, &f) == RC_ERR_NOT_SPD, "indefinite M accepted");
    one_dof(&l);
    l.M[RC_Q_Z * RC_NQ + RC_Q_PITCH] = 0.5; /* not symmetric */
    CHECK(rc_frf_create(&l, &f) == RC_ERR_NOT_SPD, "asymmetric M accepted");
    /* the same named errors from the engine's FRF; the decoupled unit
     * dynamics have repeated eigenvalues, which it leaves to dgeev */
    one_dof(&l);
    CHECK(rc_frf_create_fast(&l, &f) == RC_OK, "fast: repeated eigenvalues through dgeev");
    double complex H[RC_FRF_MAX_OUT * 2];
    double w = 2 * M_PI * 3;
    double complex want = -w * w * (k + I * w * c) / (k - m * w * w + I * w * c);
    rc_frf_eval(f, 3, H);
    CHECK_NEAR(cabs(H[0] - want), 0, 0, 1e-9 * cabs(want));
    rc_frf_destroy(f);
    l.C[RC_Q_Z * RC_NQ + RC_Q_Z] = -50;
    CHECK(rc_frf_create_fast(&l, &f) == RC_ERR_UNSTABLE, "fast: unstable system accepted");
    one_dof(&l);
    l.M[RC_Q_PITCH * RC_NQ + RC_Q_PITCH] = -1;
    CHECK(rc_frf_create_fast(&l, &f) == RC_ERR_NOT_SPD, "fast: indefinite M accepted");
    CHECK(strlen(rc_status_str(RC_ERR_UNSTABLE)) > 10 && strstr(rc_status_str(RC_ERR_UNSTABLE), "unstable"), "name");
}

int main(void)
{
    test_named_errors();
    test_one_dof();
    test_two_dof();
    test_modal_vs_direct();
    return CHECK_DONE();
}
