/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_ROAD_SYNTH_H
#define RIDECOMFORT_ROAD_SYNTH_H

#include <stdint.h>
#include "ridecomfort/road.h"
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

/* A synthesised road profile w(s): a sum of cosines at the spatial
 * frequencies Ω_j = j / L (cycle/m) with amplitudes sqrt(2 G(Ω_j) ΔΩ) from
 * the road's one-sided PSD per cycle/m and phases uniform on [0, 2π) from
 * GSL's MT19937 generator seeded with `seed` (the same numbers on every
 * machine), summed by one FFTW complex-to-real transform on a uniform grid
 * of spacing ds; periodic with period L. Between samples the profile is a
 * Catmull-Rom cubic (continuous slope). */

/// Options of a synthesised road profile.
typedef struct {
    double length;       ///< m, at least this long (rounded up to a power of two of samples)
    double ds;           ///< m, sample spacing (0.02)
    double lambda_min;   ///< m, shortest wavelength synthesised (0.2: the tyre's contact
                         ///< patch, some 0.1 m long, envelops shorter ones)
    uint64_t seed;            ///< random generator seed
} rc_road_synth_options;

/// Defaults as marked; length 1000 m, seed 1.
RC_API rc_road_synth_options rc_road_synth_defaults(void);

/// A synthesised road profile.
typedef struct {
    int n;               ///< samples
    double ds;           ///< m
    double length;       ///< m, n ds (the period)
    /// cycle/m, the band synthesised: 1/L .. 1/lambda_min
    ///@{
    double omega_min, omega_max;
    ///@}
    double variance;     ///< m^2, sum of the cosines' mean squares (exact for the period)
    double *w;           ///< n: elevation at s_i = i ds, m
} rc_road_profile;

/// Synthesise a profile of road r. Errors: RC_ERR_INPUT (bad options), RC_ERR_NOMEM.
RC_API rc_status rc_road_synthesize(const rc_road *r, const rc_road_synth_options *o, rc_road_profile **out);
RC_API void rc_road_profile_destroy(rc_road_profile *p);
/// Elevation (m) and slope at distance s (m, any real: periodic); an rc_road_fn.
RC_API void rc_road_profile_eval(const void *profile, double s, double *w, double *slope);
/// The road's one-sided spatial PSD per cycle/m, G(Ω) in m^3 (conventions.md).
RC_API double rc_road_psd_cycle(const rc_road *r, double omega);

RC_END_DECLS

#endif
