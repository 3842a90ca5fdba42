/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_ANALYSIS_H
#define RIDECOMFORT_ANALYSIS_H

#include <stdbool.h>
#include <stddef.h>
#include "ridecomfort/comfort.h"
#include "ridecomfort/frf.h"
#include "ridecomfort/modes.h"
#include "ridecomfort/rig.h"
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

#define RC_MAX_SPEEDS 16
#define RC_OUT_NAME 80

/// What to compute besides the indices.
typedef struct {
    rc_grid grid;              ///< 0-20 Hz in 0.05 Hz steps: 8 points per Hz resolve
                               ///< the wheelbase ripple V/p >= 3.8 Hz at 5 m/s
    double frf_speed;          ///< m/s, linearisation speed of the reported FRF (20)
    int n_speeds;              ///< correlated FRFs and speed PSDs (5, 20, 35 m/s)
    double speeds[RC_MAX_SPEEDS]; ///< m/s, the first n_speeds are used
    double nyquist_freq;       ///< Hz, marked frequency of the Nyquist plot (13.2)
    double nyquist_speed;      ///< m/s (20)
    bool relinearize;          ///< also re-linearise at every quadrature speed
    int relin_nodes;           ///< fixed speed nodes for that comparison (24)
} rc_analysis_options;

RC_API rc_analysis_options rc_analysis_defaults(void);

/// Whether a mission's linear result can be trusted (issue 12 item 6). Each
/// check assumes Gaussian responses, as the linear spectral method does:
/// - adhesion: index > RC_VALIDITY_ADHESION (0.5): the static load lies within
///   2 standard deviations of the dynamic load, so the tyre would have to
///   pull (leave the road) more than Phi(-2) = 2.3 % of the time;
/// - travel: 2 x the rms suspension travel (mission mean, 0 to the grid's
///   end) exceeds the margin from the static travel to the nearer stop
///   (top-out at 0 or the bump stop at `stroke`): a stop more than 4.6 % of the time;
/// - acceleration: the saddle's unweighted vertical rms (0 to freq_max)
///   exceeds g/2: more than 2.3 % of the time the sprung mass would need a
///   downward acceleration beyond g, which a tyre that can only push cannot give.
#define RC_VALIDITY_ADHESION 0.5
/// Whether the linear analysis of a mission can be trusted (see RC_VALIDITY_ADHESION).
typedef struct {
    bool checked;              ///< false: no model (measured FRFs) for the travel check
    bool valid;               ///< no reason below: the linear analysis is trusted
    double lift_fraction[2];   ///< Phi(-1/adhesion), front, rear
    double travel_rms[2];      ///< m, fork and shock
    double travel_static[2];   ///< m, at the trim
    double travel_margin[2];   ///< m, to the nearer stop
    double accel_rms_z;        ///< m/s^2, unweighted saddle z
    int n_reasons;            ///< entries of reasons
    char reasons[6][200];     ///< why the analysis is not valid, one sentence each
} rc_validity;

/// Results of one mission.
typedef struct {
    rc_mission mission;       ///< the mission analysed (a copy)
    double speed_lin;          ///< m/s, speed of the linearisation used (mission mean)
    double wheelbase;          ///< m, at that trim
    rc_indices idx;           ///< comfort indices of the mission
    const char *band;          ///< ISO 2631-1 comfort reaction for index_I
    double vdv;                ///< m/s^1.75, estimated; < 0 when no duration
    double adhesion[2];        ///< rms dynamic tyre load / static load, front, rear (NaN: not measured)
    double static_load[2];     ///< N
    double *point_rms;         ///< n_acc: weighted rms of each acceleration output, m/s^2
    double *wa;                ///< n_f: mission weight w_a per Hz, m^2/Hz
    double _Complex *w;         ///< n_f: w_r + i w_i per Hz at the wheelbase, m^2/Hz
    double *psd_mean;          ///< n_out × n_f, every FRF output, (m/s^2)^2/Hz or N^2/Hz
    double *psd_nowb;          ///< n_out × n_f, without wheelbase filtering (eq. 29)
    double *psd_weighted;      ///< 2 × n_f: kx^2 Wx^2 Gxx and kz^2 Wz^2 Gzz at the saddle
    bool relinearized;        ///< the relin_ and fixed_ indices below were computed
    /// indices with the FRF re-linearised at each speed node
    ///@{
    double relin_I0, relin_Q0;
    ///@}
    /// same speed nodes, FRF at the mission mean speed
    ///@{
    double fixed_I0, fixed_Q0;
    ///@}
    rc_validity validity;      ///< of the linear assumptions (rc_mission_validity)
    /// measured FRFs: the share of I^2 (0 to 1) from the grid frequencies
    /// where a saddle channel of that axis (x or z, to either pad) has a
    /// coherence below coherence_min: the weighted PSD of each axis kept only
    /// there, integrated as I^2 is (rc_indices_compute); 0 for the model
    double low_coherence_share;
} rc_mission_result;

