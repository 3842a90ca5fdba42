/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_COMFORT_H
#define RIDECOMFORT_COMFORT_H

#include "ridecomfort/mission.h"
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

/* Mission-mean PSDs and comfort indices (paper eq. 22-33, conventions.md).
 * All PSDs are one-sided per Hz on a uniform grid. */

/// Mean PSD of one output over a mission (eq. 24/28) from its front and rear
/// FRFs hf[i], hr[i] and the per-Hz mission weights: psd[i] =
/// (|hf|^2 + |hr|^2) wa + 2 Re(hf conj(hr) w). psd_nowb (may be NULL) is the
/// limit without wheelbase filtering (eq. 29): |hf + hr|^2 wa.
RC_API void rc_mean_psd(int n, const double _Complex *hf, const double _Complex *hr, const double *wa,
                        const double _Complex *w, double *psd, double *psd_nowb);

/// PSD of one output at a single speed: |hf + hr exp(-i 2 pi f p / V)|^2 G(f, V).
RC_API void rc_speed_psd(int n, double df, const double _Complex *hf, const double _Complex *hr,
                         double wheelbase, double speed, const rc_road *road, double *psd);

/// Comfort indices of one mission (paper eq. 30-33).
typedef struct {
    /// eq. 30-31: m/s^2 and m/s^2 / sqrt(S0)
    ///@{
    double index_I, index_I0;
    ///@}
    /// eq. 32-33
    ///@{
    double index_Q, index_Q0;
    ///@}
    /// weighted rms per axis including kx, kz (m/s^2)
    ///@{
    double rms_x, rms_z;
    ///@}
} rc_indices;

/// Indices from the saddle's mean PSDs gxx, gzz (n points, spacing df),
/// integrated by the trapezoidal rule up to m->freq_max (the last interval
/// linearly interpolated when freq_max is not a grid point).
RC_API rc_indices rc_indices_compute(const rc_mission *m, int n, double df, const double *gxx,
                                     const double *gzz);
/// As rc_indices_compute with the squared weightings |Wx|^2, |Wz|^2 on the
/// grid given (a sweep computes them once).
RC_API rc_indices rc_indices_compute_w(const rc_mission *m, int n, double df, const double *wx2,
                                       const double *wz2, const double *gxx, const double *gzz);

/// rms (sqrt of the trapezoidal integral of psd * |W|^2 up to fmax).
RC_API double rc_weighted_rms(int n, double df, const double *psd, rc_weighting w, double fmax);

/// ISO 2631-1 Annex C comfort reaction for a weighted rms acceleration (m/s^2);
/// overlapping bands are joined ("a little uncomfortable / fairly uncomfortable").
RC_API const char *rc_comfort_band(double aw);

/// Estimated vibration dose value (ISO 2631-1 6.3.2): 1.4 aw T^(1/4), m/s^1.75.
RC_API double rc_estimated_vdv(double aw, double duration_s);

RC_END_DECLS

#endif
