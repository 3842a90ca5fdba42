/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Model, trim and linearisation against hand calculations and invariants. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>
#include <unistd.h>

#include "check.h"
#include "ridecomfort/ridecomfort.h"

#define G 9.80665

static rc_model *load(const char *rel, rc_vehicle *v)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", RC_SOURCE_DIR, rel);
    rc_diag_list d = { 0 };
    if (rc_config_load_vehicle(path, v, &d) != RC_OK) {
        for (size_t i = 0; i < d.n; i++) fprintf(stderr, "%s\n", rc_diag_format(&d, i));
        exit(1);
    }
    rc_diag_list_clear(&d);
    rc_model *m;
    if (rc_model_create(v, &m) != RC_OK) exit(1);
    return m;
}

/* Static sag of the 2-DOF test vehicle: loads by moment balance about the
 * axles (b = 0.6 m behind the centre of mass, a = 0.8 m ahead), travel =
 * load / stiffness (no preload, vertical fork, shock at the axle), tyre
 * deflection = tyre load / radial stiffness. Unsprung masses (0.01 kg each)
 * shift these by < 2e-4 relative: tolerance 1e-3. */
static void test_static_sag(void)
{
    rc_vehicle v;
    rc_model *m = load("tests/data/twodof.yaml", &v);
    rc_trim t;
    CHECK(rc_trim_solve(m, 20, &t) == RC_OK, "%s", t.message);
    double W = 200 * G, a = 0.8, b = 0.6, p = 1.4;
    double Nf = W * b / p, Nr = W * a / p;
    CHECK_NEAR(t.forces.travel[RC_FRONT], Nf / 1.0e5, 1e-3, 0);
    CHECK_NEAR(t.forces.travel[RC_REAR], Nr / 1.2e5, 1e-3, 0);
    CHECK_NEAR(t.forces.tyre_deflection[RC_FRONT], Nf / 1.0e6, 1e-3, 0);
    CHECK_NEAR(t.forces.tyre_deflection[RC_REAR], Nr / 1.0e6, 1e-3, 0);
    /* heave of the frame origin (rear contact): rear sag, tyre and spring */
    CHECK_NEAR(t.state.q[RC_Q_Z], -(Nr / 1.2e5 + Nr / 1.0e6), 2e-3, 0);
    rc_model_destroy(m);
}

/* Equilibrium of the whole scooter at 20 m/s: vertical tyre loads carry
 * weight minus lift, longitudinal tyre forces balance drag; the solver's
 * own residual and an independent re-evaluation are both below 1e-9 W. */
static void test_trim_scooter(void)
{
    rc_vehicle v;
    rc_model *m = load("vehicles/scooter150.yaml", &v);
    rc_trim t;
    CHECK(rc_trim_solve(m, 20, &t) == RC_OK, "%s", t.message);
    double W = rc_model_total_mass(m) * G;
    CHECK(t.residual < 1e-9 * W, "residual %g N", t.residual);
    double r[RC_NQ], mx = 0;
    rc_model_residual(m, &t.state, NULL, r);
    for (int i = 0; i < RC_NQ; i++) mx = fmax(mx, fabs(r[i]));
    CHECK(mx < 1e-9 * W, "re-evaluated residual %g N", mx);
    /* closed forms of the aerodynamic forces: 0.5 rho A V^2 */
    double q = 0.5 * v.aero.air_density * 20 * 20;
    CHECK_NEAR(t.forces.drag, q * v.aero.drag_area, 1e-12, 0);
    CHECK_NEAR(t.forces.lift, q * v.aero.lift_area, 1e-12, 0);
    CHECK_NEAR(t.forces.tyre_load[0] + t.forces.tyre_load[1], W - t.forces.lift, 1e-6, 0);
    /* rolling resistance acts as a moment, so tyre forces balance drag */
    CHECK_NEAR(t.forces.tyre_long[0] + t.forces.tyre_long[1], t.forces.drag, 1e-6, 0);
    CHECK(t.state.drive_torque > 0, "drive torque %g", t.state.drive_torque);
    /* speed changes the trim only through aerodynamics: at 5 m/s drag is 1/16 */
    rc_trim t5;
    CHECK(rc_trim_solve(m, 5, &t5) == RC_OK, "%s", t5.message);
    CHECK_NEAR(t5.forces.drag, t.forces.drag / 16, 1e-12, 0);
    rc_model_destroy(m);
}

