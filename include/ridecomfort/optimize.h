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
#define RC_OPT_MAX_STARTS 8       ///< local searches from scan designs at most (rc_opt_problem.starts)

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
    int max_iterations;        ///< simplex iterations at most in each local search (400)
    int max_evaluations;       ///< designs evaluated at most, the start not counted (2000)
    double initial_step;       ///< first step of each run, a fraction of each parameter's range (0.25)
    int starts;                ///< local searches from scan designs after the one from x0 (3; 0: no scan)
} rc_opt_problem;

/// Defaults: no parameters, tolerance 1e-5, 400 iterations, 2000 evaluations, initial step 0.25, 3 starts.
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
    int restart;                  ///< simplex run of the design in its local search: 0 the first, k the k-th restart
    int search;                   ///< -1 the scan, 0 the local search from x0, k the one from the k-th scan start
    int stage;                    ///< 0 the simplex in every parameter, 1 the boundary search of an active constraint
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
/// a numerical failure is recorded in e->status and is not an error; out of
/// memory is (RC_ERR_NOMEM).
RC_API rc_status rc_opt_evaluate(const rc_opt_context *c, const rc_opt_problem *p, const double *x, rc_opt_eval *e,
                                 rc_diag_list *diags);

/// Designs of the scan of rc_optimize for n parameters: a grid of 17, 9 x 9 or 5 x 5 x 5
/// designs for 1, 2, 3 parameters, 32 n points of the Halton sequence beyond.
RC_API int rc_opt_scan_size(int n);

/// The result of a search.
typedef struct {
    rc_opt_eval best;              ///< the best design evaluated
    rc_opt_eval start;             ///< the starting design
    /// simplex iterations and designs evaluated
    ///@{
    int iterations, evaluations;
    ///@}
    int restarts;                  ///< simplex rounds after the first, summed over the local searches
    int searches;                  ///< local searches (1 + those from scan designs)
    int scanned;                   ///< designs of the scan
    bool converged;                ///< every local search ended by its last round finding no better design
} rc_opt_result;

/// Minimise p's objective from x0 (inside the bounds). Each parameter is
/// searched in the unbounded coordinate u with x = lo + (hi - lo)(1 + sin u)/2,
/// so every design evaluated lies within its bounds. A local search from x0;
/// then (starts > 0) a scan of the box (rc_opt_scan_size designs) and a local
/// search from each of its best `starts` local minima (scan designs no better
/// scan design is within one scan spacing of, away from the optima found so
/// far), the multistart rule of multi-level single linkage. A local search is
/// rounds of: Nelder-Mead from a fresh simplex at its best design (first step
/// initial_step of each range, towards the wider side; ending when the simplex
/// size, GSL's mean vertex distance from the centroid in u, is below tolerance,
/// or after 100 N iterations), then, when a constraint is active there (relative
/// slack below 1e-3) and N >= 2, a boundary search: Nelder-Mead in the other
/// N - 1 parameters with each design projected onto that constraint's boundary
/// by solving for the parameter its slack is most sensitive to (secant and
/// Illinois steps to a slack of 0 to 2e-9 relative, feasible side; a parameter
/// within 1e-3 of its range of a bound held at that bound). Rounds
/// repeat until one finds no better design (by 1e-9 relative: converged), or
/// max_iterations (per local search) or max_evaluations (in all, never more
/// designs than that, the start besides) end it, not converged. A search from
/// a scan design that reaches an earlier optimum (within 1 % of each range, no
/// better) stops there. Constraints by an extreme barrier with violation
/// ordering: a feasible design's merit is its objective; an infeasible one's is
/// B (1 + violation), and a failed design's 10 B, with B = 1e6 (1 + |objective
/// at x0|), above every feasible merit; so the best design is feasible whenever
/// a feasible one was evaluated, and from an infeasible start the search first
/// reduces the violation. Deterministic: the same inputs give the same designs
/// in the same order. A start that lacks a named result ends the search at once
/// (start.status RC_ERR_INPUT). Errors: RC_ERR_INPUT (overrides rejected;
/// diags), RC_ERR_NOMEM.
RC_API rc_status rc_optimize(const rc_opt_context *c, const rc_opt_problem *p, const double *x0, rc_opt_result *out,
                             rc_opt_fn fn, void *user, rc_diag_list *diags);


RC_END_DECLS

#endif
