/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rc_optimize against fine sweeps of the same evaluation (rc_opt_evaluate
 * through the design engine) on the reference scooter, vehicles/scooter150.yaml,
 * urban I0. Each sweep is computed here; "within the sweep's resolution" means
 * each parameter of the optimum within one grid spacing of the sweep's best
 * point, and the optimum at least as good as that point (a design the
 * optimizer could have found):
 *  - interior optimum: front damping x rear damping, bounds only;
 *  - optimum on a bound: rear damping x rear stiffness, stiffness >= 14 kN/m;
 *  - constrained: rear static sag at most 35 mm (active: a softer spring lowers
 *    I0), from the file's design, from an infeasible start and by coarse runs
 *    that need their restarts; every constraint holds at the optimum.
 * Also: every design within its bounds, the evaluation limit, and two runs
 * giving the same designs. */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "opt_grid.h"
#include "ridecomfort/config.h"
#include "ridecomfort/optimize.h"

#define MAX_GRID 31
#define SAG_LIMIT 0.035

typedef struct {
    const rc_opt_problem *p;
    int outside;     /* designs evaluated outside their bounds */
    int n;
} watch;

static void on_eval(void *user, const rc_opt_eval *e)
{
    watch *w = user;
    w->n++;
    for (int i = 0; i < w->p->n_params; i++)
        if (e->x[i] < w->p->param[i].lo || e->x[i] > w->p->param[i].hi) w->outside++;
}

static rc_opt_problem problem(const char *a, double alo, double ahi, const char *b, double blo, double bhi)
{
    rc_opt_problem p = rc_opt_defaults();
    p.n_params = 2;
    p.param[0] = (rc_opt_param){ "", alo, ahi };
    p.param[1] = (rc_opt_param){ "", blo, bhi };
    snprintf(p.param[0].path, sizeof p.param[0].path, "%s", a);
    snprintf(p.param[1].path, sizeof p.param[1].path, "%s", b);
    snprintf(p.objective, sizeof p.objective, "I0");
    p.objective_mission = 0;
    return p;
}

/* rear static sag at most 35 mm (active), front adhesion index at most 0.5 (inactive: 0.43 here) */
static void add_constraints(rc_opt_problem *p)
{
    p->n_constraints = 2;
    p->con[0] = (rc_opt_constraint){ "static_sag.rear", -1, RC_CON_LE, SAG_LIMIT };
    p->con[1] = (rc_opt_constraint){ "adhesion_index.front", 0, RC_CON_LE, 0.5 };
}

/* A fine sweep: n x n designs on p's box, the best (feasible) one. */
typedef struct {
    int n;
    double step[2];   /* the grid spacing of each parameter */
    double best[2], f_best;
    int feasible;     /* feasible grid points */
    int failed;       /* grid points without results */
} sweep;

static void evaluate_failed(const double x[2]) { CHECK(0, "sweep point %g, %g: rc_opt_evaluate failed", x[0], x[1]); }

static void fine_sweep(const rc_opt_context *c, const rc_opt_problem *p, int n, sweep *w)
{
    double lo[2] = { p->param[0].lo, p->param[1].lo }, hi[2] = { p->param[0].hi, p->param[1].hi };
    opt_grid g;
    opt_grid_best(c, p, lo, hi, n, evaluate_failed, &g);
    *w = (sweep){ .n = n, .best = { g.best[0], g.best[1] }, .f_best = g.f_best, .feasible = g.feasible,
                  .failed = g.failed };
    for (int k = 0; k < 2; k++) w->step[k] = (hi[k] - lo[k]) / (n - 1);
}

static void report(const char *what, const rc_opt_result *r, const sweep *w)
{
    printf("%s: optimum %.3f, %.3f, I0 %.4f (%d designs, %d iterations, %d restarts); sweep %dx%d best %.6g, %.6g, "
           "I0 %.4f (spacing %.6g, %.6g)\n", what, r->best.x[0], r->best.x[1], r->best.objective, r->evaluations,
           r->iterations, r->restarts, w->n, w->n, w->best[0], w->best[1], w->f_best, w->step[0], w->step[1]);
}

/* The optimum within the sweep's resolution: each parameter within one grid spacing of the
 * sweep's best point (the tolerance is the spacing), and no worse than that point (relative
 * 1e-9: the same evaluation, rounding only). */
