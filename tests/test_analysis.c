/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The analysis pipeline on the reference scooter: Table 3 of the paper,
 * convergence of the speed quadrature, the re-linearisation claim, and the
 * index integrals on closed-form spectra. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "ridecomfort/ridecomfort.h"
#include "ridecomfort/analysis.h"

static rc_model *model;
static rc_mission missions[4];
static const char *const names[4] = { "uniform", "mean-speed", "main-road", "urban" };

static void setup(void)
{
    char path[1024];
    rc_vehicle v;
    rc_diag_list d = { 0 };
    snprintf(path, sizeof path, "%s/vehicles/scooter150.yaml", RC_SOURCE_DIR);
    CHECK(rc_config_load_vehicle(path, &v, &d) == RC_OK, "vehicle");
    for (int k = 0; k < 4; k++) {
        snprintf(path, sizeof path, "%s/vehicles/missions/%s.yaml", RC_SOURCE_DIR, names[k]);
        CHECK(rc_config_load_mission(path, &missions[k], &d) == RC_OK, "%s", names[k]);
    }
    rc_diag_list_clear(&d);
    rc_model_create(&v, &model);
}

static rc_results *run(const rc_mission *ms, bool relin)
{
    rc_analysis_options o = rc_analysis_defaults();
    o.relinearize = relin;
    rc_results *r = NULL;
    char why[300];
    rc_status st = rc_analyze(model, ms, 4, &o, &r, why, sizeof why);
    CHECK(st == RC_OK, "analyze: %s: %s", rc_status_str(st), why);
    return r;
}

/* Table 3 (Cossalter et al. 2006): I0 = 315.0, 316.8, 345.4, 280.1 and
 * Q0 = 16.6, 16.3, 19.0, 13.8 for uniform, mean-speed, main-road, urban.
 * I0 within +-10 % in absolute terms (the road convention of
 * conventions.md), ratios to the mean-speed mission within +-2 % (issue 10);
 * the absolute Q0 is not comparable (Cauchy-Schwarz: Q0 >= I0 / 40^(1/4)). */
static void test_table3(const rc_results *r)
{
    const rc_indices *u = &r->missions[0].idx, *b = &r->missions[1].idx, *m = &r->missions[2].idx,
                     *c = &r->missions[3].idx;
    CHECK_NEAR(m->index_I0 / b->index_I0, 345.4 / 316.8, 0.02, 0);
    CHECK_NEAR(c->index_I0 / b->index_I0, 280.1 / 316.8, 0.02, 0);
    CHECK_NEAR(m->index_Q0 / b->index_Q0, 19.0 / 16.3, 0.02, 0);
    CHECK_NEAR(c->index_Q0 / b->index_Q0, 13.8 / 16.3, 0.02, 0);
    static const double paper_I0[4] = { 315.0, 316.8, 345.4, 280.1 };
    for (int k = 0; k < 4; k++) {
        CHECK_NEAR(r->missions[k].idx.index_I0, paper_I0[k], 0.10, 0);
        /* Cauchy-Schwarz on [0, 20 Hz]: Q0 >= I0 / (2 * 20)^(1/4) */
        CHECK(r->missions[k].idx.index_Q0 >= r->missions[k].idx.index_I0 / pow(40, 0.25), "Q0 bound");
    }
    CHECK_NEAR(u->index_I0 / b->index_I0, 1, 0.02, 0);
    CHECK_NEAR(u->index_Q0 / b->index_Q0, 1, 0.02, 0);
    /* I0 = I / sqrt(S0) with the average road's S0 = 64e-6 */
    CHECK_NEAR(b->index_I0, b->index_I / sqrt(64e-6), 1e-14, 0);
    for (int k = 0; k < 4; k++) {
        CHECK(!strcmp(r->missions[k].mission.name, names[k]), "mission order");
        CHECK(isfinite(r->missions[k].idx.index_Q0) && r->missions[k].idx.index_Q0 > 0, "Q0");
    }
    /* each mission is linearised at its mean speed */
    CHECK_NEAR(r->missions[2].speed_lin, 5 + 30 * 4.59 / 6.56, 1e-12, 0);
}

/* Doubling the speed quadrature's panels changes no index by more than
 * 1e-6 relative (conventions.md). */
