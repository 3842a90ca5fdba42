/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Fitting vehicle parameters to a rig test: weighted least squares on the
 * log-magnitude and phase of the FRFs (GSL multifit_nlinear, Levenberg-
 * Marquardt), parameters named by the key paths of the design studies. */
#ifndef RIDECOMFORT_FIT_H
#define RIDECOMFORT_FIT_H

#include <stdbool.h>
#include <stddef.h>
#include "ridecomfort/rig.h"
#include "ridecomfort/study.h"
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

#define RC_FIT_MAX_PAR 12

/// One fitted parameter: a numeric vehicle key path and its bounds (SI).
typedef struct {
    char path[RC_MAX_PATH_LEN]; ///< vehicle parameter path, as in the vehicle file
    /// lo < start < hi
    ///@{
    double lo, hi;
    ///@}
} rc_fit_param;

/// What to fit and over which band.
typedef struct {
    int n_par;                ///< entries of par
    rc_fit_param par[RC_FIT_MAX_PAR]; ///< the fitted parameters
    double speed;               ///< m/s, model speed: the test's, or this when the rig did not roll (1)
    /// Hz, fitted band; 0, 0: the measured band
    ///@{
    double f_lo, f_hi;
    ///@}
    int max_iter;               ///< Levenberg-Marquardt iterations (100)
    double cond_max;            ///< largest accepted condition number of the scaled Jacobian (1e5)
} rc_fit_options;

RC_API rc_fit_options rc_fit_defaults(void);

/// What a fit found. Arrays on the measured frequency axis restricted to the band.
typedef struct {
    int n_par;                ///< entries of par
    rc_fit_param par[RC_FIT_MAX_PAR]; ///< the fitted parameters
    /// parameter values at the start and fitted
    ///@{
    double start[RC_FIT_MAX_PAR], value[RC_FIT_MAX_PAR];
    ///@}
    double sigma[RC_FIT_MAX_PAR];       ///< standard error (SI)
    double ci95[RC_FIT_MAX_PAR];        ///< half-width of the 95 % interval (Student t)
    double corr[RC_FIT_MAX_PAR * RC_FIT_MAX_PAR]; ///< n_par × n_par correlations
    double cond;                        ///< condition number of the column-scaled Jacobian
    /// residuals (2 per FRF point), LM iterations
    ///@{
    int n_res, iterations;
    ///@}
    /// weighted rms residual before and after
    ///@{
    double rms_start, rms;
    ///@}
    double speed;                       ///< m/s, model speed used
    /// fitted points and outputs (the test's)
    ///@{
    int n_f, n_out;
    ///@}
    char out_name[RC_FRF_MAX_OUT][RC_RIG_NAME]; ///< name of each fitted output
    double *freq;                       ///< n_f, Hz
    /// n_f × n_out × 2
    ///@{
    double _Complex *H_meas, *H_start, *H_fit;
    ///@}
    double *weight;                     ///< n_f × n_out × 2: gamma^2 / (1 - gamma^2), or 1
    double *coherence;                  ///< n_f × n_out × 2: the test's gamma^2 (1 without coherence records)
    double coherence_min;               ///< the test's threshold of low coherence (shaded in the fit figure)
} rc_fit_result;

/// Fit the parameters of o to the rig test t, starting from the values the
/// vehicle source gives. Errors: RC_ERR_INPUT (a path the file lacks or
/// that is not a number, a start outside its bounds, an output the model
/// lacks: in *diags), RC_ERR_NOT_IDENTIFIABLE (singular or ill-conditioned
/// Jacobian, a parameter at a bound: `why` names it), RC_ERR_NO_TRIM and the
/// model's errors during the iterations, RC_ERR_NOMEM.
RC_API rc_status rc_fit(const rc_vehicle_source *src, const rc_rig_test *t, const rc_fit_options *o,
                        rc_fit_result **out, rc_diag_list *diags, char *why, size_t n);
/// Free; accepts NULL.
RC_API void rc_fit_result_destroy(rc_fit_result *r);


RC_END_DECLS

#endif
