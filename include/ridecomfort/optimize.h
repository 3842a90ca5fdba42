/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Optimisation of a design: minimise a named result (compare.h) over
 * parameter paths (study.h) within bounds, subject to constraints on any
 * result, by the Nelder-Mead simplex of GSL in bounded coordinates. */
#ifndef RIDECOMFORT_OPTIMIZE_H
#define RIDECOMFORT_OPTIMIZE_H

#include <stdbool.h>
#include <stddef.h>

#include "ridecomfort/analysis.h"
#include "ridecomfort/compare.h"
#include "ridecomfort/study.h"
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

#define RC_OPT_MAX_PARAMS 16
#define RC_OPT_MAX_CONSTRAINTS 32

/// A parameter: a numeric vehicle key path and its bounds lo < hi (the key's unit).
typedef struct {
    char path[RC_MAX_PATH_LEN]; ///< vehicle parameter path, as in the vehicle file
    /// bounds of the parameter
    ///@{
    double lo, hi;
    ///@}
} rc_opt_param;

typedef enum { RC_CON_LE, RC_CON_GE } rc_con_op;

/// A constraint "result <= bound" or "result >= bound"; for a mission
/// result, mission is its index or -1 for every mission of the run.
typedef struct {
    char result[RC_RESULT_NAME]; ///< name of the constrained result
    int mission;              ///< mission index, -1: every mission
    rc_con_op op;             ///< comparison with bound
    double bound;             ///< in the result's unit
} rc_opt_constraint;

/// The problem. The objective is a named result; for a mission result,
/// objective_mission is its mission index or -1 for the mean over the missions.
typedef struct {
    int n_params;             ///< entries of param
    rc_opt_param param[RC_OPT_MAX_PARAMS]; ///< the optimised parameters
    char objective[RC_RESULT_NAME]; ///< name of the result minimised
    int objective_mission;    ///< mission index of the objective, -1: every mission
    int n_constraints;        ///< entries of con
    rc_opt_constraint con[RC_OPT_MAX_CONSTRAINTS]; ///< the constraints
    double tolerance;          ///< simplex size at which a run stops, in the bounded coordinates (1e-5 rad)
    int max_iterations;        ///< simplex iterations at most, over all runs (400)
    int max_evaluations;       ///< designs evaluated at most, the start not counted (2000)
    double initial_step;       ///< first step of each run, a fraction of each parameter's range (0.25)
} rc_opt_problem;

/// Defaults: no parameters, tolerance 1e-5, 400 iterations, 2000 evaluations, initial step 0.25.
RC_API rc_opt_problem rc_opt_defaults(void);

/// One evaluated design.
typedef struct {
    double x[RC_OPT_MAX_PARAMS];  ///< parameter values
    rc_status status;             ///< RC_OK, why the design has no results (no trim, unstable, ...), or
                                  ///< RC_ERR_INPUT: it lacks a named result (e.g. a mode gone overdamped)
    double objective;             ///< the result minimised (0 when status is not RC_OK)
    double con_value[RC_OPT_MAX_CONSTRAINTS]; ///< each constraint's result (the worst mission's for -1)
    double violation;             ///< sum of the constraints' relative violations; 0: feasible
    double merit;                 ///< what the simplex compares (see rc_optimize)
    /// 1-based count of designs; simplex iteration (0: the start)
    ///@{
    int evaluation, iteration;
    ///@}
    int restart;                  ///< simplex run of the design: 0 the first, k the k-th restart
    double size;                  ///< simplex size after that iteration
} rc_opt_eval;

/// Called after each evaluation (the search path); may be NULL.
typedef void (*rc_opt_fn)(void *user, const rc_opt_eval *e);

/// Everything a design's evaluation needs, prepared once.
typedef struct {
    const rc_vehicle_source *source; ///< the vehicle the parameters are set on
    const rc_mission *missions; ///< n_missions missions evaluated for each design
    int n_missions;           ///< entries of missions
    rc_analysis_options analysis;  ///< n_speeds 0 is enough
    bool need_sag;                 ///< a constraint or the objective uses static_sag.*
    const rc_study *study;         ///< the design engine of sweeps (may be NULL), on the same missions
    rc_study_workspace *ws;        ///< its scratch (with study)
} rc_opt_context;

/// Whether a result can be had from the design engine (rc_study_eval):
/// I, I0, Q, Q0, adhesion_index.*, modes.{bounce,pitch,front_hop,rear_hop}.*,
/// and static_sag.* (a trim at rest beside it). Others need a full analysis.
RC_API bool rc_opt_engine_result(const char *name);

/// Evaluate one design at parameter values x: through c->study when it is
/// given and every result of p is rc_opt_engine_result, else by rc_analyze. A design whose overrides the
/// schema rejects gives RC_ERR_INPUT with diagnostics in *diags (may be NULL);
/// a numerical failure is recorded in e->status and is not an error.
RC_API rc_status rc_opt_evaluate(const rc_opt_context *c, const rc_opt_problem *p, const double *x, rc_opt_eval *e,
                                 rc_diag_list *diags);

/// The result of a search.
typedef struct {
    rc_opt_eval best;              ///< the best design evaluated
    rc_opt_eval start;             ///< the starting design
    /// simplex iterations and designs evaluated
    ///@{
    int iterations, evaluations;
    ///@}
    int restarts;                  ///< simplex runs after the first
    bool converged;                ///< the last run's simplex below the tolerance and no better design in it
} rc_opt_result;

/// Minimise p's objective from x0 (inside the bounds). Each parameter is
/// searched in the unbounded coordinate u with x = lo + (hi - lo)(1 + sin u)/2,
/// so every design evaluated lies within its bounds. Nelder-Mead with
/// restarts: each run starts a fresh simplex at the best design so far, its
/// first step initial_step of each range (towards the wider side), and ends
/// when the simplex size (GSL's mean vertex distance from the centroid, in u)
/// is below tolerance; the search ends, converged, after the first run that
/// finds no better design (always at least one restart when the first run
/// improves on x0), or unconverged at max_iterations or max_evaluations
/// (never more designs than that, the start besides). Constraints by an extreme
/// barrier with violation ordering: a feasible design's merit is its
/// objective; an infeasible one's is B (1 + violation), and a failed design's
/// 10 B, with B = 1e6 (1 + |objective at x0|), above every feasible merit; so
/// the best design is feasible whenever a feasible one was evaluated, and
/// from an infeasible start the search first reduces the violation.
/// A start that lacks a named result ends the search at once (start.status
/// RC_ERR_INPUT). Errors: RC_ERR_INPUT (overrides rejected; diags), RC_ERR_NOMEM.
RC_API rc_status rc_optimize(const rc_opt_context *c, const rc_opt_problem *p, const double *x0, rc_opt_result *out,
                             rc_opt_fn fn, void *user, rc_diag_list *diags);


RC_END_DECLS

#endif
