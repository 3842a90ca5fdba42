/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_STATUS_H
#define RIDECOMFORT_STATUS_H

#include "ridecomfort/api.h"

RC_BEGIN_DECLS

typedef enum {
    RC_OK = 0,
    RC_ERR_INPUT,          ///< invalid input: see the diagnostics
    RC_ERR_NOMEM,          ///< allocation failed
    RC_ERR_IO,             ///< file could not be read or written
    RC_ERR_NO_TRIM,        ///< no steady running state found at this speed
    RC_ERR_SINGULAR,       ///< a matrix that must be invertible is singular
    RC_ERR_NOT_SPD,        ///< the mass matrix is not symmetric positive definite
    RC_ERR_EIGEN,          ///< the eigenvalue solver did not converge
    RC_ERR_UNSTABLE,       ///< the linearised vehicle has an unstable mode
    RC_ERR_GL,             ///< no off-screen OpenGL (OSMesa) context could be created
    RC_ERR_INTEGRATION,    ///< the time integration failed (step control)
    RC_ERR_NOT_IDENTIFIABLE, ///< a fit's parameters are not determined by the data
} rc_status;

/// Short English name of a status; never NULL, static storage.
RC_API const char *rc_status_str(rc_status s);

RC_END_DECLS

#endif
