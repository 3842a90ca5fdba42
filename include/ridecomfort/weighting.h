/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_WEIGHTING_H
#define RIDECOMFORT_WEIGHTING_H

#include <stdbool.h>
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

/// Frequency weightings of ISO 2631-1 (Annex A) and ISO 5349-1 (Wh).
typedef enum { RC_W_NONE, RC_WK, RC_WD, RC_WC, RC_WE, RC_WH, RC_W_COUNT } rc_weighting;

/// Parameters of a weighting (conventions.md table): corner frequencies in Hz,
/// 0 for a stage at infinity (left out).
typedef struct {
    /// Hz, Q factors and gain of the filter
    ///@{
    double f1, f2, f3, f4, Q4, f5, Q5, f6, Q6, K;
    ///@}
} rc_weighting_params;

/// Parameters of w, or NULL for RC_W_NONE (static storage).
RC_API const rc_weighting_params *rc_weighting_get_params(rc_weighting w);

/// Complex weighting W(i 2 pi f) (dimensionless); RC_W_NONE is 1.
RC_API double _Complex rc_weighting_eval(rc_weighting w, double freq_hz);
/// |W(f)|.
RC_API double rc_weighting_mag(rc_weighting w, double freq_hz);
/// "Wk", "Wd", ..., "none".
RC_API const char *rc_weighting_name(rc_weighting w);
/// Parse a name as above; false if unknown.
RC_API bool rc_weighting_parse(const char *name, rc_weighting *w);

RC_END_DECLS

#endif
