/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Forced response: the rear input is the front one delayed by the wheelbase,
 * and the periodic motion summed from the FRFs solves the linear equations
 * of motion in the time domain (GSL ODE integration from the same state). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "check.h"
#include "ridecomfort/ridecomfort.h"
#include "ridecomfort/forced.h"

static rc_linear lin;
static double x_front, road_mean;
static const rc_forced *forced;

/* f(t) and f'(t) under both wheels, mean removed (the series leaves out the
 * zeroth harmonic); f' by a central difference of the profile (h = 1e-6 s). */
static void road_inputs(double t, double f[2], double fd[2])
{
    double xs[2] = { x_front, x_front - lin.wheelbase };
    for (int w = 0; w < 2; w++) {
        f[w] = rc_forced_road(forced, xs[w], t) - road_mean;
        fd[w] = (rc_forced_road(forced, xs[w], t + 1e-6) - rc_forced_road(forced, xs[w], t - 1e-6)) / 2e-6;
    }
}

/* y = [q; q']: M q'' = C_road f' + K_road f - C q' - K q */
static int rhs(double t, const double y[], double dydt[], void *params)
{
    (void)params;
    const int n = RC_NQ;
    double f[2], fd[2], b[RC_NQ];
    road_inputs(t, f, fd);
    for (int i = 0; i < n; i++) {
        double s = 0;
        for (int k = 0; k < 2; k++) s += lin.C_road[i * 2 + k] * fd[k] + lin.K_road[i * 2 + k] * f[k];
        for (int j = 0; j < n; j++) s -= lin.C[i * n + j] * y[n + j] + lin.K[i * n + j] * y[j];
        b[i] = s;
    }
    /* solve M a = b by Gaussian elimination (M is 7x7, SPD) */
    double A[RC_NQ][RC_NQ + 1];
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++) A[i][j] = lin.M[i * n + j];
        A[i][n] = b[i];
    }
    for (int c = 0; c < n; c++)
        for (int r = c + 1; r < n; r++) {
            double m = A[r][c] / A[c][c];
            for (int k = c; k <= n; k++) A[r][k] -= m * A[c][k];
        }
    for (int r = n - 1; r >= 0; r--) {
        double s = A[r][n];
        for (int k = r + 1; k < n; k++) s -= A[r][k] * dydt[n + k];
        dydt[n + r] = s / A[r][r];
    }
    for (int i = 0; i < n; i++) dydt[i] = y[n + i];
    return GSL_SUCCESS;
}

static void check_case(const rc_road_input *road, double tol)
{
    rc_forced *f;
    CHECK(rc_forced_create(&lin, road, x_front, &f) == RC_OK, "create");
    forced = f;
    double T = rc_forced_period(f);
    /* the rear wheel meets the profile p/V after the front (eq. 8) */
    for (double t = 0; t < T; t += T / 37) {
        double ff = rc_forced_road(f, x_front, t);
        double fr = rc_forced_road(f, x_front - lin.wheelbase, t + lin.wheelbase / lin.speed);
        CHECK_NEAR(fr, ff, 0, 1e-12);
    }
    /* mean road level over a period (midpoint rule, 20000 points) */
    road_mean = 0;
    for (int j = 0; j < 20000; j++) road_mean += rc_forced_road(f, x_front, T * (j + 0.5) / 20000) / 20000;
    /* start from the periodic solution's own state (no transient) */
    double y[2 * RC_NQ], dq[RC_NQ], dqp[RC_NQ], dqm[RC_NQ], h = 1e-6;
    rc_forced_motion(f, 0, dq);
    rc_forced_motion(f, h, dqp);
    rc_forced_motion(f, -h, dqm);
    for (int c = 0; c < RC_NQ; c++) { y[c] = dq[c]; y[RC_NQ + c] = (dqp[c] - dqm[c]) / (2 * h); }
    gsl_odeiv2_system sys = { rhs, NULL, 2 * RC_NQ, NULL };
    gsl_odeiv2_driver *drv = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-5, 1e-11, 1e-9);
    /* largest motion of the non-cyclic coordinates, for the tolerance */
    double amp[RC_NQ] = { 0 };
    for (int j = 0; j < 200; j++) {
        rc_forced_motion(f, T * j / 200, dq);
        for (int c = 0; c < RC_NQ; c++) amp[c] = fmax(amp[c], fabs(dq[c]));
    }
    double t = 0, worst = 0;
    for (int j = 1; j <= 60; j++) {
        double t1 = 2 * T * j / 60;
        int st = gsl_odeiv2_driver_apply(drv, &t, t1, y);
        CHECK(st == GSL_SUCCESS, "ode %d", st);
        rc_forced_motion(f, t1, dq);
        for (int c = 0; c < RC_NQ; c++)
            if (!rc_coord_is_cyclic(c) && amp[c] > 0) worst = fmax(worst, fabs(y[c] - dq[c]) / amp[c]);
    }
    CHECK(worst < tol, "%s: time-domain vs FRF motion differ by %g of the amplitude", road->bump ? "bump" : "sine", worst);
    gsl_odeiv2_driver_free(drv);
    rc_forced_destroy(f);
}

int main(void)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/vehicles/scooter150.yaml", RC_SOURCE_DIR);
    rc_vehicle v;
    rc_diag_list d = { 0 };
    if (rc_config_load_vehicle(path, &v, &d) != RC_OK) return 1;
    rc_model *m;
    rc_model_create(&v, &m);
    rc_trim t;
    if (rc_trim_solve(m, 12, &t) != RC_OK) return 1;
    rc_linearize(m, &t, RC_LINEARIZE_STEP, &lin);
    x_front = v.wheelbase;
    /* sine road: one harmonic, exact up to the ODE tolerance */
    rc_road_input sine = { false, 0.01, 0, 3.3 };
    check_case(&sine, 1e-6);
    /* bump: 256 harmonics of a C1 profile (coefficients fall as h^-3); the
     * truncated series errs by about 1e-5 of the amplitude: tolerance 1e-3 */
    rc_road_input bump = { true, 0.03, 0.5, 0 };
    check_case(&bump, 1e-3);
    rc_road_input bad = { true, -1, 0.5, 0 };
    rc_forced *f;
    CHECK(rc_forced_create(&lin, &bad, x_front, &f) == RC_ERR_INPUT, "negative height accepted");
    rc_model_destroy(m);
    return CHECK_DONE();
}
