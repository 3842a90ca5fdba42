/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Parameter paths (study.h): overrides land on the right field, every other
 * field is untouched, and bad paths or values are errors at the override. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "ridecomfort/ridecomfort.h"
#include "ridecomfort/frf.h"

static rc_vehicle_source *src;

/* Apply one override; the status, and the messages joined by '\n'. */
static rc_status apply1(const char *path, double value, rc_vehicle *v, char *msg, size_t n)
{
    rc_diag_list d = { 0 };
    rc_override o = { path, value, "--set test", 0, 0 };
    rc_status st = rc_vehicle_source_apply(src, &o, 1, v, &d);
    msg[0] = 0;
    for (size_t i = 0; i < d.n; i++) {
        char *s = rc_diag_format(&d, i);
        size_t l = strlen(msg);
        snprintf(msg + l, n - l, "%s\n", s ? s : "");
        free(s);
    }
    rc_diag_list_clear(&d);
    return st;
}

/* An override changes exactly the bytes of its field. */
static void check_field(const char *path, double value, const rc_vehicle *base, size_t offset)
{
    rc_vehicle v;
    char msg[2000];
    rc_status st = apply1(path, value, &v, msg, sizeof msg);
    CHECK(st == RC_OK, "%s: %s", path, msg);
    if (st != RC_OK) return;
    CHECK(*(double *)((char *)&v + offset) == value, "%s not set", path);
    rc_vehicle b = *base;
    *(double *)((char *)&b + offset) = value;
    CHECK(memcmp(&b, &v, sizeof v) == 0, "%s changed other fields", path);
}

static void check_error(const char *path, double value, const char *want)
{
    rc_vehicle v;
    char msg[2000];
    rc_status st = apply1(path, value, &v, msg, sizeof msg);
    CHECK(st == RC_ERR_INPUT, "%s: expected an input error", path);
    CHECK(strstr(msg, want) != NULL, "%s: expected '%s' in:\n%s", path, want, msg);
    CHECK(strncmp(msg, "--set test: error: ", 19) == 0, "%s: the error names the override:\n%s", path, msg);
}

