/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_RIDE_H
#define RIDECOMFORT_RIDE_H

#include <stdint.h>
#include "ridecomfort/analysis.h"
#include "ridecomfort/road_synth.h"
#include "ridecomfort/simulate.h"
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

/* A simulated journey (paper section 4.5, Fig. 11): a synthesised road, a
 * speed history following the mission's speed density, the non-linear model
 * integrated in time, and the saddle's Welch PSDs, ISO 2631-1 time-domain
 * weighted rms and VDV, set beside the frequency-domain mission result. */

/* ---- speed history ---- */

/// Reference speed history: after a lead-in at vmin, `sweeps` monotone
/// sweeps (up, down, up, ...) over [vmin, vmax] whose time spent per unit
/// speed is max(T' p(V), 1/a_max) per sweep, T' chosen so the sweeps last
/// `duration`: the time density follows p(V) wherever the acceleration bound
/// allows, and |a| <= a_max everywhere. The reference driven is the
/// piecewise-linear v(t) through the knots (held at its end values outside
/// them) smoothed by a triangular kernel of half-width `smooth`: speed and
/// acceleration continuous (the kernel keeps v within the knots' range and
/// |a| <= a_max), so the planned acceleration has no step, whose 1/f
/// spectrum would otherwise swamp the saddle's x PSD below 2 Hz.
typedef struct {
    int n;                 ///< knots of the piecewise-linear v(t)
    /// s, m/s; t[0] = 0
    ///@{
    double *t, *v;
    ///@}
    /// n: integrals of v from t[0] to t[i] (m) and of that (m s), for the kernel
    ///@{
    double *P, *Q;
    ///@}
    double smooth;         ///< s, half-width of the triangular kernel (1; 0: the knots' v(t) as it is)
    double lead_in;        ///< s at vmin before the first sweep
    double a_max;          ///< m/s^2
    double duration;       ///< s, of the sweeps (the lead-in excluded)
} rc_speed_history;

/// Errors: RC_ERR_INPUT when the sweeps cannot cover [vmin, vmax] within the
/// duration at a_max, RC_ERR_NOMEM.
RC_API rc_status rc_speed_history_create(const rc_speed_density *d, double duration, double lead_in,
                                         double a_max, int sweeps, rc_speed_history **out);
/// A history through given knots (t increasing from 0, v > 0), e.g. a replayed
/// speed log; lead_in and duration as recorded, smooth as above (1 s).
/// Errors: RC_ERR_INPUT (fewer than 2 knots, t not increasing), RC_ERR_NOMEM.
RC_API rc_status rc_speed_history_from_knots(const double *t, const double *v, int n, double lead_in,
                                            double a_max, rc_speed_history **out);
/// A replayed speed log: after the lead-in at the log's first speed, the log
/// (linear between samples) played forward, then backward, then forward ...
/// until `duration` is filled (the mirror keeps the history continuous and
/// the time spent at each speed the log's), then limited to |a| <= a_max by
/// a forward pass (v_i within v_{i-1} ± a_max Δt: a log that accelerates
/// harder is followed as fast as the bound allows, late). Errors:
/// RC_ERR_INPUT (fewer than 2 samples, t not increasing from 0, v <= 0,
/// duration <= 0), RC_ERR_NOMEM.
RC_API rc_status rc_speed_history_replay(const rc_speed_log *log, double duration, double lead_in, double a_max,
                                         rc_speed_history **out);
RC_API void rc_speed_history_destroy(rc_speed_history *h);
/// Reference speed and acceleration at t; an rc_speed_fn.
RC_API void rc_speed_history_eval(const void *h, double t, double *v, double *a);

/* ---- signal processing ---- */

/// Welch PSD, one-sided per Hz, of x (n samples at fs Hz): Hann-windowed
/// segments of nseg samples, each with its mean removed, overlapping by
/// `overlap` samples; psd has nseg/2 + 1 points at f_i = i fs / nseg.
/// Returns the number of segments averaged (0: n < nseg, psd untouched; -1: no memory).
RC_API int rc_welch(const double *x, int n, double fs, int nseg, int overlap, double *psd);

/// Cascade of second-order sections b0 + b1 z^-1 + b2 z^-2 over 1 + a1 z^-1 + a2 z^-2.
typedef struct {
    int n;                    ///< sections used
    /// numerator and denominator coefficients per section (a[i][0] = 1)
    ///@{
    double b[4][3], a[4][3];
    ///@}
} rc_iir;

