/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The design engine's model, made again for each design (model.c). */
#ifndef RC_MODEL_RENEW_H
#define RC_MODEL_RENEW_H

#include "ridecomfort/model.h"

/* m made again as rc_model_create makes the model of v, in its own memory
 * and keeping its solver's scratch (the trim's GSL solver) but nothing the
 * scratch held of the old model: the same results as a new model, without
 * the allocations. On an error (rc_model_create's) m is only fit for
 * rc_model_destroy. */
rc_status rc_model_renew(rc_model *m, const rc_vehicle *v);

#endif
