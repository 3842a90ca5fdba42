/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Rig tests: the UFF 58 and CSV readers on hand-written files (one per header
 * variant the reader accepts), their unit conversions, the interpolation,
 * and every malformed file in tests/data/bad-rig/ rejected with exactly the
 * messages of its .expected file. */
#include <complex.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "bad_inputs.h"
#include "ridecomfort/ridecomfort.h"

static bool load(const char *rel, rc_rig_test *t)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/tests/data/rig/%s", RC_SOURCE_DIR, rel);
    rc_diag_list d = { 0 };
    rc_status st = rc_config_load_rig(path, t, &d);
    CHECK(st == RC_OK, "%s: %s", rel, rc_status_str(st));
    for (size_t i = 0; i < d.n; i++) {
        char *s = rc_diag_format(&d, i);
        fprintf(stderr, "%s\n", s);
        free(s);
    }
    rc_diag_list_clear(&d);
    return st == RC_OK;
}

static int out_index(const rc_rig_test *t, const char *name)
{
    for (int o = 0; o < t->n_out; o++)
        if (!strcmp(t->out_name[o], name)) return o;
    return -1;
}

static double complex at(const rc_rig_test *t, int i, int o, int k) { return t->H[((size_t)i * t->n_out + o) * 2 + k]; }

/* The value each hand-written file stores for output o (0 saddle_x, 1
 * saddle_z) and pad p: 0.1 (o + 1) + 0.01 (p + 1) (see the generator in the
 * file headers' ID lines: the numbers are written into the files). */
static double c_of(int o, int p) { return 0.1 * (o + 1) + 0.01 * (p + 1); }

/* Complex single precision, even abscissa 1..5 Hz, acceleration (m/s^2)
 * over displacement (m): stored H = c f - i c f^2, no conversion. */
static void test_single_even(void)
{
    rc_rig_test t;
    if (!load("single-even.yaml", &t)) return;
    CHECK(t.n_f == 5 && t.n_out == 2 && t.n_acc == 2 && !t.tyre_loads && !t.has_coherence, "layout");
    CHECK_NEAR(t.wheelbase, 1.3, 0, 0);
    CHECK_NEAR(t.speed, 0, 0, 0);
    int names[2] = { out_index(&t, "saddle_x"), out_index(&t, "saddle_z") };
    CHECK(names[0] == 0 && names[1] == 1, "output order %d %d", names[0], names[1]);
    for (int i = 0; i < t.n_f; i++) {
        double f = 1 + i;
        CHECK_NEAR(t.freq[i], f, 1e-12, 0);
        for (int o = 0; o < 2; o++)
            for (int p = 0; p < 2; p++) {
                double complex h = at(&t, i, o, p);
                /* E13.5 keeps 6 significant digits */
                CHECK_NEAR(creal(h), c_of(o, p) * f, 1e-5, 0);
                CHECK_NEAR(cimag(h), -c_of(o, p) * f * f, 1e-5, 0);
                CHECK_NEAR(t.coh[((size_t)i * 2 + o) * 2 + p], 1, 0, 0);
            }
    }
    rc_rig_test_free(&t);
}

/* Complex double, uneven abscissa, acceleration in g over displacement in
 * mm: H = (c 1e-3 f + i 2e-3 f) * 9.80665 / 1e-3 (g = 9.80665 m/s^2 exactly). */
static void test_double_uneven(void)
{
    rc_rig_test t;
    if (!load("double-uneven.yaml", &t)) return;
    static const double f[6] = { 0.5, 1, 2, 4, 8, 16 };
    CHECK(t.n_f == 6, "n_f %d", t.n_f);
    for (int i = 0; i < t.n_f && t.n_f == 6; i++) {
        CHECK_NEAR(t.freq[i], f[i], 1e-5, 0);
        for (int o = 0; o < 2; o++)
            for (int p = 0; p < 2; p++) {
                double complex h = at(&t, i, o, p), want = (c_of(o, p) * 1e-3 * f[i] + I * 2e-3 * f[i]) * 9.80665e3;
                CHECK_NEAR(creal(h), creal(want), 1e-11, 0);
                CHECK_NEAR(cimag(h), cimag(want), 1e-11, 0);
            }
    }
    rc_rig_test_free(&t);
}

