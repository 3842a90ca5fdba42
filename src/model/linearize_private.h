/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The design engine's linearisation (linearize.c). */
#ifndef RC_LINEARIZE_PRIVATE_H
#define RC_LINEARIZE_PRIVATE_H

#include "ridecomfort/linearize.h"

/* rc_linearize without differencing the positions of the cyclic
 * coordinates (surge and the wheels' spin angles, rc_coord_is_cyclic): no
 * force depends on them, and their columns of K and Lq, which rc_linearize
 * fills with zeros or differencing noise, are left 0. The state space, the
 * modes and the FRFs read only the other columns, so theirs are the same
 * bits as from rc_linearize. Errors: none (RC_OK). */
rc_status rc_linearize_noncyclic(const rc_model *m, const rc_trim *t, double step, rc_linear *out);

#endif