static void check_against_sweep(const char *what, const rc_opt_result *r, const sweep *w)
{
    CHECK(r->converged, "%s: not converged after %d iterations, %d designs", what, r->iterations, r->evaluations);
    CHECK(r->best.objective <= w->f_best * (1 + 1e-9), "%s: I0 %.9g above the sweep's %.9g", what, r->best.objective,
          w->f_best);
    CHECK_NEAR(r->best.x[0], w->best[0], 0, w->step[0]);
    CHECK_NEAR(r->best.x[1], w->best[1], 0, w->step[1]);
    report(what, r, w);
}

static void check_constrained(const char *what, const rc_opt_result *r, const sweep *w)
{
    CHECK(r->best.status == RC_OK && r->best.violation == 0, "%s: optimum infeasible (violation %g)", what,
          r->best.violation);
    CHECK(r->best.con_value[0] <= SAG_LIMIT, "%s: rear sag %.9g above %g", what, r->best.con_value[0], SAG_LIMIT);
    CHECK(r->best.con_value[1] <= 0.5, "%s: front adhesion %.9g above 0.5", what, r->best.con_value[1]);
    check_against_sweep(what, r, w);
}

/* Minimise from x0, every design within the bounds, at most max_evaluations of them. */
static void optimize(const rc_opt_context *c, const rc_opt_problem *p, double x0a, double x0b, rc_opt_result *r)
{
    watch wt = { p, 0, 0 };
    rc_diag_list d = { 0 };
    double x0[2] = { x0a, x0b };
    CHECK(rc_optimize(c, p, x0, r, on_eval, &wt, &d) == RC_OK, "optimize from %g, %g", x0a, x0b);
    CHECK(wt.outside == 0 && wt.n == r->evaluations, "%d of %d designs outside the bounds", wt.outside, wt.n);
    CHECK(r->evaluations <= p->max_evaluations, "%d designs, limit %d", r->evaluations, p->max_evaluations);
    rc_diag_list_clear(&d);
}

/* the design engine of sweeps and a full analysis give the same results */
static void check_engine(rc_opt_context *c, const rc_opt_problem *p, rc_study *study, rc_study_workspace *ws)
{
    double xt[2] = { 900, 11000 };
    rc_opt_eval full, fast;
    c->study = NULL;
    c->ws = NULL;
    CHECK(rc_opt_evaluate(c, p, xt, &full, NULL) == RC_OK && full.status == RC_OK, "full analysis");
    c->study = study;
    c->ws = ws;
    CHECK(rc_opt_evaluate(c, p, xt, &fast, NULL) == RC_OK && fast.status == RC_OK, "design engine");
    /* the engine's mission weights are a Taylor series in the wheelbase (README): 3e-10 relative */
    CHECK_NEAR(fast.objective, full.objective, 1e-9, 0);
    CHECK_NEAR(fast.con_value[0], full.con_value[0], 1e-12, 0); /* the same static trim */
    CHECK_NEAR(fast.con_value[1], full.con_value[1], 1e-9, 0);
}

/* interior optimum, bounds only (a 13 x 11 sweep of this box has its best at 320, 800 N s/m);
 * the same bytes twice; the evaluation limit */
static void interior(const rc_opt_context *c)
{
    rc_opt_problem p = problem("suspension.front.damping", 20, 620, "suspension.rear.damping", 400, 1400);
    sweep w;
    fine_sweep(c, &p, MAX_GRID, &w); /* spacing 20 and 33.3 N s/m */
    rc_opt_result r, again, corner;
    optimize(c, &p, 600, 1350, &r);
    check_against_sweep("interior", &r, &w);
    CHECK(r.best.x[0] > p.param[0].lo + w.step[0] && r.best.x[0] < p.param[0].hi - w.step[0] &&
          r.best.x[1] > p.param[1].lo + w.step[1] && r.best.x[1] < p.param[1].hi - w.step[1],
          "interior: the optimum %g, %g should be inside the box", r.best.x[0], r.best.x[1]);
    optimize(c, &p, 600, 1350, &again);
    CHECK(!memcmp(r.best.x, again.best.x, sizeof r.best.x) && !memcmp(&r.best.objective, &again.best.objective,
          sizeof r.best.objective) && r.evaluations == again.evaluations, "interior: two runs differ");
    optimize(c, &p, 20, 400, &corner); /* from a corner of the box */
    check_against_sweep("interior, from a corner", &corner, &w);
    rc_opt_problem few = p;
    few.max_evaluations = 10;
    optimize(c, &few, 600, 1350, &r);
    CHECK(r.evaluations == 10 && !r.converged, "evaluation limit 10: %d designs, converged %d", r.evaluations,
          r.converged);
}

