/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The design engine's modal table (modes.c). */
#ifndef RC_MODES_PRIVATE_H
#define RC_MODES_PRIVATE_H

#include "ridecomfort/modes.h"

/* rc_modes_compute_fast without the modes' shapes and names: the same
 * modes in the same order, with the same kinds, eigenvalues, frequencies,
 * damping ratios and energy fractions, bit for bit; shape_re, shape_im and
 * name are left zero. */
rc_status rc_modes_table_fast(const rc_model *m, const rc_trim *t, const rc_linear *lin, rc_modes *out);

#endif