static void test_quadrature_convergence(const rc_results *r)
{
    rc_mission fine[4];
    for (int k = 0; k < 4; k++) {
        fine[k] = missions[k];
        fine[k].quad_panels = 2 * missions[k].quad_panels;
    }
    rc_results *r2 = run(fine, false);
    if (!r2) return;
    for (int k = 0; k < 4; k++) {
        const rc_indices *a = &r->missions[k].idx, *b = &r2->missions[k].idx;
        CHECK_NEAR(b->index_I, a->index_I, 1e-6, 0);
        CHECK_NEAR(b->index_I0, a->index_I0, 1e-6, 0);
        CHECK_NEAR(b->index_Q, a->index_Q, 1e-6, 0);
        CHECK_NEAR(b->index_Q0, a->index_Q0, 1e-6, 0);
    }
    rc_results_destroy(r2);
}

/* The paper: linearising at other speeds changes the index by under 1 %. */
static void test_relinearize(void)
{
    rc_results *r = run(missions, true);
    if (!r) return;
    for (int k = 0; k < 4; k++) {
        const rc_mission_result *m = &r->missions[k];
        CHECK(m->relinearized, "relinearized");
        CHECK_NEAR(m->relin_I0, m->fixed_I0, 0.01, 0);
        CHECK_NEAR(m->relin_Q0, m->fixed_Q0, 0.01, 0);
        /* the fixed-node quadrature agrees with the weights method */
        CHECK_NEAR(m->fixed_I0, m->idx.index_I0, 2e-3, 0);
    }
    rc_results_destroy(r);
}

/* Closed forms of the index integrals: with no weighting and flat spectra
 * Gxx = a, Gzz = b up to fmax, I^2 = (kx^2 a + kz^2 b) fmax and
 * Q^4 = (kx^4 a^2 + kz^4 b^2) fmax; fmax off the grid exercises the
 * interpolated last interval. */
static void test_index_integrals(void)
{
    rc_mission m = rc_mission_defaults();
    m.weight_x = m.weight_z = RC_W_NONE;
    m.freq_max = 19.97;
    enum { N = 401 };
    double gx[N], gz[N];
    for (int i = 0; i < N; i++) { gx[i] = 0.3; gz[i] = 2.0; }
    rc_indices ix = rc_indices_compute(&m, N, 0.05, gx, gz);
    double I2 = (1.4 * 1.4 * 0.3 + 2.0) * 19.97, Q4 = (pow(1.4, 4) * 0.09 + 4.0) * 19.97;
    CHECK_NEAR(ix.index_I, sqrt(I2), 1e-12, 0);
    CHECK_NEAR(ix.index_Q, pow(Q4, 0.25), 1e-12, 0);
    CHECK_NEAR(ix.index_I0, sqrt(I2 / 64e-6), 1e-12, 0); /* average road: Table 2's 64e-6 m^3 */
    /* every road type is normalised by its level at Omega0 = 1/(2 pi) cycle/m:
     * ISO 8608 class C, 256e-6 m^3 at 0.1 cycle/m with slope -2, has there
     * 256e-6 (0.1 * 2 pi)^2 m^3 (conventions.md, Road) */
    rc_road_from_class("C", &m.road);
    rc_indices ic = rc_indices_compute(&m, N, 0.05, gx, gz);
    CHECK_NEAR(ic.index_I0, sqrt(I2 / (256e-6 * pow(0.2 * M_PI, 2))), 1e-12, 0);
    CHECK_NEAR(ic.index_Q0, pow(Q4, 0.25) / sqrt(256e-6 * pow(0.2 * M_PI, 2)), 1e-12, 0);
    CHECK_NEAR(ix.rms_x, sqrt(1.96 * 0.3 * 19.97), 1e-12, 0);
    /* ISO 2631-1 C.2.3 bands and the estimated VDV 1.4 a T^(1/4) */
    CHECK(!strcmp(rc_comfort_band(0.2), "not uncomfortable"), "band");
    CHECK(!strcmp(rc_comfort_band(0.55), "a little uncomfortable / fairly uncomfortable"), "band");
    CHECK(!strcmp(rc_comfort_band(3), "extremely uncomfortable"), "band");
    CHECK_NEAR(rc_estimated_vdv(0.5, 3600), 1.4 * 0.5 * pow(3600, 0.25), 1e-14, 0);
}

int main(void)
{
    setup();
    rc_results *r = run(missions, false);
    if (r) {
        test_table3(r);
        test_quadrature_convergence(r);
        rc_results_destroy(r);
    }
    test_relinearize();
    test_index_integrals();
    rc_model_destroy(model);
    return CHECK_DONE();
}
