/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "ridecomfort/status.h"

const char *rc_status_str(rc_status s)
{
    switch (s) {
    case RC_OK: return "ok";
    case RC_ERR_INPUT: return "invalid input";
    case RC_ERR_NOMEM: return "out of memory";
    case RC_ERR_IO: return "input/output error";
    case RC_ERR_NO_TRIM: return "no trim: no steady running state at this speed";
    case RC_ERR_SINGULAR: return "singular system";
    case RC_ERR_NOT_SPD: return "mass matrix not symmetric positive definite";
    case RC_ERR_EIGEN: return "eigenvalue solver did not converge";
    case RC_ERR_UNSTABLE: return "unstable vehicle: a mode grows at this speed";
    case RC_ERR_GL: return "no OpenGL context"; /* the message says why: OSMesa, or no renderer plugin */
    case RC_ERR_INTEGRATION: return "time integration failed";
    case RC_ERR_NOT_IDENTIFIABLE: return "not identifiable: the data do not determine the fitted parameters";
    }
    return "unknown status";
}
