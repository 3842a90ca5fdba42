/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_TRIM_H
#define RIDECOMFORT_TRIM_H

#include <stddef.h>
#include "ridecomfort/model.h"
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

/// What a failed trim found (rc_trim.failure.check).
typedef enum {
    RC_TRIM_FOUND_NOTHING = 0,   ///< a trim was found (or no diagnosis applies)
    RC_TRIM_BAD_SPEED,           ///< the speed is not positive and finite
    RC_TRIM_SINGULAR,            ///< the trim equations are structurally singular
    RC_TRIM_NO_CONVERGENCE,      ///< the solver did not converge and no static check failed
    RC_TRIM_SAG_BEYOND_STROKE,   ///< at rest the spring must carry more than it holds at its full stroke
    RC_TRIM_ON_BUMP_STOP,        ///< the trim found rests on the bump stop
    RC_TRIM_ON_TOP_OUT,          ///< the trim found rests on the top-out stop (preload above the load)
    RC_TRIM_TYRE_OFF,            ///< a tyre's load is not positive: it lifts off the road
    RC_TRIM_TYRE_FLAT,           ///< a tyre's static deflection exceeds its radius
} rc_trim_check;

/// The check that failed, on which element, with the numbers it compared.
typedef struct {
    rc_trim_check check;  ///< what was found
    int end;              ///< the element: 0 front, 1 rear suspension or tyre; -1 none
    double found;         ///< SAG: N the spring must carry at rest; stops: m of travel; TYRE_OFF: N of load; TYRE_FLAT: m of deflection
    double limit;         ///< SAG: N the spring holds at its stroke; stops: m of stroke (0 for top-out); TYRE_OFF: 0 N; TYRE_FLAT: m of radius
    double sag;           ///< SAG: m, static sag estimated from the spring (beyond the stroke); else 0
} rc_trim_failure;

/// Steady straight running at constant speed.
typedef struct {
    double speed;          ///< m/s
    rc_state state;        ///< coordinates, rates and drive torque at trim
    rc_forces forces;         ///< forces at trim
    double wheelbase;      ///< m, between the contact points at trim
    double residual;       ///< max |residual| of the equations of motion, N or N m
    int iterations;           ///< solver iterations
    char message[200];     ///< why no trim was found, empty on success
    rc_trim_failure failure; ///< what a failed trim found (check RC_TRIM_FOUND_NOTHING on success)
} rc_trim;

/// Find the trim at `speed` (m/s, > 0). Errors: RC_ERR_NO_TRIM (solver did not
/// converge, a tyre lifts off, or a suspension is beyond its stops).
RC_API rc_status rc_trim_solve(const rc_model *m, double speed, rc_trim *out);
/// As rc_trim_solve, trying `guess` (a nearby trim state, may be NULL) first.
RC_API rc_status rc_trim_solve_from(const rc_model *m, double speed, const rc_state *guess, rc_trim *out);

/// Static checks behind a trim failure, without solving: the load each spring
/// must carry at rest (from the mass distribution, the fork along the steering
/// axis, the rear spring through the swingarm's lever) against what it holds at
/// its full stroke, each tyre's static deflection against its radius, and each
/// tyre's load at `speed` (m/s, aerodynamic lift and drag included). Fills *f
/// with the first check that fails (RC_TRIM_FOUND_NOTHING: none) and, when
/// msg is not NULL, what was found in msg (n bytes). Estimates for
/// diagnosis only (a few % from the trim's values); never used by the solver.
RC_API void rc_trim_static_check(const rc_model *m, double speed, rc_trim_failure *f, char *msg, size_t n);

RC_END_DECLS

#endif
