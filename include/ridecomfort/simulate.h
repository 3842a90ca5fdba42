/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_SIMULATE_H
#define RIDECOMFORT_SIMULATE_H

#include <stddef.h>
#include "ridecomfort/trim.h"
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

/* Time integration of the full non-linear equations of motion over a road
 * profile w(s), both wheels on the same profile at their own contact points
 * (the wheel centres' world x), the forward speed held to a reference by a
 * speed controller acting on the drive torque. */

/// Road elevation w (m) and slope dw/ds at distance s (m) along the road.
typedef void (*rc_road_fn)(const void *ctx, double s, double *w, double *slope);
/// Reference speed v (m/s) and acceleration a (m/s^2) at time t (s).
typedef void (*rc_speed_fn)(const void *ctx, double t, double *v, double *a);

/// Options of a time-domain simulation.
typedef struct {
    double duration;        ///< s
    double sample_rate;     ///< Hz, fixed output rate (400; at least 200)
    /// step control of the integrator (1e-5, 1e-6)
    ///@{
    double rtol, atol;
    ///@}
    double speed_gain;      ///< 1/s, proportional gain of the speed controller (1)
    double speed_igain;     ///< 1/s^2, its integral gain (0.1)
    double speed_filter;    ///< s, time constant of the low-pass on the measured speed (1)
    rc_road_fn road;        ///< NULL: flat road
    const void *road_ctx;     ///< passed to road
    double road_start;      ///< m, road distance s at world x = 0
    rc_speed_fn speed;      ///< required
    const void *speed_ctx;    ///< passed to speed
    bool linear_elements;   ///< true: dampers at the mean of bump and rebound, no friction
    const rc_state *initial; ///< NULL: the trim at the initial reference speed
} rc_sim_options;

/// Defaults as marked above; duration 60 s, no road, no speed function.
RC_API rc_sim_options rc_sim_defaults(void);

#define RC_SIM_MAX_OUT (2 * RC_MAX_POINTS)

/// Sampled time histories; every array has n samples at t_i = i / sample_rate.
typedef struct {
    int n;                    ///< samples
    double sample_rate;               ///< Hz
    int n_out;                        ///< comfort outputs, "<point>_x", "<point>_z"
    char out_name[RC_SIM_MAX_OUT][RC_NAME_LEN + 2]; ///< name of each output
    double *acc;                      ///< n_out × n: world acceleration of each comfort point, m/s^2
    double *speed;                    ///< n: forward speed qd_x, m/s
    double *speed_ref;                ///< n: reference speed, m/s
    double *distance;                 ///< n: surge position q_x, m
    double *pitch_rate;               ///< n: rad/s
    double *tyre_load;                ///< 2 × n: radial tyre loads front, rear, N
    double *tyre_deflection;          ///< 2 × n: m (negative: off the road)
    double *travel;                   ///< 2 × n: fork and shock travel, bump positive, m
    double *travel_rate;              ///< 2 × n: their rates, m/s
    double *road;                     ///< 2 × n: road elevation under the front and rear contact, m
    double *drive_torque;             ///< n: N m
    double *q;                        ///< n × RC_NQ: coordinates
    double *qd;                       ///< n × RC_NQ: rates
    /// integrator statistics
    ///@{
    long steps, failed_steps, evaluations;
    ///@}
} rc_sim_result;

/// Integrate from the trim at the reference speed of t = 0 (or opt->initial)
/// for opt->duration. Errors: RC_ERR_NO_TRIM, RC_ERR_NOT_SPD, RC_ERR_INPUT
/// (bad options), RC_ERR_NOMEM, RC_ERR_INTEGRATION (the step control failed);
/// `why` (size nw) says where.
RC_API rc_status rc_simulate(const rc_model *m, const rc_sim_options *opt, rc_sim_result **out,
                             char *why, size_t nw);
/// Free a result; accepts NULL.
RC_API void rc_sim_result_destroy(rc_sim_result *r);

RC_END_DECLS

#endif
