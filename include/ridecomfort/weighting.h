/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_WEIGHTING_H
#define RIDECOMFORT_WEIGHTING_H

#include <stdbool.h>

/// Frequency weightings of ISO 2631-1 (Annex A) and ISO 5349-1 (Wh).
typedef enum { RC_W_NONE, RC_WK, RC_WD, RC_WC, RC_WE, RC_WH, RC_W_COUNT } rc_weighting;

/// Complex weighting W(i 2 pi f) (dimensionless); RC_W_NONE is 1.
double _Complex rc_weighting_eval(rc_weighting w, double freq_hz);
/// |W(f)|.
double rc_weighting_mag(rc_weighting w, double freq_hz);
/// "Wk", "Wd", ..., "none".
const char *rc_weighting_name(rc_weighting w);
/// Parse a name as above; false if unknown.
bool rc_weighting_parse(const char *name, rc_weighting *w);

#endif
