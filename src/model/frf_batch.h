/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The design engine's FRFs of one design, created together (frf.c). */
#ifndef RC_FRF_BATCH_H
#define RC_FRF_BATCH_H

#include <complex.h>
#include <stdbool.h>

#include "ridecomfort/frf.h"
#include "statespace.h"

#define RC_FRF_BATCH_MAX 4

/* rc_frf_create_fast of lin[0..cnt-1] (cnt <= RC_FRF_BATCH_MAX; more are made one by one) into out[i] with status
 * st[i], the compact QRs interleaved (rc_eigen_small_n): the same FRFs, bit
 * for bit, as cnt calls of rc_frf_create_fast; mf (NULL, or NULL entries)
 * the mass matrices' factors to take when they factor lin[i]'s
 * (rc_statespace_build_with). */
void rc_frf_create_fast_n(int cnt, const rc_linear *const *lin, const rc_mass_factor *const *mf, rc_frf **out,
                          rc_status *st);

/* The grid of rc_frf_eval_grid_split handed out a chunk at a time while it
 * is in cache: fn(ctx, i0, m, Hc) for the m <= RC_FRF_CHUNK frequencies from
 * i0, output j and input w at frequency i0 + i in planes, the real part at
 * Hc[2 (2 j + w) RC_FRF_CHUNK + i] and the imaginary part RC_FRF_CHUNK
 * after it: the same bits as the whole grid's. false (nothing evaluated)
 * for more than 8 outputs. */
#define RC_FRF_CHUNK 32
typedef void (*rc_frf_chunk_fn)(void *ctx, int i0, int m, const double *Hc);
bool rc_frf_eval_grid_chunks(const rc_frf *f, int n, double df, int n_sel, const int *sel, rc_frf_chunk_fn fn,
                             void *ctx);

#endif
