/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The design engine's FRFs of one design, created together (frf.c). */
#ifndef RC_FRF_BATCH_H
#define RC_FRF_BATCH_H

#include "ridecomfort/frf.h"

#define RC_FRF_BATCH_MAX 4

/* rc_frf_create_fast of lin[0..cnt-1] (cnt <= RC_FRF_BATCH_MAX; more are made one by one) into out[i] with status
 * st[i], the compact QRs interleaved (rc_eigen_small_n): the same FRFs, bit
 * for bit, as cnt calls of rc_frf_create_fast. */
void rc_frf_create_fast_n(int cnt, const rc_linear *const *lin, rc_frf **out, rc_status *st);

#endif