static void test_mass_matrix(void)
{
    rc_vehicle v;
    rc_model *m = load("vehicles/scooter150.yaml", &v);
    rc_trim t;
    rc_trim_solve(m, 20, &t);
    double M[RC_NQ * RC_NQ], L[RC_NQ * RC_NQ];
    rc_model_mass_matrix(m, t.state.q, M);
    double mx = 0;
    for (int i = 0; i < RC_NQ * RC_NQ; i++) mx = fmax(mx, fabs(M[i]));
    for (int i = 0; i < RC_NQ; i++)
        for (int j = 0; j < RC_NQ; j++)
            CHECK_NEAR(M[i * RC_NQ + j], M[j * RC_NQ + i], 0, 1e-14 * mx);
    memcpy(L, M, sizeof L);
    CHECK(LAPACKE_dpotrf(LAPACK_ROW_MAJOR, 'L', RC_NQ, L, RC_NQ) == 0, "Cholesky of M failed");
    /* surge moves every body rigidly: M_xx is the total mass (sum of the file's masses) */
    double total = v.frame.mass + v.rider.mass + v.swingarm.mass + v.fork.mass + v.front_wheel.mass
                 + v.rear_wheel.mass;
    CHECK_NEAR(M[RC_Q_X * RC_NQ + RC_Q_X], total, 1e-14, 0);
    CHECK_NEAR(M[RC_Q_Z * RC_NQ + RC_Q_Z], total, 1e-14, 0);
    CHECK_NEAR(M[RC_Q_X * RC_NQ + RC_Q_Z], 0, 0, 1e-12);
    /* wheel spins relative to their carriers: M_spin,spin is the spin inertia */
    CHECK_NEAR(M[RC_Q_REAR_SPIN * RC_NQ + RC_Q_REAR_SPIN], v.rear_wheel.spin_inertia, 1e-14, 0);
    CHECK_NEAR(M[RC_Q_FRONT_SPIN * RC_NQ + RC_Q_FRONT_SPIN], v.front_wheel.spin_inertia, 1e-14, 0);
    rc_model_destroy(m);
}

static double max_rel_diff(const double *a, const double *b, int n)
{
    double mx = 0, d = 0;
    for (int i = 0; i < n; i++) { mx = fmax(mx, fabs(a[i])); d = fmax(d, fabs(a[i] - b[i])); }
    return mx > 0 ? d / mx : d;
}

/* Central differences converge: quartering the step changes every matrix by
 * less than 1e-7 of its largest entry (truncation ~ h^2, rounding ~ eps/h). */
