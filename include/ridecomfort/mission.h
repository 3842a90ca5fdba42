/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_MISSION_H
#define RIDECOMFORT_MISSION_H

#include <stdbool.h>
#include "ridecomfort/road.h"
#include "ridecomfort/weighting.h"
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

#define RC_MAX_BINS 128

/// Points of each Gauss-Legendre panel of the speed quadrature.
#define RC_SPEED_GL_ORDER 8

/* Physical plausibility of a ride analysis, checked on every speed and
 * frequency given (command options, mission files): a forward speed above
 * 0.5 m/s (1.8 km/h; the trim is steady running, and the wheelbase delay p/V
 * and the speed quadrature in 1/V grow without bound as V -> 0) and at most
 * 100 m/s (360 km/h); a frequency range up to 100 Hz (ISO 2631-1 weightings
 * are defined to 80 Hz; the paper's ride range ends at 20 Hz). */
#define RC_MIN_SPEED_MPS 0.5
#define RC_MAX_SPEED_MPS 100.0
#define RC_MAX_FREQ_HZ 100.0

typedef enum { RC_SPEED_BETA, RC_SPEED_HISTOGRAM } rc_speed_kind;

/// Probability density of the forward speed on [vmin, vmax].
typedef struct {
    rc_speed_kind kind;       ///< shape of the density
    /// m/s
    ///@{
    double vmin, vmax;
    ///@}
    /// beta exponents; uniform is a = b = 1
    ///@{
    double a, b;
    ///@}
    int n_bins;                        ///< histogram
    double edges[RC_MAX_BINS + 1];     ///< m/s, increasing, edges[0] = vmin, edges[n_bins] = vmax
    double density[RC_MAX_BINS];       ///< 1/(m/s), integrates to 1
} rc_speed_density;

/// A timed speed log (a mission's `distribution: log` with `time_column` or
/// `sample_rate`), for replaying it in time (rc_ride_options.replay).
typedef struct {
    int n;          ///< samples
    /// n: time from the first sample (s, increasing) and speed (m/s)
    ///@{
    double *t, *v;
    ///@}
} rc_speed_log;

/// Free a log's samples (not the struct); accepts NULL.
RC_API void rc_speed_log_free(rc_speed_log *log);

/// Density at v (1/(m/s)); 0 outside [vmin, vmax].
RC_API double rc_speed_pdf(const rc_speed_density *d, double v);
/// Mean and standard deviation (m/s).
RC_API double rc_speed_mean(const rc_speed_density *d);
RC_API double rc_speed_std(const rc_speed_density *d);

/// A typical journey: speed density, road, weighting and index settings.
typedef struct {
    char name[64];            ///< mission name
    rc_speed_density speed;   ///< forward speed distribution
    rc_road road;             ///< road spectrum
    /// saddle (seat) axes: Wd, Wk
    ///@{
    rc_weighting weight_x, weight_z;
    ///@}
    rc_weighting weight_hand;        ///< comfort points named handlebar*: Wh
    /// axis multiplying factors (1.4, 1)
    ///@{
    double kx, kz;
    ///@}
    double freq_max;                 ///< Hz, upper limit of the ride range (20)
    double duration;                 ///< s, journey duration for the VDV estimate; 0: none
    int quad_panels;                 ///< Gauss-Legendre panels per speed piece (8)
} rc_mission;

/// Defaults: uniform 5-35 m/s on the paper's average road, Wd/Wk/Wh,
/// kx = 1.4, kz = 1, 20 Hz, no duration, 8 panels.
RC_API rc_mission rc_mission_defaults(void);

/// Uniform frequency grid f_i = i df, i = 0 .. n-1 (Hz).
typedef struct {
    int n;                    ///< points
    double df;                ///< Hz, spacing
} rc_grid;

/// Quadrature over speed for one frequency: nodes v[] (m/s) and weights w[]
/// (density included), so that  int g(V) p(V) dV ~ sum w_j g(v_j) for
/// integrands like G(f, V) exp(i 2 pi f p / V). Gauss-Legendre panels
/// uniform in 1/V (where the wheelbase phase is linear), at least two per
/// period of that phase for a wheelbase up to `wheelbase` (m), broken at
/// histogram edges and at the road PSD's corner speed 2 pi f / k0, graded
/// geometrically towards the endpoints of beta densities. Returns the node
/// count (<= RC_MAX_SPEED_NODES).
#define RC_MAX_SPEED_NODES 16384
RC_API int rc_speed_nodes(const rc_mission *m, double freq_hz, double wheelbase, double *v, double *w);

typedef struct rc_mission_weights rc_mission_weights;

/// The weights w_a, w_r, w_i of paper eq. 25-27 on a grid, for wheelbases
/// near `wheelbase`: moments of a Taylor series in the wheelbase, so a sweep
/// does not redo the speed quadrature (series remainder < 3e-11 relative;
/// beyond its range the moments are recomputed at the new wheelbase).
/// Errors: RC_ERR_NOMEM.
RC_API rc_status rc_mission_weights_create(const rc_mission *m, rc_grid grid, double wheelbase,
                                           rc_mission_weights **out);
RC_API void rc_mission_weights_destroy(rc_mission_weights *mw);
/// Per-Hz weights at wheelbase p (m): wa[i] = int G(f_i, V) p(V) dV (m^2/Hz) and
/// w[i] = int G(f_i, V) exp(i 2 pi f_i p / V) p(V) dV = 2 pi (w_r + i w_i).
/// Errors: RC_ERR_NOMEM (when a recomputation fails).
RC_API rc_status rc_mission_weights_eval(rc_mission_weights *mw, double p, double *wa, double _Complex *w);
/// Whether rc_mission_weights_eval at wheelbase p (m) uses the series as it
/// is (true: it does not recompute, so mw is only read and may be shared).
RC_API bool rc_mission_weights_covers(const rc_mission_weights *mw, double p);

RC_END_DECLS

#endif
