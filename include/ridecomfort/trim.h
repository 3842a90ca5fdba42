/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_TRIM_H
#define RIDECOMFORT_TRIM_H

#include "ridecomfort/model.h"
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

/// Steady straight running at constant speed.
typedef struct {
    double speed;          ///< m/s
    rc_state state;        ///< coordinates, rates and drive torque at trim
    rc_forces forces;         ///< forces at trim
    double wheelbase;      ///< m, between the contact points at trim
    double residual;       ///< max |residual| of the equations of motion, N or N m
    int iterations;           ///< solver iterations
    char message[200];     ///< why no trim was found, empty on success
} rc_trim;

/// Find the trim at `speed` (m/s, > 0). Errors: RC_ERR_NO_TRIM (solver did not
/// converge, a tyre lifts off, or a suspension is beyond its stops).
RC_API rc_status rc_trim_solve(const rc_model *m, double speed, rc_trim *out);
/// As rc_trim_solve, trying `guess` (a nearby trim state, may be NULL) first.
RC_API rc_status rc_trim_solve_from(const rc_model *m, double speed, const rc_state *guess, rc_trim *out);

RC_END_DECLS

#endif