/* rear damping 300-1500 N s/m, rear stiffness: the optimum on the 14 kN/m bound, and on the
 * 35 mm sag limit over 8-20 kN/m */
static void rear_suspension(const rc_opt_context *c)
{
    rc_opt_problem q = problem("suspension.rear.damping", 300, 1500, "suspension.rear.stiffness", 14000, 20000);
    sweep w;
    fine_sweep(c, &q, 25, &w); /* spacing 50 N s/m, 250 N/m */
    rc_opt_result r;
    optimize(c, &q, 1350, 16000, &r); /* the file's values */
    check_against_sweep("stiffness bound", &r, &w);
    CHECK_NEAR(r.best.x[1], q.param[1].lo, 0, 1e-6 * q.param[1].lo); /* a softer spring lowers I0: on the bound */
    /* urban I0 of vehicles/scooter150.yaml as printed in the README's Table 3 (278.1) */
    CHECK_NEAR(r.start.objective, 278.1, 0, 0.05);

    rc_opt_problem p = q;
    p.param[1].lo = 8000;
    add_constraints(&p);
    fine_sweep(c, &p, 25, &w); /* spacing 50 N s/m, 500 N/m */
    /* the constraint is active: some of the box is infeasible */
    CHECK(w.feasible > 0 && w.feasible < 25 * 25, "%d feasible grid points", w.feasible);
    optimize(c, &p, 1350, 16000, &r);
    check_constrained("sag limit", &r, &w);
    optimize(c, &p, 750, 8000, &r); /* rear sag 67 mm */
    CHECK(r.start.violation > 0, "the start should violate the sag limit");
    check_constrained("sag limit, infeasible start", &r, &w);
    /* the restarts at work: a coarse search (first step 5 % of each range, runs ending at 1e-2
     * rad) stops in one run at 722.2 N s/m, I0 258.58 (measured with the restarts switched off:
     * 78 N s/m from the sweep's best, beyond its spacing); restarted it reaches the resolution */
    rc_opt_problem coarse = p;
    coarse.initial_step = 0.05;
    coarse.tolerance = 1e-2;
    optimize(c, &coarse, 1350, 16000, &r);
    CHECK(r.restarts >= 1, "coarse: %d restarts", r.restarts);
    check_constrained("sag limit, coarse runs", &r, &w);
}

/* Active constraints of other kinds, each against a 41 x 41 sweep computed here (the README's
 * study, tests/optimize_study.c, has them with the four paper missions; the objective and
 * constraints below are urban or vehicle results, so the same numbers):
 *  - bounce frequency at least 2.5 Hz over rider mass 50-110 kg x rear stiffness 8-24 kN/m:
 *    a heavier rider and a softer spring lower I0 and the frequency; along the limit two
 *    local optima, at 110 kg (I0 226.55) and at 93.5 kg on the 8 kN/m bound (219.06). Without
 *    the scan's starts the search from the file's design ends at the first (measured before:
 *    226.55, 11 and 21 spacings from the sweep's best, iteration limit reached);
 *  - bounce damping ratio at least 0.2 over front x rear damping: the unconstrained optimum
 *    (316, 806 N s/m) has 0.14, the optimum lies on the curved limit inside the box. From the
 *    file's design, and from 4/6 and 1/6 of the ranges (806.67, 500 N s/m; one of a 5 x 5 grid
 *    of starts), where the search without the boundary search and the scan stopped short along
 *    the limit (measured before: 509.9, 799.2 N s/m, I0 257.42, 3.4 spacings from the sweep's
 *    best);
 *  - front adhesion index at most 0.435 over front damping x front stiffness: a small
 *    feasible island (103 of 1681 grid points), the optimum on its edge at the stiffness
 *    bound. */
static void check_active(const char *what, const rc_opt_result *r, const sweep *w, const rc_opt_constraint *k)
{
    double v = r->best.con_value[0];
    CHECK(r->best.status == RC_OK && r->best.violation == 0 && (k->op == RC_CON_LE ? v <= k->bound : v >= k->bound),
          "%s: constraint %s %.12g against %g", what, k->result, v, k->bound);
    /* active: within 1e-6 relative of its limit */
    CHECK_NEAR(v, k->bound, 1e-6, 0);
    check_against_sweep(what, r, w);
}

