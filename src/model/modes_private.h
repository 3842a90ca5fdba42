/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The design engine's modal table (modes.c). */
#ifndef RC_MODES_PRIVATE_H
#define RC_MODES_PRIVATE_H

#include <complex.h>

#include "ridecomfort/modes.h"
#include "frf_batch.h"
#include "statespace.h"

/* rc_modes_compute_fast without the modes' shapes and names: the same
 * modes in the same order, with the same kinds, eigenvalues, frequencies,
 * damping ratios and energy fractions, bit for bit; shape_re, shape_im and
 * name are left zero. */
rc_status rc_modes_table_fast(const rc_model *m, const rc_trim *t, const rc_linear *lin, rc_modes *out);

/* rc_modes_table_fast in two steps, so that its eigen-decomposition can be
 * solved among an FRF batch's (eig, rc_frf_create_fast_n): start makes the
 * state space of lin (its errors), table the table at trim t (solving eig
 * first when nothing has). The job refers to itself: not to be copied. */
typedef struct {
    rc_statespace ss;
    double complex lam[RC_NS_MAX], V[RC_NS_MAX * RC_NS_MAX];
    rc_eigen_extra eig;
} rc_modes_job;
rc_status rc_modes_job_start(const rc_linear *lin, rc_modes_job *j);
rc_status rc_modes_job_table(const rc_model *m, const rc_trim *t, rc_modes_job *j, rc_modes *out);

#endif
