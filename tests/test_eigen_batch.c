/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The interleaved eigen-decompositions (rc_eigen_small_n) and FRF set-up
 * (rc_frf_create_fast_n) give the bits of one problem at a time: the state
 * matrices of three shipped vehicles at four speeds, in batches of 4, 3 and
 * 2, with problems that decline (a NaN, a doubled spectrum) among them; and
 * the FRFs of three speeds with a mass matrix that is not positive definite
 * among them; and the engine's linearisation without the cyclic
 * coordinates' columns (rc_linearize_noncyclic) giving the state space,
 * FRF and modes of rc_linearize, bit for bit (also with a kept mass matrix
 * factor, rc_statespace_build_with), and the engine's modal table
 * (rc_modes_table_fast) those modes without shapes and names; and a model made again for
 * another vehicle (rc_model_renew, the engine's) trimming as a new one.
 * Linked with the model's static library (all are private). */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "ridecomfort/ridecomfort.h"
#include "ridecomfort/frf.h"
#include "eigen.h"
#include "frf_batch.h"
#include "linearize_private.h"
#include "modes_private.h"
#include "model_renew.h"
#include "ridecomfort/modes.h"
#include "statespace.h"

enum { NV = 3, NS = 4, NP = NV * NS + 2 };

static const char *const vehicles[NV] = { "scooter150", "sport-touring", "scooter150-refit1" };
static const double speeds[NS] = { 8, 14, 20, 26 };

static rc_linear lin[NV * NS];
static double A[NP][RC_NS_MAX * RC_NS_MAX];
static int order[NP];

static bool same_frf(const rc_frf *f, const rc_frf *g);

/* rc_linearize_noncyclic against rc_linearize's *full at the trim t of m: every
 * term the same bits but the cyclic coordinates' columns of K and Lq, which
 * are 0; the same state space, fast FRF and fast modes, bit for bit. */
static void noncyclic(const rc_model *m, const rc_trim *t, const rc_linear *full, const char *what)
{
    rc_linear l;
    CHECK(rc_linearize_noncyclic(m, t, RC_LINEARIZE_STEP, &l) == RC_OK, "%s", what);
    rc_linear f = *full;
    bool zeros = true;
    for (int c = 0; c < RC_NQ; c++) {
        if (!rc_coord_is_cyclic(c)) continue;
        for (int i = 0; i < RC_NQ; i++) {
            zeros &= l.K[i * RC_NQ + c] == 0;
            f.K[i * RC_NQ + c] = 0;
        }
        for (int w = 0; w < 2; w++) {
            zeros &= l.Lq[w * RC_NQ + c] == 0;
            f.Lq[w * RC_NQ + c] = 0;
        }
    }
    CHECK(zeros, "%s: the cyclic columns are 0", what);
    CHECK(memcmp(&f, &l, sizeof l) == 0, "%s: a term other than the cyclic columns differs", what);
    rc_statespace sf, sl;
    CHECK(rc_statespace_build(full, &sf) == RC_OK && rc_statespace_build(&l, &sl) == RC_OK &&
              memcmp(&sf, &sl, sizeof sf) == 0, "%s: state spaces differ", what);
    /* a kept factor of the same mass matrix gives the same state space; one
     * of another mass matrix is not taken */
    rc_mass_factor kept, other;
    rc_linear l2 = l;
    l2.M[0] *= 1.5;
    rc_statespace sk, so;
    CHECK(rc_mass_factor_make(full, &kept) == RC_OK && rc_mass_factor_make(&l2, &other) == RC_OK &&
              rc_statespace_build_with(&l, &kept, &sk) == RC_OK && memcmp(&sk, &sl, sizeof sk) == 0 &&
              rc_statespace_build_with(&l, &other, &so) == RC_OK && memcmp(&so, &sl, sizeof so) == 0,
          "%s: a state space with a kept mass factor differs", what);
    rc_frf *hf = NULL, *hl = NULL;
    CHECK(rc_frf_create_fast(full, &hf) == RC_OK && rc_frf_create_fast(&l, &hl) == RC_OK && same_frf(hf, hl),
          "%s: FRFs differ", what);
    rc_frf_destroy(hf);
    rc_frf_destroy(hl);
    rc_modes mf, ml;
    CHECK(rc_modes_compute_fast(m, t, full, &mf) == RC_OK && rc_modes_compute_fast(m, t, &l, &ml) == RC_OK &&
              memcmp(&mf, &ml, sizeof mf) == 0, "%s: modes differ", what);
    /* the engine's table: the same modes without shapes and names */
    rc_modes mt;
    CHECK(rc_modes_table_fast(m, t, &l, NULL, &mt) == RC_OK, "%s: modal table", what);
    for (int i = 0; i < ml.n; i++) {
        memset(ml.mode[i].shape_re, 0, sizeof ml.mode[i].shape_re);
        memset(ml.mode[i].shape_im, 0, sizeof ml.mode[i].shape_im);
        memset(ml.mode[i].name, 0, sizeof ml.mode[i].name);
    }
    CHECK(memcmp(&ml, &mt, sizeof ml) == 0, "%s: the modal table differs from the modes but for shapes and names",
          what);
}

/* The linearisations of every vehicle at every speed and their state matrices. */
static int load(void)
{
    int np = 0;
    for (int v = 0; v < NV; v++) {
        char path[512];
        snprintf(path, sizeof path, "%s/vehicles/%s.yaml", RC_SOURCE_DIR, vehicles[v]);
        rc_vehicle veh;
        rc_diag_list d = { 0 };
        rc_model *m;
        rc_status st = rc_config_load_vehicle(path, &veh, &d);
        rc_diag_list_clear(&d);
        CHECK(st == RC_OK && rc_model_create(&veh, &m) == RC_OK, "%s", vehicles[v]);
        if (st != RC_OK) continue;
        for (int j = 0; j < NS; j++) {
            rc_trim t;
            rc_statespace ss;
            rc_linear *l = &lin[v * NS + j];
            bool ok = rc_trim_solve(m, speeds[j], &t) == RC_OK && rc_linearize(m, &t, RC_LINEARIZE_STEP, l) == RC_OK &&
                      rc_statespace_build(l, &ss) == RC_OK;
            CHECK(ok, "%s at %g m/s", vehicles[v], speeds[j]);
            char what[96];
            snprintf(what, sizeof what, "%s at %g m/s", vehicles[v], speeds[j]);
            if (ok) noncyclic(m, &t, l, what);
            memcpy(A[np], ss.A, sizeof ss.A);
            order[np++] = ss.ns;
        }
        rc_model_destroy(m);
    }
    return np;
}

/* Two problems that rc_eigen_small declines, of order 10: a NaN entry, and
 * blockdiag(P, P) under the similarity [[I, E], [0, I]] (E diagonal), whose
 * eigenvalues are P's twice (not distinct) but whose form is dense. */
static void declining(int np)
{
    double (*N)[10] = (double (*)[10])A[np], (*D)[10] = (double (*)[10])A[np + 1];
    const double P[5][5] = { { -1, 2, 0, 0.5, 0 }, { -3, -0.4, 1, 0, 0 }, { 0, -1, -2, 1, 0.3 },
                             { 0.2, 0, -1, -0.5, 2 }, { 0, 0.1, 0, -4, -1 } };
    memset(A[np], 0, sizeof A[np]);
    memset(A[np + 1], 0, sizeof A[np + 1]);
    for (int i = 0; i < 10; i++) N[i][(i + 1) % 10] = 1;
    N[3][4] = NAN;
    for (int i = 0; i < 5; i++)
        for (int j = 0; j < 5; j++) {
            D[i][j] = D[i + 5][j + 5] = P[i][j];
            D[i][j + 5] = P[i][j] * (j + 1) - (i + 1) * P[i][j]; /* -P E + E P, upper right */
        }
    order[np] = order[np + 1] = 10;
}

/* rc_eigen_small_n of the problems idx[0..cnt-1] against rc_eigen_small of each. */
static void batch(int cnt, const int *idx)
{
    const double *a[RC_EIGEN_BATCH_MAX];
    double complex lam[RC_EIGEN_BATCH_MAX][RC_NS_MAX], V[RC_EIGEN_BATCH_MAX][RC_NS_MAX * RC_NS_MAX];
    double complex *lp[RC_EIGEN_BATCH_MAX], *vp[RC_EIGEN_BATCH_MAX];
    int n[RC_EIGEN_BATCH_MAX];
    bool ok[RC_EIGEN_BATCH_MAX];
    for (int i = 0; i < cnt; i++) {
        a[i] = A[idx[i]];
        n[i] = order[idx[i]];
        lp[i] = lam[i];
        vp[i] = V[i];
    }
    rc_eigen_small_n(cnt, n, a, lp, vp, ok);
    for (int i = 0; i < cnt; i++) {
        double complex l1[RC_NS_MAX], V1[RC_NS_MAX * RC_NS_MAX];
        bool ok1 = rc_eigen_small(n[i], a[i], l1, V1);
        CHECK(ok[i] == ok1, "problem %d (slot %d of %d): batched %d, alone %d", idx[i], i, cnt, ok[i], ok1);
        if (!ok1 || !ok[i]) continue;
        CHECK(memcmp(l1, lam[i], (size_t)n[i] * sizeof l1[0]) == 0, "problem %d: eigenvalues differ", idx[i]);
        CHECK(memcmp(V1, V[i], (size_t)n[i] * n[i] * sizeof V1[0]) == 0, "problem %d: eigenvectors differ", idx[i]);
    }
}

/* H of f at a few frequencies, bit for bit equal to g's. */
static bool same_frf(const rc_frf *f, const rc_frf *g)
{
    const double fr[4] = { 0.37, 1.3, 7.1, 15.2 };
    for (int k = 0; k < 4; k++) {
        double complex Hf[RC_FRF_MAX_OUT * 2], Hg[RC_FRF_MAX_OUT * 2];
        rc_frf_eval(f, fr[k], Hf);
        rc_frf_eval(g, fr[k], Hg);
        if (memcmp(Hf, Hg, (size_t)rc_frf_n_outputs(f) * 2 * sizeof Hf[0])) return false;
    }
    return true;
}

/* rc_frf_create_fast_n of three speeds against rc_frf_create_fast of each. */
static void frf_batch(const rc_linear *l0, const rc_linear *l1, const rc_linear *l2)
{
    const rc_linear *lp[3] = { l0, l1, l2 };
    rc_frf *f[3];
    rc_status st[3];
    rc_frf_create_fast_n(3, lp, NULL, f, st);
    for (int i = 0; i < 3; i++) {
        rc_frf *g;
        rc_status sg = rc_frf_create_fast(lp[i], &g);
        CHECK(st[i] == sg, "FRF %d: batched status %d, alone %d", i, st[i], sg);
        CHECK((f[i] != NULL) == (st[i] == RC_OK), "FRF %d: made exactly when RC_OK", i);
        if (st[i] == RC_OK && sg == RC_OK) CHECK(same_frf(f[i], g), "FRF %d differs", i);
        rc_frf_destroy(f[i]);
        rc_frf_destroy(g);
    }
}

/* The trims at 20 m/s from the solver's own start, at 8 and 30 m/s from
 * that trim (as the engine's), then at 20 m/s from the own start again (the
 * guess the next vehicle's first trim starts from), on model m. */
static void trims(rc_model *m, rc_trim t[4])
{
    CHECK(rc_trim_solve(m, 20, &t[0]) == RC_OK, "%s", t[0].message);
    CHECK(rc_trim_solve_from(m, 8, &t[0].state, &t[1]) == RC_OK, "%s", t[1].message);
    CHECK(rc_trim_solve_from(m, 30, &t[0].state, &t[2]) == RC_OK, "%s", t[2].message);
    CHECK(rc_trim_solve(m, 20, &t[3]) == RC_OK, "%s", t[3].message);
}

/* A model trimmed for one vehicle and made again for the next trims each
 * as a new model does, bit for bit: vehicles whose trims have different
 * unknowns (the two-degree-of-freedom one has no slip stiffness), and the
 * scooter with its swingarm pivot 10 mm higher (the same guess, other
 * kinematics), in turn. */
static void renewed(void)
{
    static const char *const files[] = { "tests/data/twodof.yaml", "vehicles/scooter150.yaml",
                                         "vehicles/scooter150.yaml", "tests/data/twodof.yaml",
                                         "vehicles/sport-touring.yaml", "vehicles/scooter150.yaml" };
    static const double pivot_dz[] = { 0, 0, 0.01, 0, 0, 0 };
    rc_model *m = NULL;
    for (int k = 0; k < 6; k++) {
        char path[512];
        snprintf(path, sizeof path, "%s/%s", RC_SOURCE_DIR, files[k]);
        rc_vehicle v;
        rc_diag_list d = { 0 };
        rc_status st = rc_config_load_vehicle(path, &v, &d);
        rc_diag_list_clear(&d);
        v.swingarm_pivot.z += pivot_dz[k];
        rc_model *fresh;
        CHECK(st == RC_OK && rc_model_create(&v, &fresh) == RC_OK, "%s", files[k]);
        if (st != RC_OK) continue;
        CHECK(m ? rc_model_renew(m, &v) == RC_OK : rc_model_create(&v, &m) == RC_OK, "%s made again", files[k]);
        rc_trim a[4], b[4];
        trims(m, a);
        trims(fresh, b);
        for (int j = 0; j < 4; j++)
            CHECK(!memcmp(&a[j].state, &b[j].state, sizeof a[j].state) && a[j].iterations == b[j].iterations,
                  "%s (pivot %+g m) after %s, trim %d: %d iterations, z %.17g; new model %d, z %.17g", files[k],
                  pivot_dz[k], k ? files[k - 1] : "nothing", j, a[j].iterations, a[j].state.q[RC_Q_Z],
                  b[j].iterations, b[j].state.q[RC_Q_Z]);
        rc_model_destroy(fresh);
    }
    rc_model_destroy(m);
}

int main(void)
{
    renewed();
    const int np = load();
    if (np != NV * NS) return CHECK_DONE();
    declining(np);
    /* each vehicle's four speeds, then mixed batches of three and two */
    for (int v = 0; v < NV; v++) batch(4, (const int[]){ v * NS, v * NS + 1, v * NS + 2, v * NS + 3 });
    batch(3, (const int[]){ 0, NS + 1, 2 * NS + 3 });
    batch(3, (const int[]){ 2 * NS + 2, 3, NS });
    batch(2, (const int[]){ NS + 3, 1 });
    /* with the declining ones first, between and last */
    batch(4, (const int[]){ np, 2, np + 1, NS + 2 });
    batch(3, (const int[]){ 2 * NS, np + 1, np });
    batch(2, (const int[]){ 2 * NS + 1, np + 1 });
    double complex lam[RC_NS_MAX], V[RC_NS_MAX * RC_NS_MAX];
    CHECK(!rc_eigen_small(10, A[np], lam, V), "the NaN matrix declined");
    CHECK(!rc_eigen_small(10, A[np + 1], lam, V), "the doubled spectrum declined");
    /* FRFs: the engine's three speeds, and with a mass matrix not SPD */
    frf_batch(&lin[0], &lin[1], &lin[3]);
    frf_batch(&lin[NS + 1], &lin[NS + 2], &lin[NS + 3]);
    rc_linear bad = lin[2];
    bad.M[0] = -1;
    frf_batch(&lin[2 * NS], &bad, &lin[2 * NS + 2]);
    return CHECK_DONE();
}
