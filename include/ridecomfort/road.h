/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_ROAD_H
#define RIDECOMFORT_ROAD_H

#include "ridecomfort/status.h"
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

/// Spatial frequency (cycle/m) at which the paper's Table 2 gives the road's
/// level, Omega0 = 1/(2 pi) cycle/m (the wavenumber 1 rad/m). I0 and Q0 are
/// normalised by every road's level here, whatever its type.
#define RC_ROAD_OMEGA0 0.15915494309189535

/// Road unevenness as a one-sided displacement PSD per unit spatial frequency
/// in cycles/m (conventions.md, Road): G(n) = S0 (n/n0)^-w with w = n1 for
/// n <= n0 and n2 above, G in m^2/(cycle/m) = m^3. One model serves the
/// paper's Table 2 classes (ISO/TC108 draft, Dodds & Robson: n0 = 1/(2 pi)
/// cycle/m, n1 = 2, n2 = 1.5), ISO 8608 classes (n0 = 0.1 cycle/m,
/// n1 = n2 = 2) and explicit parameters. A PSD per rad/m is S(k) = G(k/2pi)/(2pi).
typedef struct {
    char name[32];            ///< road name
    double S0;     ///< m^3 = m^2/(cycle/m), G at n0
    double n0;     ///< cycle/m, where S0 is given and the exponent changes
    /// exponents below and above n0
    ///@{
    double n1, n2;
    ///@}
} rc_road;

/// Road by class name: the paper's Table 2 ("very_good", "good", "average",
/// "poor", "very_poor") or ISO 8608 "A".."H" (class centres Gd(n0) =
/// 16e-6 * 4^i m^3). Errors: RC_ERR_INPUT for other names.
RC_API rc_status rc_road_from_class(const char *name, rc_road *out);
/// Spatial PSD at spatial frequency n (cycle/m), m^3 = m^2/(cycle/m).
RC_API double rc_road_spatial_psd(const rc_road *r, double n_cycle_per_m);
/// Spatial PSD at wavenumber k (rad/m), m^2/(rad/m): G(k / 2 pi) / (2 pi).
RC_API double rc_road_wavenumber_psd(const rc_road *r, double k_rad_per_m);
/// Temporal PSD per Hz at speed V (paper eq. 19 read per Hz, no 2 pi):
/// G(f) = G(n = f / V) / V, m^2/Hz. 0 at f <= 0.
RC_API double rc_road_psd_hz(const rc_road *r, double freq_hz, double speed_mps);
/// The road's level at RC_ROAD_OMEGA0, m^3: the S0 that I0 and Q0 divide by
/// (the Table 2 number for the paper's classes).
RC_API double rc_road_reference_level(const rc_road *r);

RC_END_DECLS

#endif