static void test_linearize_convergence(void)
{
    rc_vehicle v;
    rc_model *m = load("vehicles/scooter150.yaml", &v);
    rc_trim t;
    rc_trim_solve(m, 20, &t);
    rc_linear a, b;
    rc_linearize(m, &t, RC_LINEARIZE_STEP, &a);
    rc_linearize(m, &t, RC_LINEARIZE_STEP / 4, &b);
    const int nn = RC_NQ * RC_NQ;
    CHECK(max_rel_diff(a.K, b.K, nn) < 1e-7, "K changes by %g", max_rel_diff(a.K, b.K, nn));
    CHECK(max_rel_diff(a.C, b.C, nn) < 1e-7, "C changes by %g", max_rel_diff(a.C, b.C, nn));
    CHECK(max_rel_diff(a.K_road, b.K_road, 2 * RC_NQ) < 1e-7, "K_road changes");
    CHECK(max_rel_diff(a.C_road, b.C_road, 2 * RC_NQ) < 1e-7, "C_road changes");
    /* cyclic coordinates: no force depends on them, so their K columns vanish
     * up to the rounding of positions shifted by the step (1e-12 of max |K|) */
    double kmax = 0;
    for (int i = 0; i < RC_NQ * RC_NQ; i++) kmax = fmax(kmax, fabs(a.K[i]));
    for (int i = 0; i < RC_NQ; i++)
        for (int j = 0; j < RC_NQ; j++)
            if (rc_coord_is_cyclic(j)) CHECK_NEAR(a.K[i * RC_NQ + j], 0, 0, 1e-12 * kmax);
    /* road input enters only through the tyres: K_road(front) on the heave row
     * is the front tyre's radial stiffness (the tyre force is vertical) */
    CHECK_NEAR(a.K_road[RC_Q_Z * 2 + RC_FRONT], v.front_tyre.radial_stiffness, 1e-8, 0);
    CHECK_NEAR(a.K_road[RC_Q_Z * 2 + RC_REAR], v.rear_tyre.radial_stiffness, 1e-8, 0);
    CHECK_NEAR(a.C_road[RC_Q_Z * 2 + RC_FRONT], v.front_tyre.radial_damping, 1e-8, 1e-6);
    /* outputs: saddle x and z rows exist; the saddle rides on the frame, so
     * d(saddle_x)/dx = 1 and d(saddle_z)/dz = 1 */
    int sx = -1, sz = -1;
    for (int r = 0; r < a.n_out; r++) {
        if (!strcmp(a.out_name[r], "saddle_x")) sx = r;
        if (!strcmp(a.out_name[r], "saddle_z")) sz = r;
    }
    CHECK(sx >= 0 && sz >= 0, "saddle outputs missing");
    if (sx >= 0) CHECK_NEAR(a.D[sx * RC_NQ + RC_Q_X], 1, 0, 1e-15);
    if (sz >= 0) CHECK_NEAR(a.D[sz * RC_NQ + RC_Q_Z], 1, 0, 1e-15);
    rc_model_destroy(m);
}

/* A progressive curve through collinear points is the linear spring (Steffen
 * interpolation reproduces straight lines exactly), and free_length is
 * preload = k (free length - installed length): same trim, same K. */
static void test_spring_forms(void)
{
    rc_vehicle v;
    rc_model *m = load("vehicles/scooter150.yaml", &v);
    rc_trim t0;
    rc_trim_solve(m, 20, &t0);
    rc_linear l0;
    rc_linearize(m, &t0, RC_LINEARIZE_STEP, &l0);
    rc_model_destroy(m);

    rc_vehicle vc = v;
    const rc_suspension *r = &v.rear;
    vc.rear.n_curve = 3;
    for (int i = 0; i < 3; i++) {
        vc.rear.curve_travel[i] = 0.04 * i;
        vc.rear.curve_force[i] = r->preload + r->stiffness * 0.04 * i;
    }
    rc_model *mc;
    rc_model_create(&vc, &mc);
    rc_trim tc;
    CHECK(rc_trim_solve(mc, 20, &tc) == RC_OK, "%s", tc.message);
    CHECK_NEAR(tc.forces.travel[RC_REAR], t0.forces.travel[RC_REAR], 1e-9, 0);
    rc_linear lc;
    rc_linearize(mc, &tc, RC_LINEARIZE_STEP, &lc);
    CHECK(max_rel_diff(l0.K, lc.K, RC_NQ * RC_NQ) < 1e-8, "curve K differs by %g",
          max_rel_diff(l0.K, lc.K, RC_NQ * RC_NQ));
    rc_model_destroy(mc);

    /* a steeper curve is a stiffer rear: the swingarm stiffness rises */
    for (int i = 0; i < 3; i++) vc.rear.curve_force[i] = r->preload + 1.5 * r->stiffness * 0.04 * i;
    rc_model_create(&vc, &mc);
    CHECK(rc_trim_solve(mc, 20, &tc) == RC_OK, "%s", tc.message);
    rc_linearize(mc, &tc, RC_LINEARIZE_STEP, &lc);
    CHECK(lc.K[RC_Q_SWINGARM * RC_NQ + RC_Q_SWINGARM] > l0.K[RC_Q_SWINGARM * RC_NQ + RC_Q_SWINGARM],
          "progressive curve is not stiffer");
    rc_model_destroy(mc);
}