/// Everything rc_analyze computes: trim, modes, FRFs, speed PSDs and the missions' results.
typedef struct {
    int n_f;                  ///< points of the frequency grid
    double df;                 ///< Hz
    bool measured;             ///< FRFs of a rig test: trim holds only speed and wheelbase, no lin, no modes
    bool tyre_loads;           ///< the last two outputs are the tyre loads (a rig test may lack them)
    double *coherence;         ///< measured: n_f × n_out × 2 coherence on the grid; NULL for the model
    unsigned char *low_coherence; ///< measured: n_f, 1 where a saddle channel is below coherence_min
    int n_low_coherence;      ///< measured: frequencies flagged in low_coherence
    double coherence_min;     ///< measured: the rig test's coherence threshold
    double band[2];            ///< measured: first and last measured frequency, Hz
    char source_name[RC_OUT_NAME]; ///< measured: the test's name
    double _Complex nyquist_H[RC_FRF_MAX_OUT * 2]; ///< n_out × 2 at nyquist_freq
    rc_trim trim;              ///< at frf_speed
    rc_linear lin;            ///< linearisation at the trim (model only)
    rc_modes modes;           ///< modes at the trim (model only)
    /// FRF outputs: n_acc accelerations, then 2 tyre loads
    ///@{
    int n_out, n_acc;
    ///@}
    char out_name[RC_FRF_MAX_OUT][RC_OUT_NAME]; ///< name of each FRF output
    /// output indices
    ///@{
    int saddle_x, saddle_z;
    ///@}
    double _Complex *H;         ///< n_f × n_out × 2 at frf_speed
    int n_speeds;             ///< entries of speeds
    double speeds[RC_MAX_SPEEDS]; ///< m/s, the first n_speeds are used
    double *corr_mag;          ///< n_speeds × n_acc × n_f: |H*(f, V)|
    rc_road speed_road;        ///< road of the speed PSDs (first mission's)
    double *road_psd;          ///< n_speeds × n_f, m^2/Hz
    double *acc_psd;           ///< n_speeds × n_acc × n_f
    /// Hz and m/s: marked point of the Nyquist plot
    ///@{
    double nyquist_freq, nyquist_speed;
    ///@}
    int n_missions;           ///< entries of missions
    rc_mission_result *missions; ///< n_missions results, in input order
} rc_results;

/// Where an analysis takes its FRFs from: a model (trimmed and linearised at
/// each speed it needs) or a rig test (measured FRFs interpolated onto the
/// grid, the same at every speed). Exactly one is set.
typedef struct {
    const rc_model *model;    ///< the model to analyse, or NULL when measured is given
    const rc_rig_test *measured; ///< measured FRFs to analyse instead of a model, or NULL
} rc_frf_source;

/// The full analysis from either source. A measured source is interpolated
/// by rc_rig_interp; a grid beyond the measured band, or --relinearize, is
/// RC_ERR_INPUT with `why` naming the band. Other errors as rc_analyze.
RC_API rc_status rc_analyze_source(const rc_frf_source *src, const rc_mission *missions, int n_missions,
                                   const rc_analysis_options *opt, rc_results **out, char *why, size_t n);

/// Full frequency-domain analysis of a vehicle over missions. Errors:
/// RC_ERR_NO_TRIM, RC_ERR_UNSTABLE, RC_ERR_NOT_SPD, RC_ERR_EIGEN,
/// RC_ERR_SINGULAR, RC_ERR_NOMEM; `why` (size n) names the speed or mission.
RC_API rc_status rc_analyze(const rc_model *m, const rc_mission *missions, int n_missions,
                            const rc_analysis_options *opt, rc_results **out, char *why, size_t n);
RC_API void rc_results_destroy(rc_results *r);

/// Check a mission result's linear assumptions (see rc_validity), with the
/// trim and linearisation it was computed from (model may be NULL: then only
/// the adhesion and acceleration checks). Errors: RC_ERR_NOMEM, RC_ERR_SINGULAR.
RC_API rc_status rc_mission_validity(const rc_model *m, const rc_trim *t, const rc_linear *lin, const rc_results *r,
                                     rc_mission_result *mr);

/* The work estimate, checked before any work by every command that analyses
 * (analyze, report, sweep, simulate, ...). Its unit is one term of the speed
 * quadrature at one frequency point (the mission weights' inner loop, the
 * dominant cost): frequency points x speed nodes, summed over missions, plus
 * one per frequency point and correlated speed, relinearisation node and
 * design. Measured here (scooter150, the four paper missions): the default
 * 401-point grid is 4.2e5 terms in 0.12 s of CPU, --df 0.002 is 1.06e7 terms in
 * 2.5 s, so RC_WORK_LIMIT (5e7, 118 times the default) is about 12 s;
 * RC_MEMORY_LIMIT bounds the result arrays. */
#define RC_WORK_LIMIT 5e7
#define RC_MEMORY_LIMIT (1024.0 * 1024 * 1024)  /* bytes of results: 1 GiB */

/// Work estimate of an analysis (see RC_WORK_LIMIT, RC_MEMORY_LIMIT).
typedef struct {
    double evaluations;  ///< quadrature terms (see above)
    double bytes;        ///< result and workspace arrays
} rc_work;

/// Work of rc_analyze(missions, opt) followed by `designs` design evaluations
/// (sensitivity maps, sweeps; 0 for none) at wheelbase p (m), before doing it.
/// RC_ERR_NOMEM when its scratch arrays cannot be allocated.
RC_API rc_status rc_analysis_work(const rc_mission *missions, int n_missions, const rc_analysis_options *opt,
                                  double designs, double wheelbase_m, rc_work *out);

/// The fast path of a design sweep: I0 and Q0 of each mission, with weights
/// prepared once (rc_mission_weights) and trims started from `guess` (may be
/// NULL). idx has n_missions entries. Errors as rc_analyze.
typedef struct rc_design_workspace rc_design_workspace;
RC_API rc_status rc_design_workspace_create(const rc_mission *missions, int n_missions, rc_grid grid,
                                            double wheelbase, rc_design_workspace **out);
RC_API void rc_design_workspace_destroy(rc_design_workspace *ws);
RC_API rc_status rc_design_indices(rc_design_workspace *ws, const rc_model *m, const rc_state *guess,
                                   rc_indices *idx);

RC_END_DECLS

#endif