/// The ISO 2631-1 weighting w as a digital filter at sample rate fs: each
/// analogue stage of weighting.c (Hh, Hl, Ht, Hs) by the bilinear transform
/// prewarped at the stage's own corner frequency.
RC_API rc_iir rc_weighting_iir(rc_weighting w, double fs);
/// Filter x (n samples) into y (may alias x), starting from rest.
RC_API void rc_iir_filter(const rc_iir *f, const double *x, double *y, int n);
/// Complex response of the digital filter at f Hz.
RC_API double _Complex rc_iir_response(const rc_iir *f, double fs, double freq_hz);

/* ---- the journey ---- */

/// Options of a time-domain ride.
typedef struct {
    double duration;      ///< s analysed (60)
    double lead_in;       ///< s simulated at vmin before, not analysed (3)
    double a_max;         ///< m/s^2, acceleration bound of the speed history (2)
    int sweeps;           ///< monotone speed sweeps (1)
    uint64_t seed;        ///< road phases (1; MT19937 uses the low 32 bits)
    double segment_s;     ///< s, Welch segment (4: 0.25 Hz, every 5th point of the 0.05 Hz
                          ///< analysis grid), 50 % overlap
    double sample_rate;   ///< Hz (400)
    int hist_bins;        ///< speed histogram bins (30)
    bool linear_elements; ///< dampers at the mean of bump and rebound, no friction
    bool frequency_domain; ///< also run rc_analyze for the mission (true)
    rc_road_synth_options road;  ///< length set from the journey
    const rc_speed_log *replay;  ///< NULL: a sweep following the mission's density; else this log
                                 ///< replayed (rc_speed_history_replay) for `duration`
} rc_ride_options;

RC_API rc_ride_options rc_ride_defaults(void);

/// Results of a time-domain ride.
typedef struct {
    rc_sim_result *sim;       ///< full time histories (lead-in included)
    int first;                ///< first sample analysed (end of the lead-in)
    int n_f;                  ///< Welch grid
    double df;                ///< Hz
    int segments;             ///< Welch segments averaged
    /// output indices in sim
    ///@{
    int saddle_x, saddle_z;
    ///@}
    double *welch;            ///< sim->n_out × n_f, (m/s^2)^2/Hz
    double *fd_psd;           ///< 2 × n_f: frequency-domain mission mean of saddle x, z on the
                              ///< Welch grid, or NULL
    /// m/s^2: ISO time-domain weighted, kx, kz included
    ///@{
    double I_time, rms_x, rms_z;
    ///@}
    /// m/s^1.75
    ///@{
    double vdv_time, vdv_x, vdv_z;
    ///@}
    /// frequency-domain I and 1.4 I T^(1/4)
    ///@{
    double I_frequency, vdv_estimated;
    ///@}
    /// m, fork and shock
    ///@{
    double travel_max[2], travel_min[2];
    ///@}
    /// fraction of analysed time with a tyre unloaded
    ///@{
    double off_road[2], off_road_any;
    ///@}
    double tyre_load_min[2];           ///< N
    double adhesion_time[2];           ///< rms dynamic tyre load / mean load
    int hist_n;               ///< bins of the speed histogram
    double *hist_edges;       ///< hist_n + 1, m/s
    double *hist_density;     ///< hist_n, 1/(m/s): fraction of analysed time per unit speed
    double *mission_density;  ///< hist_n: the mission's mean density over each bin
    double ks_distance;       ///< sup |F_sim - F_mission| over the analysed samples
    double accel_max;         ///< m/s^2, max |dv_ref/dt|
    rc_results *fd;           ///< the frequency-domain analysis, or NULL
    rc_road_profile *profile; ///< the synthesised road
    rc_speed_history *history; ///< the speed history driven
    double wall_s;            ///< not set by the library: the caller times it
} rc_ride_result;

/// Simulate a mission. Errors as rc_simulate and rc_analyze; `why` says where.
RC_API rc_status rc_ride(const rc_model *m, const rc_mission *ms, const rc_ride_options *o,
                         rc_ride_result **out, char *why, size_t nw);
RC_API void rc_ride_result_destroy(rc_ride_result *r);

RC_END_DECLS

#endif