/* A variant of `base` whose front suspension has `extra` lines and a free
 * length fl over an installed length of 0.25 m. */
static void write_variant(const char *path, const char *base, const char *extra, double fl)
{
    FILE *f = fopen(path, "w");
    fprintf(f, "extends: %s\nsuspension:\n  front:\n%s    free_length: %.17g\n    installed_length: 0.25\n",
            base, extra, fl);
    fclose(f);
}

/* free_length and installed_length give preload = k (free - installed):
 * the scooter's front preload written that way loads to the same vehicle;
 * preload and free_length together are an error. */
static void test_free_length(void)
{
    rc_vehicle v, w;
    rc_diag_list d = { 0 };
    char base[1024];
    snprintf(base, sizeof base, "%s/vehicles/scooter150.yaml", RC_SOURCE_DIR);
    CHECK(rc_config_load_vehicle(base, &v, &d) == RC_OK, "base");
    char path[] = "/tmp/rc-freelength-XXXXXX";
    close(mkstemp(path));
    double fl = 0.25 + v.front.preload / v.front.stiffness;
    write_variant(path, base, "    preload: 0\n", fl);
    CHECK(rc_config_load_vehicle(path, &w, &d) == RC_ERR_INPUT, "preload with free_length accepted");
    rc_diag_list_clear(&d);
    /* the base's preload is merged in too */
    write_variant(path, base, "", fl);
    CHECK(rc_config_load_vehicle(path, &w, &d) == RC_ERR_INPUT, "merged preload with free_length accepted");
    rc_diag_list_clear(&d);
    /* null removes a key from the base (merge-patch rule) */
    write_variant(path, base, "    preload: null\n", fl);
    CHECK(rc_config_load_vehicle(path, &w, &d) == RC_OK, "free_length variant rejected");
    for (size_t i = 0; i < d.n; i++) fprintf(stderr, "%s\n", d.items[i].message);
    rc_diag_list_clear(&d);
    CHECK_NEAR(w.front.preload, v.front.preload, 1e-12, 0);
    unlink(path);
}

/* The static checks behind a trim failure (rc_trim_static_check) against the
 * trim itself: the spring force the trim finds at rest (0.1 m/s, drag 0.01 %
 * of the 20 m/s value) is what the statics estimate. With the stroke set so
 * the spring holds 0.9x that force at full stroke, the check must report sag
 * beyond the stroke on that end, with the estimated load within 5 % of the
 * trim's (the estimate uses the design geometry, the trim the sagged one:
 * measured 1.4-1.8 % on these vehicles); at 1.1x it must report nothing. A
 * tyre with radial stiffness 1000 times too low (kN/m read as N/m) deflects
 * more than its radius; lift 20 times the weight at 20 m/s lifts a tyre off. */
