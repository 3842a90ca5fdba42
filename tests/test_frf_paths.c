/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The FRF grid's code paths (frf_paths.h: portable C with libm's fma(),
 * AVX2 + FMA, AVX-512) give the same bits: every path this CPU has against
 * the portable one, for the design engine's four outputs (grid4) and for
 * other output counts (grid_chunk), on the reference scooter's FRFs at the
 * three mission speeds; and the grid handed out chunk by chunk
 * (rc_frf_eval_grid_chunks, the engine's) gives the whole grid's bits.
 * Linked with the model's static library (the paths are private to it). */
#include <complex.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "ridecomfort/ridecomfort.h"
#include "ridecomfort/frf.h"
#include "frf_batch.h"
#include "frf_paths.h"

enum { NF = 401 };

/* Values of path p that differ from the portable path's, bit for bit. */
static int differing(rc_frf_grid_path p, const rc_frf *f, int n_sel, const int *sel)
{
    static double complex A[NF * 2 * RC_FRF_MAX_OUT], B[NF * 2 * RC_FRF_MAX_OUT];
    rc_frf_eval_grid_split_path(RC_FRF_GRID_DEFAULT, f, NF, 0.05, n_sel, sel, A);
    rc_frf_eval_grid_split_path(p, f, NF, 0.05, n_sel, sel, B);
    int bad = 0;
    for (int i = 0; i < NF * 2 * n_sel; i++) bad += memcmp(&A[i], &B[i], sizeof A[i]) != 0;
    return bad;
}

/* The chunks' planes gathered into the layout of rc_frf_eval_grid_split. */
typedef struct {
    int n_sel;
    double complex *H;
    int chunks, frequencies;
} gather;

static void gather_chunk(void *ctx, int i0, int m, const double *Hc)
{
    gather *g = ctx;
    for (int jw = 0; jw < 2 * g->n_sel; jw++)
        for (int i = 0; i < m; i++)
            g->H[(size_t)jw * NF + (size_t)(i0 + i)] = Hc[2 * jw * RC_FRF_CHUNK + i] + I * Hc[(2 * jw + 1) * RC_FRF_CHUNK + i];
    g->chunks++;
    g->frequencies += m;
}

/* Values of the chunked grid that differ from the whole grid's, bit for bit
 * (-1 when the chunks do not cover the grid once). */
static int chunks_differing(const rc_frf *f, int n_sel, const int *sel)
{
    static double complex A[NF * 2 * RC_FRF_MAX_OUT], B[NF * 2 * RC_FRF_MAX_OUT];
    rc_frf_eval_grid_split(f, NF, 0.05, n_sel, sel, A);
    gather g = { n_sel, B, 0, 0 };
    if (!rc_frf_eval_grid_chunks(f, NF, 0.05, n_sel, sel, gather_chunk, &g)) return -1;
    if (g.frequencies != NF || g.chunks != (NF + RC_FRF_CHUNK - 1) / RC_FRF_CHUNK) return -1;
    int bad = 0;
    for (int i = 0; i < NF * 2 * n_sel; i++) bad += memcmp(&A[i], &B[i], sizeof A[i]) != 0;
    return bad;
}

int main(void)
{
    rc_vehicle v;
    rc_diag_list d = { 0 };
    CHECK(rc_config_load_vehicle(RC_SOURCE_DIR "/vehicles/scooter150.yaml", &v, &d) == RC_OK, "load");
    rc_diag_list_clear(&d);
    rc_model *m;
    if (rc_model_create(&v, &m) != RC_OK) return CHECK_DONE();
    static const char *const names[] = { "portable", "AVX2+FMA", "AVX-512" };
    int compared = 0;
    const double speeds[3] = { 14, 20, 26 };
    for (int j = 0; j < 3; j++) {
        rc_trim t;
        rc_linear l;
        rc_frf *f;
        if (rc_trim_solve(m, speeds[j], &t) != RC_OK || rc_linearize(m, &t, RC_LINEARIZE_STEP, &l) != RC_OK ||
            rc_frf_create_fast(&l, &f) != RC_OK) {
            CHECK(0, "FRF at %g m/s", speeds[j]);
            continue;
        }
        /* the engine's four outputs (grid4), five and two (grid_chunk) */
        int sel4[4] = { 0, 1, l.n_out, l.n_out + 1 }, sel5[5] = { 0, 1, 2, l.n_out, l.n_out + 1 }, sel2[2] = { 1, 0 };
        CHECK(chunks_differing(f, 4, sel4) == 0, "chunks: 4 outputs differ at %g m/s", speeds[j]);
        CHECK(chunks_differing(f, 5, sel5) == 0, "chunks: 5 outputs differ at %g m/s", speeds[j]);
        int sel9[9] = { 0, 1, 2, 3, 4, 5, l.n_out, l.n_out + 1, 0 };
        CHECK(!rc_frf_eval_grid_chunks(f, NF, 0.05, 9, sel9, gather_chunk, NULL), "chunks: 9 outputs refused");
        for (int p = RC_FRF_GRID_AVX2; p <= RC_FRF_GRID_AVX512; p++) {
            if (!rc_frf_grid_path_available((rc_frf_grid_path)p)) continue;
            compared += j == 0;
            CHECK(differing((rc_frf_grid_path)p, f, 4, sel4) == 0, "%s path: 4 outputs differ at %g m/s", names[p], speeds[j]);
            CHECK(differing((rc_frf_grid_path)p, f, 5, sel5) == 0, "%s path: 5 outputs differ at %g m/s", names[p], speeds[j]);
            CHECK(differing((rc_frf_grid_path)p, f, 2, sel2) == 0, "%s path: 2 outputs differ at %g m/s", names[p], speeds[j]);
        }
        rc_frf_destroy(f);
    }
    printf("compared %d vector path(s) with the portable one\n", compared);
    rc_model_destroy(m);
    return CHECK_DONE();
}
