/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_ROAD_H
#define RIDECOMFORT_ROAD_H

#include "ridecomfort/status.h"

/// Road unevenness, one-sided spatial PSD S(k) = S0 (k/k0)^-n with n = n1
/// for k <= k0 and n2 above (paper eq. 18; ISO 8608 with n1 = n2 = 2).
typedef struct {
    char name[32];
    double S0;     /* m^2/(rad/m), at k0 */
    double k0;     /* rad/m */
    double n1, n2; /* exponents below and above k0 */
} rc_road;

/// Road by class name: the paper's Table 2 ("very_good", "good", "average",
/// "poor", "very_poor": k0 = 1 rad/m, n1 = 2, n2 = 1.5) or ISO 8608 "A".."H"
/// (class centres, n0 = 0.1 cycle/m). Errors: RC_ERR_INPUT for other names.
rc_status rc_road_from_class(const char *name, rc_road *out);
/// Spatial PSD at wavenumber k (rad/m), m^2/(rad/m).
double rc_road_spatial_psd(const rc_road *r, double k);
/// Temporal PSD per Hz at speed V: G(f) = 2 pi S(2 pi f / V) / V, m^2/Hz.
double rc_road_psd_hz(const rc_road *r, double freq_hz, double speed_mps);

#endif