static void test_trim_diagnosis(void)
{
    const char *files[] = { "vehicles/scooter150.yaml", "vehicles/sport-touring.yaml" };
    for (int k = 0; k < 2; k++) {
        rc_vehicle v;
        rc_model *m = load(files[k], &v);
        rc_trim t;
        CHECK(rc_trim_solve(m, 0.1, &t) == RC_OK, "%s", t.message);
        CHECK(t.failure.check == RC_TRIM_FOUND_NOTHING, "%s: failure %d on success", files[k], t.failure.check);
        rc_trim_failure f;
        rc_trim_static_check(m, 20, &f, NULL, 0);
        CHECK(f.check == RC_TRIM_FOUND_NOTHING, "%s: check %d on a vehicle that trims", files[k], f.check);
        for (int e = 0; e < 2; e++) {
            for (int side = 0; side < 2; side++) {
                rc_vehicle w = v;
                rc_suspension *p = e == 0 ? &w.front : &w.rear;
                double want = (side ? 1.1 : 0.9) * t.forces.spring_force[e];
                if (p->n_curve) continue; /* both shipped vehicles have linear springs */
                p->stroke = (want - p->preload) / p->stiffness;
                rc_model *mw;
                if (rc_model_create(&w, &mw) != RC_OK) exit(1);
                char msg[200];
                rc_trim_static_check(mw, 20, &f, msg, sizeof msg);
                if (side) CHECK(f.check == RC_TRIM_FOUND_NOTHING, "%s end %d at 1.1x: %s", files[k], e, msg);
                else {
                    CHECK(f.check == RC_TRIM_SAG_BEYOND_STROKE && f.end == e, "%s end %d at 0.9x: %d %d %s", files[k],
                          e, f.check, f.end, msg);
                    CHECK_NEAR(f.found, t.forces.spring_force[e], 0.05, 0);
                    CHECK_NEAR(f.limit, want, 1e-12, 1e-9);
                    fprintf(stderr, "%s end %d: estimated %.1f N, trim %.1f N\n", files[k], e, f.found, t.forces.spring_force[e]);
                }
                rc_model_destroy(mw);
            }
        }
        rc_vehicle w = v;
        w.rear_tyre.radial_stiffness /= 1000;
        rc_model *mw;
        if (rc_model_create(&w, &mw) != RC_OK) exit(1);
        rc_trim_static_check(mw, 20, &f, NULL, 0);
        CHECK(f.check == RC_TRIM_TYRE_FLAT && f.end == 1, "%s: soft tyre: %d %d", files[k], f.check, f.end);
        rc_model_destroy(mw);
        w = v;
        w.aero.lift_area = 20 * rc_model_total_mass(m) * G / (0.5 * v.aero.air_density * 400);
        if (rc_model_create(&w, &mw) != RC_OK) exit(1);
        rc_trim_static_check(mw, 20, &f, NULL, 0);
        CHECK(f.check == RC_TRIM_TYRE_OFF && f.found < 0, "%s: lift: %d %g", files[k], f.check, f.found);
        rc_trim_static_check(mw, 0.1, &f, NULL, 0);
        CHECK(f.check == RC_TRIM_FOUND_NOTHING, "%s: lift at rest: %d", files[k], f.check);
        rc_model_destroy(mw);
        rc_model_destroy(m);
    }
}

/* A trim from an earlier trim's state takes the structure the model's last
 * converged solve found (which unknowns and equations are absent) instead of
 * finding it again: the same bits, iterations and wheelbase as on a fresh model,
 * which finds it at that guess. The 2-DOF vehicle has no longitudinal force
 * (slip stiffness 0: both spin rates, the torque and the surge equation
 * absent); the scooter and the sport-touring motorcycle the full system. */
static void test_trim_kept_structure(void)
{
    const char *files[3] = { "tests/data/twodof.yaml", "vehicles/scooter150.yaml", "vehicles/sport-touring.yaml" };
    for (int k = 0; k < 3; k++) {
        rc_vehicle v;
        rc_model *m = load(files[k], &v);
        rc_trim t0;
        CHECK(rc_trim_solve(m, 20, &t0) == RC_OK, "%s", t0.message);
        const double speeds[3] = { 5, 12.5, 35 };
        for (int j = 0; j < 3; j++) {
            rc_model *fresh;
            CHECK(rc_model_create(&v, &fresh) == RC_OK, "model");
            rc_trim a, b;
            CHECK(rc_trim_solve_from(m, speeds[j], &t0.state, &a) == RC_OK, "%s", a.message);
            CHECK(rc_trim_solve_from(fresh, speeds[j], &t0.state, &b) == RC_OK, "%s", b.message);
            CHECK(!memcmp(&a.state, &b.state, sizeof a.state) && a.iterations == b.iterations &&
                      !memcmp(&a.wheelbase, &b.wheelbase, sizeof a.wheelbase),
                  "%s at %g m/s: kept structure %d iterations, z %.17g; found %d, z %.17g", files[k], speeds[j],
                  a.iterations, a.state.q[RC_Q_Z], b.iterations, b.state.q[RC_Q_Z]);
            rc_model_destroy(fresh);
        }
        rc_model_destroy(m);
    }
}

int main(void)
{
    test_trim_kept_structure();
    test_trim_diagnosis();
    test_spring_forms();
    test_free_length();
    test_static_sag();
    test_trim_scooter();
    test_mass_matrix();
    test_linearize_convergence();
    return CHECK_DONE();
}