int main(void)
{
    char path[1024];
    rc_diag_list d = { 0 };
    snprintf(path, sizeof path, "%s/vehicles/scooter150.yaml", RC_SOURCE_DIR);
    rc_vehicle base;
    if (rc_config_load_vehicle(path, &base, &d) != RC_OK || rc_vehicle_source_load(path, &src, &d) != RC_OK) {
        fprintf(stderr, "cannot load %s\n", path);
        return 1;
    }
    /* the source without overrides is the file (memset-filled structs compare bytewise) */
    rc_vehicle v;
    CHECK(rc_vehicle_source_apply(src, NULL, 0, &v, &d) == RC_OK, "no overrides");
    CHECK(memcmp(&v, &base, sizeof v) == 0, "no overrides changes nothing");

    check_field("suspension.front.damping", 812.5, &base, offsetof(rc_vehicle, front.damping));
    check_field("bodies.rider.mass", 80, &base, offsetof(rc_vehicle, rider.mass));
    check_field("geometry.swingarm_pivot[1]", 0.4625, &base, offsetof(rc_vehicle, swingarm_pivot.z));
    check_field("tyres.rear.radial_stiffness", 9.1e4, &base, offsetof(rc_vehicle, rear_tyre.radial_stiffness));
    check_field("comfort_points.saddle.position[0]", 0.6, &base, offsetof(rc_vehicle, points[0].position.x));
    check_field("suspension.rear.damper_upper_mount[0]", -0.15, &base, offsetof(rc_vehicle, rear.damper_upper_mount.x));
    /* a value that is not exact in decimal keeps every bit */
    check_field("suspension.rear.damping", 1350.0 / 3.0, &base, offsetof(rc_vehicle, rear.damping));

    /* later overrides win; several at once */
    rc_override two[3] = { { "suspension.front.damping", 500, "a", 0, 0 }, { "suspension.rear.damping", 900, "b", 0, 0 },
                           { "suspension.front.damping", 600, "c", 0, 0 } };
    CHECK(rc_vehicle_source_apply(src, two, 3, &v, &d) == RC_OK, "three overrides");
    CHECK(v.front.damping == 600 && v.rear.damping == 900, "later override wins: %g %g", v.front.damping, v.rear.damping);

    /* an optional key absent from the file is added */
    snprintf(path, sizeof path, "%s/tests/data/twodof.yaml", RC_SOURCE_DIR);
    rc_vehicle_source *s2;
    if (rc_vehicle_source_load(path, &s2, &d) == RC_OK) {
        double x;
        rc_override o = { "tyres.front.rolling_resistance", 0.02, "--set", 0, 0 };
        bool had = rc_vehicle_source_value(s2, o.path, &x);
        rc_status st = rc_vehicle_source_apply(s2, &o, 1, &v, &d);
        CHECK(st == RC_OK && v.front_tyre.rolling_resistance == 0.02, "absent optional key added (had it: %d)", had);
        rc_vehicle_source_destroy(s2);
    }

    /* a point of a progressive spring curve, and its rule (force increasing) */
    snprintf(path, sizeof path, "%s/tests/data/progressive-rear.yaml", RC_SOURCE_DIR);
    rc_vehicle_source *s3;
    CHECK(rc_vehicle_source_load(path, &s3, &d) == RC_OK, "load %s", path);
    if (s3) {
        rc_override o = { "suspension.rear.curve[2][1]", 1900, "--set", 0, 0 };
        CHECK(rc_vehicle_source_apply(s3, &o, 1, &v, &d) == RC_OK && v.rear.curve_force[2] == 1900 &&
              v.rear.n_curve == 3, "curve point set: %g", v.rear.curve_force[2]);
        o.value = 700; /* below the previous point's 800 N */
        rc_diag_list e = { 0 };
        CHECK(rc_vehicle_source_apply(s3, &o, 1, &v, &e) == RC_ERR_INPUT && e.n == 1 &&
              strstr(e.items[0].message, "suspension.rear.curve[2]: expected travel and force to increase"),
              "decreasing curve rejected: %s", e.n ? e.items[0].message : "no error");
        rc_diag_list_clear(&e);
        rc_vehicle_source_destroy(s3);
    }

    double x = 0;
    CHECK(rc_vehicle_source_value(src, "suspension.front.damping", &x) && x == 750, "base value %g", x);
    CHECK(rc_vehicle_source_value(src, "geometry.swingarm_pivot[1]", &x) && x == 0.3406, "base value %g", x); /* as written in vehicles/scooter150.yaml (reproducible refit, issue 10) */
    CHECK(!rc_vehicle_source_value(src, "name", &x), "name is not a number");

    /* errors: each names the override and says what was expected */
    check_error("suspension.front.dampign", 1, "suspension.front.dampign: expected a known key (did you mean 'damping'?)");
    check_error("suspenson.front.damping", 1, "suspenson: expected a known key (did you mean 'suspension'?)");
    check_error("name", 1, "name: expected a numeric key of the vehicle schema, found 'Reference 150 cc scooter'");
    check_error("drive.reaction", 1, "drive.reaction: expected a numeric key of the vehicle schema, found 'swingarm'");
    check_error("suspension.front", 1, "suspension.front: expected a numeric key of the vehicle schema, found a mapping");
    check_error("geometry.swingarm_pivot", 1, "found a sequence");
    check_error("geometry.swingarm_pivot[2]", 1, "geometry.swingarm_pivot: expected an index from 0 to 1, found [2]");
    check_error("geometry.wheelbase[0]", 1, "geometry.wheelbase: expected a sequence to index with [0], found a scalar");
    /* an index into a key the file leaves out (the reference scooter has a
     * linear rear spring, no curve), and into a key the schema does not know */
    check_error("suspension.rear.curve[2][1]", 1900,
                "suspension.rear.curve: expected a sequence to index with [2], found no 'curve' in the vehicle");
    check_error("bodies.rider.position[0]", 1, "bodies.rider.position: expected one of mass, center_of_mass, "
                "pitch_inertia, found unknown key 'position'");
    check_error("bodies.rider.center_of_mas[0]", 1,
                "bodies.rider.center_of_mas: expected a known key (did you mean 'center_of_mass'?)");
    check_error("geometry.wheelbase.x", 1, "geometry.wheelbase: expected a mapping with key 'x', found a scalar");
    check_error("suspension..front", 1, "expected a key path like");
    check_error("suspension.front.damping[", 1, "expected a key path like");
    check_error("", 1, "expected a key path like");
    check_error("suspension.front.damping", -5, "suspension.front.damping: expected a non-negative number (damping coefficient in N s/m), found -5");
    check_error("bodies.frame.mass", 0, "bodies.frame.mass: expected a positive number (mass in kg), found 0");
    check_error("geometry.caster_angle", 1.3, "expected an angle in rad below 1.2");
    /* rules across keys: the physics checks of the schema */
    check_error("geometry.wheelbase", 0.5, "geometry.wheelbase: expected more than the sum of the wheel radii");
    /* a key that exists in the schema but only as an alternative */
    check_error("suspension.front.free_length", 0.3, "expected either preload or free_length, found both");

    /* the premise of the engine's damping shortcut (study.c damping_only):
     * dampers do no work at trim, so the trims and every linear term but the
     * rate terms are bit for bit those of the base, and rc_linearize_rates
     * gives the rest bit for bit */
    rc_vehicle w = base;
    w.front.damping = 500;
    w.rear.damping = 1800;
    w.front_tyre.radial_damping = 100;
    w.rear_tyre.radial_damping = 50;
    rc_model *ma, *mb;
    if (rc_model_create(&base, &ma) == RC_OK && rc_model_create(&w, &mb) == RC_OK) {
        const double speeds[3] = { 14, 20, 26 };
        for (int j = 0; j < 3; j++) {
            rc_trim ta, tb;
            rc_linear la, lb, lr;
            CHECK(rc_trim_solve_from(ma, speeds[j], NULL, &ta) == RC_OK && rc_trim_solve_from(mb, speeds[j], NULL, &tb) == RC_OK,
                  "trims at %g m/s", speeds[j]);
            CHECK(memcmp(&ta.state, &tb.state, sizeof ta.state) == 0 && memcmp(&ta.forces, &tb.forces, sizeof ta.forces) == 0,
                  "trim at %g m/s independent of damping", speeds[j]);
            rc_linearize(ma, &ta, RC_LINEARIZE_STEP, &la);
            rc_linearize(mb, &ta, RC_LINEARIZE_STEP, &lb);
            lr = la;
            rc_linearize_rates(mb, &ta, RC_LINEARIZE_STEP, &lr);
            CHECK(memcmp(&lr, &lb, sizeof lr) == 0, "rate terms alone give the whole linearisation at %g m/s", speeds[j]);
            CHECK(memcmp(la.C, lb.C, sizeof la.C) != 0, "C depends on damping");
        }
        /* the vectorised grid evaluation against the per-point modal sum */
        rc_trim t;
        rc_linear l;
        rc_frf *f;
        if (rc_trim_solve(ma, 20, &t) == RC_OK && rc_linearize(ma, &t, RC_LINEARIZE_STEP, &l) == RC_OK &&
            rc_frf_create(&l, &f) == RC_OK) {
            enum { NF = 401 };
            int sel[4] = { 0, 1, l.n_out, l.n_out + 1 };
            static double _Complex G[NF * 8], P[8];
            rc_frf_eval_grid(f, NF, 0.05, 4, sel, G);
            double worst = 0;
            for (int i = 0; i < NF; i++) {
                rc_frf_eval_outputs(f, i * 0.05, 4, sel, P);
                for (int k = 0; k < 8; k++) {
                    double e = cabs(G[i * 8 + k] - P[k]) / (cabs(P[k]) + 1e-300);
                    if (i > 0 && e > worst) worst = e;
                    if (i == 0) CHECK(G[k] == 0, "grid FRF at 0 Hz is 0");
                }
            }
            /* rounding of two forms of the same 11-term modal sum (the grid puts each
             * conjugate pair over one denominator): measured 1.7e-13 (1.0e-13 before
             * the pairing), well below 1e-12 */
            CHECK(worst < 1e-12, "grid FRF differs from rc_frf_eval_outputs by %g relative", worst);
            /* the layout by output: the same values, bit for bit */
            static double _Complex S[NF * 8];
            rc_frf_eval_grid_split(f, NF, 0.05, 4, sel, S);
            int moved = 0;
            for (int i = 0; i < NF; i++)
                for (int k = 0; k < 8; k++) moved += memcmp(&S[k * NF + i], &G[i * 8 + k], sizeof S[0]) != 0;
            CHECK(moved == 0, "split grid layout changes %d of %d values", moved, NF * 8);
            /* the engine's FRF (compact QR instead of dgeev) against rc_frf_create
             * at the three mission speeds: the same FRF to the rounding of two
             * eigen-decompositions (eigenvalues agree to 1e-15 relative). Measured
             * 2.6e-10 at most (relative to |H| + 1e-6 max |H|), at the saddle_x
             * and tyre-load notches below 1 Hz where dgeev's own FRF differs from
             * the direct zgesv solve by as much (2.6e-10); peaks agree to 1e-13 */
            for (int j = 0; j < 3; j++) {
                rc_trim tj;
                rc_linear lj;
                rc_frf *fa, *fb;
                if (rc_trim_solve(ma, speeds[j], &tj) != RC_OK) continue;
                rc_linearize(ma, &tj, RC_LINEARIZE_STEP, &lj);
                CHECK(rc_frf_create(&lj, &fa) == RC_OK && rc_frf_create_fast(&lj, &fb) == RC_OK, "FRFs at %g m/s", speeds[j]);
                rc_frf_eval_grid_split(fa, NF, 0.05, 4, sel, G);
                rc_frf_eval_grid_split(fb, NF, 0.05, 4, sel, S);
                double err = 0, top = 0;
                for (int k = 0; k < 8; k++)
                    for (int i = 1; i < NF; i++) top = fmax(top, cabs(G[k * NF + i]));
                for (int k = 0; k < 8; k++)
                    for (int i = 1; i < NF; i++) {
                        double e = cabs(S[k * NF + i] - G[k * NF + i]) / (cabs(G[k * NF + i]) + 1e-6 * top);
                        if (e > err) err = e;
                    }
                CHECK(err < 1e-9, "fast FRF at %g m/s differs from dgeev's by %g relative", speeds[j], err);
                rc_frf_destroy(fa);
                rc_frf_destroy(fb);
            }
            rc_frf_destroy(f);
        }
        rc_model_destroy(ma);
        rc_model_destroy(mb);
    }

    rc_vehicle_source_destroy(src);
    rc_diag_list_clear(&d);
    return CHECK_DONE();
}