/* Magnitude and phase (degrees) pairs, transmissibility acceleration over pad
 * acceleration: H_a/d = -w^2 |T| e^{i phase}; saddle_z's response is -Z in
 * the file, so its sign flips. Outputs in the order of the description. */
static void test_magphase(void)
{
    rc_rig_test t;
    if (!load("magphase-transmissibility.yaml", &t)) return;
    CHECK(!strcmp(t.out_name[0], "saddle_z") && !strcmp(t.out_name[1], "saddle_x"), "order");
    for (int i = 0; i < t.n_f; i++) {
        double f = 1 + 0.5 * i, w = 2 * M_PI * f;
        for (int j = 0; j < 2; j++) {
            int o = j == 0 ? 1 : 0; /* file order: saddle_x (o 0), then saddle_z (o 1, -Z) */
            for (int p = 0; p < 2; p++) {
                double complex want = (o == 1 ? -1 : 1) * -w * w * c_of(o, p) * f * cexp(I * 30 * f * M_PI / 180);
                double complex h = at(&t, i, j, p);
                CHECK_NEAR(creal(h), creal(want), 2e-5, 1e-9);
                CHECK_NEAR(cimag(h), cimag(want), 2e-5, 1e-9);
            }
        }
    }
    rc_rig_test_free(&t);
}

/* Velocity over displacement (times i w), tyre loads in kN/m, a units dataset
 * 164 in SI (its factors 1: every label applies as written), an ordinary coherence (saddle_z, front pad) and a multiple
 * coherence (saddle_x, both pads). */
static void test_velocity_coherence(void)
{
    rc_rig_test t;
    if (!load("velocity-coherence.yaml", &t)) return;
    CHECK(t.n_out == 4 && t.n_acc == 2 && t.tyre_loads && t.has_coherence, "layout");
    CHECK(!strcmp(t.out_name[2], "front_tyre_load") && !strcmp(t.out_name[3], "rear_tyre_load"), "loads last");
    CHECK_NEAR(t.static_load[0], 700, 0, 0);
    CHECK_NEAR(t.static_load[1], 900, 0, 0);
    static const double coh_z[5] = { 0.9, 0.8, 0.7, 0.95, 1.0 }, coh_x[5] = { 0.5, 0.6, 0.7, 0.8, 0.9 };
    for (int i = 0; i < t.n_f; i++) {
        double f = 0.25 * i, w = 2 * M_PI * f;
        for (int o = 0; o < 2; o++)
            for (int p = 0; p < 2; p++) {
                double complex want = I * w * (c_of(o, p) + 0.5 * I);
                CHECK_NEAR(creal(at(&t, i, o, p)), creal(want), 1e-5, 1e-12);
                CHECK_NEAR(cimag(at(&t, i, o, p)), cimag(want), 1e-5, 1e-12);
            }
        for (int p = 0; p < 2; p++) {
            /* force over displacement: no derivative, kN -> N */
            CHECK_NEAR(creal(at(&t, i, 2, p)), 1e3 * (1 + p), 1e-9, 0);
            CHECK_NEAR(cimag(at(&t, i, 2, p)), -2e3, 1e-9, 0);
        }
        CHECK_NEAR(t.coh[((size_t)i * 4 + 1) * 2 + 0], coh_z[i], 1e-6, 0);
        CHECK_NEAR(t.coh[((size_t)i * 4 + 1) * 2 + 1], 1, 0, 0);
        CHECK_NEAR(t.coh[((size_t)i * 4 + 0) * 2 + 0], coh_x[i], 1e-6, 0);
        CHECK_NEAR(t.coh[((size_t)i * 4 + 0) * 2 + 1], coh_x[i], 1e-6, 0);
    }
    rc_rig_test_free(&t);
}

