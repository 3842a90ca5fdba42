/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_VEC_H
#define RIDECOMFORT_VEC_H

#include "ridecomfort/api.h"

RC_BEGIN_DECLS

/// A point or vector in the vehicle's plane: x forward, z up, metres.
typedef struct {
    /// m, forward and up
    ///@{
    double x, z;
    ///@}
} rc_vec2;

RC_END_DECLS

#endif
