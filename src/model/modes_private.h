/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The design engine's modal table (modes.c). */
#ifndef RC_MODES_PRIVATE_H
#define RC_MODES_PRIVATE_H

#include "ridecomfort/modes.h"
#include "statespace.h"

/* rc_modes_compute_fast without the modes' shapes and names: the same
 * modes in the same order, with the same kinds, eigenvalues, frequencies,
 * damping ratios and energy fractions, bit for bit; shape_re, shape_im and
 * name are left zero. The mass matrix's factor is taken from mf (may be
 * NULL) when it factors lin's (rc_statespace_build_with). */
rc_status rc_modes_table_fast(const rc_model *m, const rc_trim *t, const rc_linear *lin, const rc_mass_factor *mf,
                              rc_modes *out);

#endif