/* A units dataset 164 in feet and pounds force (factors 3.28083989501312334
 * ft per m, 0.224808943099710480 lbf per N: the I-DEAS BG system as the
 * description's example gives it). Each ordinate holds c f - i c f^2 (c as
 * written in the file, E13.5) in file units of length^a force^b, a and b the
 * record's exponents, so SI = file / factor^a...; where the exponents are 0
 * the label gives the units (m, mm, g, kN). */
static void test_units164(void)
{
    rc_rig_test t;
    if (!load("units164.yaml", &t)) return;
    CHECK(t.n_out == 4 && t.tyre_loads, "layout");
    const double ft = 1 / 3.28083989501312334, lbf = 1 / 2.24808943099710480e-01;
    /* [output][pad]: c and the scale to SI of numerator / denominator, and the power of i w */
    static const double c[4][2] = { { 0.11, 0.12 }, { 0.21, 0.22 }, { 0.31, 0.32 }, { 0.41, 0.42 } };
    const double scale[4][2] = {
        { ft / 1, ft / ft },             /* ft/s^2 (exponent 1) over m (label); over ft (exponent 1) */
        { ft / 1e-3, 9.80665 / ft },     /* ft/s (exponent 1) over mm (label); g (label) over ft */
        { lbf / ft, 1e3 / 1 },           /* lbf (force exponent 1) over ft; kN (label) over m */
        { lbf / 1, lbf / ft },           /* lbf over m; lbf over ft */
    };
    for (int i = 0; i < t.n_f; i++) {
        double f = 1 + i;
        CHECK_NEAR(t.freq[i], f, 1e-12, 0);
        for (int o = 0; o < 4; o++)
            for (int p = 0; p < 2; p++) {
                double complex want = scale[o][p] * c[o][p] * (f - I * f * f);
                if (o == 1 && p == 0) want *= I * 2 * M_PI * f; /* velocity over displacement */
                CHECK_NEAR(creal(at(&t, i, o, p)), creal(want), 1e-5, 0);
                CHECK_NEAR(cimag(at(&t, i, o, p)), cimag(want), 1e-5, 0);
            }
    }
    rc_rig_test_free(&t);
}

/* Data types 0 (unknown) and 1 (general) read from their units labels:
 * mm/s^2 over m, so H = 1e-3 times the stored values of single-even.uff. */
static void test_general_type(void)
{
    rc_rig_test t;
    if (!load("general-type-labels.yaml", &t)) return;
    for (int i = 0; i < t.n_f; i++) {
        double f = 1 + i;
        CHECK_NEAR(creal(at(&t, i, 1, 0)), 1e-3 * c_of(1, 0) * f, 1e-5, 0);
        CHECK_NEAR(cimag(at(&t, i, 1, 0)), -1e-3 * c_of(1, 0) * f * f, 1e-5, 0);
    }
    rc_rig_test_free(&t);
}

/* A coherence record under the function type the description names (9). */
static void test_coherence_type(void)
{
    rc_rig_test t;
    if (!load("coherence-type.yaml", &t)) return;
    static const double want[5] = { 0.6, 0.7, 0.8, 0.9, 0.95 }; /* the values in the file */
    CHECK(t.has_coherence, "coherence read");
    for (int i = 0; i < t.n_f; i++) {
        CHECK_NEAR(t.coh[((size_t)i * 2 + 1) * 2 + 1], want[i], 1e-6, 0); /* saddle_z, rear pad */
        CHECK_NEAR(t.coh[((size_t)i * 2 + 1) * 2 + 0], 1, 0, 0);
    }
    rc_rig_test_free(&t);
}