static void other_constraints(const rc_opt_context *c)
{
    static const struct {
        const char *what, *a, *b;
        double alo, ahi, blo, bhi, x0a, x0b;
        rc_opt_constraint con;
    } cases[] = {
        { "bounce frequency >= 2.5 Hz", "bodies.rider.mass", "suspension.rear.stiffness", 50, 110, 8000, 24000, 75,
          16000, { "modes.bounce.frequency_hz", -1, RC_CON_GE, 2.5 } },
        { "bounce damping ratio >= 0.2", "suspension.front.damping", "suspension.rear.damping", 20, 1200, 300, 1500,
          750, 1350, { "modes.bounce.damping_ratio", -1, RC_CON_GE, 0.2 } },
        { "bounce damping ratio >= 0.2, from 806.67, 500", "suspension.front.damping", "suspension.rear.damping", 20,
          1200, 300, 1500, 20 + 1180.0 * 4 / 6, 300 + 1200.0 / 6, { "modes.bounce.damping_ratio", -1, RC_CON_GE, 0.2 } },
        { "front adhesion <= 0.435", "suspension.front.damping", "suspension.front.stiffness", 100, 1500, 8000, 30000,
          750, 17650, { "adhesion_index.front", 0, RC_CON_LE, 0.435 } },
    };
    sweep w;
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        rc_opt_problem p = problem(cases[k].a, cases[k].alo, cases[k].ahi, cases[k].b, cases[k].blo, cases[k].bhi);
        p.n_constraints = 1;
        p.con[0] = cases[k].con;
        /* the same problem from another start: the same sweep */
        if (k == 0 || strcmp(cases[k].a, cases[k - 1].a) || strcmp(cases[k].b, cases[k - 1].b) ||
            strcmp(cases[k].con.result, cases[k - 1].con.result))
            fine_sweep(c, &p, 41, &w);
        /* the constraint is active: part of the box is infeasible */
        CHECK(w.feasible > 0 && w.feasible + w.failed < 41 * 41, "%s: %d feasible grid points", cases[k].what, w.feasible);
        rc_opt_result r;
        optimize(c, &p, cases[k].x0a, cases[k].x0b, &r);
        check_active(cases[k].what, &r, &w, &p.con[0]);
    }
}

int main(void)
{
    rc_vehicle_source *src = NULL;
    rc_diag_list d = { 0 };
    rc_mission urban;
    CHECK(rc_vehicle_source_load(RC_SOURCE_DIR "/vehicles/scooter150.yaml", &src, &d) == RC_OK, "load vehicle");
    CHECK(rc_config_load_mission(RC_SOURCE_DIR "/vehicles/missions/urban.yaml", &urban, &d) == RC_OK, "load mission");
    rc_diag_list_clear(&d);
    if (check_failures) return CHECK_DONE();
    rc_opt_context c = { .source = src, .missions = &urban, .n_missions = 1, .analysis = rc_analysis_defaults(),
                         .need_sag = true };
    c.analysis.n_speeds = 0;
    rc_study *study = NULL;
    rc_study_workspace *ws = NULL;
    rc_study_options so = rc_study_defaults();
    char why[300];
    CHECK(rc_study_create(src, &urban, 1, &so, &study, why, sizeof why) == RC_OK &&
          rc_study_workspace_create(study, &ws) == RC_OK, "study: %s", why);
    rc_opt_problem p = problem("suspension.rear.damping", 300, 1500, "suspension.rear.stiffness", 8000, 20000);
    add_constraints(&p);
    check_engine(&c, &p, study, ws);
    interior(&c);
    rear_suspension(&c);
    other_constraints(&c);

    /* bad input: an unknown path is an input error with its diagnostic */
    rc_opt_problem bad = p;
    snprintf(bad.param[0].path, sizeof bad.param[0].path, "suspension.rear.dampng");
    rc_opt_eval e;
    double x0[2] = { 1350, 16000 };
    CHECK(rc_opt_evaluate(&c, &bad, x0, &e, &d) == RC_ERR_INPUT && d.n > 0 && strstr(d.items[0].message, "damping"),
          "unknown path: %s", d.n ? d.items[0].message : "no diagnostic");
    rc_diag_list_clear(&d);
    rc_study_workspace_destroy(ws);
    rc_study_destroy(study);
    rc_vehicle_source_destroy(src);
    return CHECK_DONE();
}
