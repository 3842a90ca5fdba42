/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The best feasible point of an n x n grid of a two-parameter problem through
 * rc_opt_evaluate: the reference optimum of test_optimize and optimize_study. */
#ifndef RC_TESTS_OPT_GRID_H
#define RC_TESTS_OPT_GRID_H

#include <math.h>
#include "ridecomfort/optimize.h"

typedef struct {
    double best[2], f_best, con;  /* the best feasible point, its objective and first constraint */
    int feasible;                 /* feasible grid points */
    int failed;                   /* grid points without results (no trim, a mode gone, a failed call) */
} opt_grid;

/* Called when rc_opt_evaluate itself fails at x (the point counts as failed). */
typedef void (*opt_grid_error_fn)(const double x[2]);

/* The grid over [lo, hi] of each parameter, point i of n at lo + (hi - lo) i / (n - 1). */
static inline void opt_grid_best(const rc_opt_context *c, const rc_opt_problem *p, const double lo[2],
                                 const double hi[2], int n, opt_grid_error_fn on_error, opt_grid *g)
{
    *g = (opt_grid){ .f_best = INFINITY };
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double x[2] = { lo[0] + (hi[0] - lo[0]) * i / (n - 1), lo[1] + (hi[1] - lo[1]) * j / (n - 1) };
            rc_opt_eval e;
            if (rc_opt_evaluate(c, p, x, &e, NULL) != RC_OK) {
                if (on_error) on_error(x);
                g->failed++;
                continue;
            }
            if (e.status != RC_OK) { g->failed++; continue; }
            if (e.violation != 0) continue;
            g->feasible++;
            if (e.objective < g->f_best) {
                g->f_best = e.objective;
                g->best[0] = x[0];
                g->best[1] = x[1];
                g->con = p->n_constraints > 0 ? e.con_value[0] : 0;
            }
        }
}

#endif