/* CSV: re/im and mag/phase columns, a coherence column, units in the header. */
static void test_csv(void)
{
    rc_rig_test t;
    if (!load("csv.yaml", &t)) return;
    CHECK(t.format == RC_RIG_CSV && t.n_f == 3 && t.n_out == 2, "layout");
    CHECK_NEAR(t.speed, 3, 0, 0);
    CHECK_NEAR(t.wheelbase, 1.25, 0, 0);
    /* row 2 of frf.csv: 1 Hz */
    CHECK_NEAR(creal(at(&t, 1, 0, 0)), 1.5, 0, 0);
    CHECK_NEAR(cimag(at(&t, 1, 0, 1)), 4.5, 0, 0);
    CHECK_NEAR(creal(at(&t, 1, 1, 0)), -5.5, 1e-12, 0);   /* 5.5 at 180 deg */
    CHECK_NEAR(cimag(at(&t, 0, 1, 1)), -6, 1e-12, 0);     /* 6 at -90 deg */
    CHECK_NEAR(t.coh[(1 * 2 + 1) * 2 + 0], 0.75, 0, 0);
    CHECK_NEAR(t.coh[(1 * 2 + 1) * 2 + 1], 1, 0, 0);
    rc_rig_test_free(&t);
}

/* Interpolation: exact at measured points; between them log-magnitude and
 * phase linear (a pure e^{i a f} with |H| = e^{b f} is reproduced exactly);
 * f^2 below the band; nothing above it. */
static void test_interp(void)
{
    rc_rig_test t;
    memset(&t, 0, sizeof t);
    t.n_f = 4;
    t.n_out = 1;
    t.low_band_max = 1;
    double x[4] = { 0.5, 1.5, 2.0, 3.1 }; /* steps below pi / 2.5 Hz: the half-turn assumption */
    double complex H[8];
    double coh[8];
    for (int i = 0; i < 4; i++)
        for (int k = 0; k < 2; k++) {
            H[i * 2 + k] = cexp((0.3 + 2.5 * I) * x[i] + k);
            coh[i * 2 + k] = 0.5 + 0.1 * i;
        }
    t.freq = x;
    t.H = H;
    t.coh = coh;
    double complex h;
    double c;
    for (double f = 0.5; f <= 3.1; f += 0.05) {
        CHECK(rc_rig_interp(&t, 0, 1, f, &h, &c), "inside at %g", f);
        double complex want = cexp((0.3 + 2.5 * I) * f + 1);
        CHECK_NEAR(creal(h), creal(want), 1e-10, 1e-10);
        CHECK_NEAR(cimag(h), cimag(want), 1e-10, 1e-10);
    }
    CHECK(rc_rig_interp(&t, 0, 0, 0.25, &h, &c), "below the band");
    CHECK_NEAR(cabs(h), cabs(H[0]) * 0.25, 1e-12, 0);     /* (0.25 / 0.5)^2 */
    CHECK_NEAR(carg(h), carg(H[0]), 1e-12, 0);
    CHECK(rc_rig_interp(&t, 0, 0, 0, &h, &c) && h == 0, "zero at 0 Hz");
    CHECK(!rc_rig_interp(&t, 0, 0, 3.11, &h, &c), "refuses above the band");
    CHECK(rc_rig_interp(&t, 0, 0, 1.0, &h, &c), "coherence");
    CHECK_NEAR(c, 0.55, 1e-12, 0);
    t.low_band_max = 0.4;
    CHECK(!rc_rig_interp(&t, 0, 0, 0.25, &h, &c), "refuses below a band starting above low_band_max");
}

/* A malformed rig test is rejected with nothing left allocated. */
static rc_status load_bad(const char *path, const char *name, rc_diag_list *d, void *user)
{
    (void)user;
    rc_rig_test t;
    rc_status st = rc_config_load_rig(path, &t, d);
    CHECK(t.H == NULL && t.freq == NULL, "%s: arrays left after an error", name);
    return st;
}

static void test_bad(void)
{
    check_bad_inputs("bad-rig", 15, load_bad, NULL);
}

int main(void)
{
    test_single_even();
    test_double_uneven();
    test_magphase();
    test_velocity_coherence();
    test_units164();
    test_coherence_type();
    test_general_type();
    test_csv();
    test_interp();
    test_bad();
    return CHECK_DONE();
}
