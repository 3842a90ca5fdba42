/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Model functions shared inside src/model, not part of the public API. */
#ifndef RC_MODEL_INTERNAL_H
#define RC_MODEL_INTERNAL_H

#include "ridecomfort/model.h"

/* rc_model_residual (no accelerations) and the radial tyre loads of
 * rc_model_forces from one evaluation of the kinematics and forces: the same
 * operations as the two calls, so the same bits, at half the cost. */
void rc_model_residual_loads(const rc_model *m, const rc_state *s, double *r, double load[2]);

#endif
