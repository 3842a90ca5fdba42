/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_FORCED_H
#define RIDECOMFORT_FORCED_H

#include <stdbool.h>
#include "ridecomfort/linearize.h"
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

/* Periodic forced response of the linearised vehicle riding over a road at
 * its trim speed: the rear wheel meets the profile the wheelbase later, the
 * motion is the sum of the FRF responses to the harmonics of the road. */

/// Road input of a forced response.
typedef struct {
    bool bump;               ///< cosine bump; else a sine road
    double height_m;         ///< bump height or sine amplitude
    double length_m;         ///< bump length (sine: wavelength = speed / frequency)
    double frequency_hz;     ///< sine road
} rc_road_input;

typedef struct rc_forced rc_forced;

/// The response to `road` at lin->speed with the wheelbase lin->wheelbase;
/// x_front is the design x of the front contact (m). A bump enters at 3.5 m
/// ahead of the rear contact at t = 0 and repeats with the loop period.
/// Errors: RC_ERR_INPUT (non-positive sizes), RC_ERR_SINGULAR, RC_ERR_NOMEM.
RC_API rc_status rc_forced_create(const rc_linear *lin, const rc_road_input *road, double x_front, rc_forced **out);
RC_API void rc_forced_destroy(rc_forced *f);
/// Loop period (s): one sine period, or the bump's passage and settling.
RC_API double rc_forced_period(const rc_forced *f);
/// Road elevation (m) at x (m, vehicle frame, rear contact at 0) at time t.
RC_API double rc_forced_road(const rc_forced *f, double x, double t);
/// Deviation of the coordinates from the trim at time t (n values); the
/// mean road level (the zeroth harmonic) is left out.
RC_API void rc_forced_motion(const rc_forced *f, double t, double *dq);

RC_END_DECLS

#endif
