/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Modal analysis against the 2-DOF closed form and the paper's Table 1. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "ridecomfort/ridecomfort.h"

static rc_vehicle v;

static rc_status analyse(const char *rel, double speed, rc_modes *md)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", RC_SOURCE_DIR, rel);
    rc_diag_list d = { 0 };
    if (rc_config_load_vehicle(path, &v, &d) != RC_OK) exit(1);
    rc_model *m;
    rc_trim t;
    rc_linear lin;
    rc_model_create(&v, &m);
    if (rc_trim_solve(m, speed, &t) != RC_OK) { fprintf(stderr, "%s\n", t.message); exit(1); }
    rc_linearize(m, &t, RC_LINEARIZE_STEP, &lin);
    rc_status st = rc_modes_compute(m, &t, &lin, md);
    rc_model_destroy(m);
    return st;
}

static const rc_mode *find(const rc_modes *md, const char *name)
{
    for (int i = 0; i < md->n; i++)
        if (!strcmp(md->mode[i].name, name)) return &md->mode[i];
    fprintf(stderr, "mode '%s' not found\n", name);
    return NULL;
}

/* Undamped bounce-pitch model: m z'' + K q = 0 with M = diag(m, I),
 * K = [[kf+kr, kf a - kr b], [kf a - kr b, kf a^2 + kr b^2]], spring and tyre
 * in series at each end. Roots of m I w^2 - (m K22 + I K11) w + det K = 0. */
static void test_two_dof(void)
{
    rc_modes md;
    CHECK(analyse("tests/data/twodof.yaml", 20, &md) == RC_OK, "modes failed");
    double kt = 1.0e6;
    double kf = 1.0e5 * kt / (1.0e5 + kt), kr = 1.2e5 * kt / (1.2e5 + kt);
    double m = 200, I = 40, a = 0.8, b = 0.6;
    double K11 = kf + kr, K12 = kf * a - kr * b, K22 = kf * a * a + kr * b * b;
    double A = m * I, B = -(m * K22 + I * K11), C = K11 * K22 - K12 * K12;
    double w1 = (-B - sqrt(B * B - 4 * A * C)) / (2 * A), w2 = (-B + sqrt(B * B - 4 * A * C)) / (2 * A);
    double f1 = sqrt(w1) / (2 * M_PI), f2 = sqrt(w2) / (2 * M_PI);
    /* which root is bounce: the one whose shape is mostly heave (ratio theta/z small) */
    double r1 = -(K11 - m * w1) / K12; /* theta/z of mode 1 */
    double r2 = -(K11 - m * w2) / K12;
    int first_is_bounce = fabs(r1) * sqrt(I / m) < fabs(r2) * sqrt(I / m);
    const rc_mode *bo = find(&md, "bounce"), *pi = find(&md, "pitch");
    CHECK(bo && pi, "bounce/pitch missing");
    if (!bo || !pi) return;
    /* unsprung masses of 0.01 kg and trim geometry: < 1e-4 relative; tolerance 1e-3 */
    CHECK_NEAR(bo->frequency_hz, first_is_bounce ? f1 : f2, 1e-3, 0);
    CHECK_NEAR(pi->frequency_hz, first_is_bounce ? f2 : f1, 1e-3, 0);
    CHECK_NEAR(bo->damping_ratio, 0, 0, 1e-6);
    CHECK_NEAR(pi->damping_ratio, 0, 0, 1e-6);
}

/* Table 1 of Cossalter et al. (2006) at 20 m/s, tolerances of issue 10:
 * +-3 % in frequency, +-5 points in damping ratio. */
static void test_table1(void)
{
    rc_modes md;
    CHECK(analyse("vehicles/scooter150.yaml", 20, &md) == RC_OK, "modes failed");
    static const struct { const char *name; double f, z; } ref[] = {
        { "bounce", 2.74, 0.30 }, { "pitch", 3.53, 0.33 },
        { "rear hop", 7.10, 0.70 }, { "front hop", 13.78, 0.39 },
    };
    for (int i = 0; i < 4; i++) {
        const rc_mode *mo = find(&md, ref[i].name);
        CHECK(mo != NULL, "%s missing", ref[i].name);
        if (!mo) continue;
        CHECK(!mo->overdamped, "%s overdamped", ref[i].name);
        CHECK_NEAR(mo->frequency_hz, ref[i].f, 0.03, 0);
        CHECK_NEAR(mo->damping_ratio, ref[i].z, 0, 0.05);
    }
    /* the longitudinal dynamics are reported, as overdamped modes */
    const rc_mode *su = find(&md, "surge");
    CHECK(su && su->overdamped && su->eigen_re < 0, "surge mode");
    /* surge: (m + I_f/R_f^2 + I_r/R_r^2) v' = -rho CdA V v, the wheels rolling
     * without slip at low frequency: eigenvalue -rho CdA V / m_eff with the
     * file's values (rolling radius vs R and slip: under 1 %) */
    double m_eff = v.frame.mass + v.rider.mass + v.swingarm.mass + v.fork.mass + v.front_wheel.mass
                 + v.rear_wheel.mass + v.front_wheel.spin_inertia / (v.front_wheel.radius * v.front_wheel.radius)
                 + v.rear_wheel.spin_inertia / (v.rear_wheel.radius * v.rear_wheel.radius);
    if (su) CHECK_NEAR(su->eigen_re, -v.aero.air_density * v.aero.drag_area * 20 / m_eff, 0.01, 0);
    int od = 0;
    for (int i = 0; i < md.n; i++) od += md.mode[i].overdamped;
    CHECK(od == 3, "expected 3 overdamped modes (surge, two wheel spins), got %d", od);
    /* sorted: underdamped by frequency */
    for (int i = 1; i < md.n; i++)
        if (!md.mode[i].overdamped)
            CHECK(md.mode[i].frequency_hz >= md.mode[i - 1].frequency_hz, "order");
}

int main(void)
{
    test_two_dof();
    test_table1();
    return CHECK_DONE();
}
