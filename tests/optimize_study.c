/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Built, not run as a test: `./build/tests/optimize_study [N]` prints, for
 * two-parameter problems with an active constraint on the reference scooter
 * (vehicles/scooter150.yaml, the four paper missions of
 * templates/design-review.yaml), rc_optimize's optimum against the best
 * feasible point of an N x N sweep (41 by default) of the same box through the
 * same evaluation (rc_opt_evaluate with the design engine of `sweep`), and a
 * reference optimum: the sweep refined twice around its best feasible point
 * (41 x 41 over +-2 spacings, then over +-2 of those: resolution 1/100 of the
 * sweep's spacing). `optimize_study explore K` prints the objective and
 * constraint of problem K on a 9 x 9 grid; `optimize_study starts [K]` runs each problem from
 * 25 starts (a 5 x 5 grid at 1/6 ... 5/6 of each range). OPT_STUDY_DUMP=1 prints every
 * design (evaluation, search, stage, iteration, parameters, objective, constraint,
 * violation), OPT_STUDY_X0=A,B sets the start. README, "Optimising a design". */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ridecomfort/config.h"
#include "ridecomfort/optimize.h"
#include "opt_grid.h"

#define N_MISSIONS 4

static const char *const mission_file[N_MISSIONS] = { "uniform", "mean-speed", "main-road", "urban" };

typedef struct {
    const char *name;
    const char *a, *b;
    double alo, ahi, blo, bhi;
    const char *objective;
    int objective_mission; /* index in mission_file, -1 the mean */
    const char *con;
    int con_mission;
    rc_con_op op;
    double bound;
    double x0a, x0b;       /* the start; NAN: the file's value */
} study_problem;

#define FILE_VALUE NAN

static const study_problem problems[] = {
    { "rear sag", "suspension.rear.damping", "suspension.rear.stiffness", 300, 1500, 8000, 20000, "I0", 3,
      "static_sag.rear", -1, RC_CON_LE, 0.035, 1350, 16000 },
    { "front sag", "suspension.front.damping", "suspension.front.stiffness", 100, 1500, 6000, 24000, "Q0", -1,
      "static_sag.front", -1, RC_CON_LE, 0.030, 750, 17650 },
    { "front adhesion", "suspension.front.damping", "tyres.front.radial_stiffness", 100, 1500, 60000, 200000, "I0", 2,
      "adhesion_index.front", -1, RC_CON_LE, 0.40, 750, 126500 },
    { "bounce frequency", "bodies.rider.mass", "suspension.rear.stiffness", 50, 110, 8000, 24000, "I0", 3,
      "modes.bounce.frequency_hz", -1, RC_CON_GE, 2.5, 75, 16000 },
    { "bounce damping", "suspension.front.damping", "suspension.rear.damping", 20, 1200, 300, 1500, "I0", 3,
      "modes.bounce.damping_ratio", -1, RC_CON_GE, 0.20, 750, 1350 },
    { "rider position", "bodies.rider.center_of_mass[0]", "suspension.rear.damping", 0.45, 0.65, 300, 1500, "Q0", -1,
      "adhesion_index.rear", -1, RC_CON_LE, 0.36, 0.5565, 1350 },
    { "adh B", "suspension.front.damping", "suspension.front.stiffness", 100, 1500, 8000, 30000, "I0", 3,
      "adhesion_index.front", 3, RC_CON_LE, 0.435, 750, 17650 },
    { "freq B", "suspension.front.stiffness", "suspension.rear.stiffness", 8000, 30000, 8000, 24000, "I0", 3,
      "modes.bounce.frequency_hz", -1, RC_CON_GE, 2.6, 17650, 16000 },
    { "rear tyre", "suspension.rear.damping", "tyres.rear.radial_stiffness", 300, 1500, 50000, 200000, "Q0", -1,
      "adhesion_index.rear", -1, RC_CON_LE, 0.32, 1350, 91000 },
    { "pos B", "bodies.rider.center_of_mass[0]", "suspension.front.damping", 0.45, 0.65, 100, 1500, "I0", 3,
      "modes.pitch.damping_ratio", -1, RC_CON_GE, 0.3, 0.5565, 750 },
    { "pos freq", "bodies.rider.center_of_mass[0]", "suspension.rear.stiffness", 0.45, 0.65, 8000, 24000, "I0", 3,
      "modes.bounce.frequency_hz", -1, RC_CON_GE, 2.7, 0.5565, 16000 },
    { "tyre Q0", "suspension.front.damping", "tyres.front.radial_stiffness", 100, 1500, 60000, 200000, "Q0", -1,
      "adhesion_index.front", -1, RC_CON_LE, 0.42, 750, 126500 },
    { "rear tyre mr", "suspension.rear.damping", "tyres.rear.radial_stiffness", 300, 1500, 50000, 200000, "I0", 2,
      "adhesion_index.rear", 2, RC_CON_LE, 0.33, 1350, 91000 },
};
#define N_PROBLEMS ((int)(sizeof problems / sizeof problems[0]))

static rc_opt_problem make_problem(const study_problem *s)
{
    rc_opt_problem p = rc_opt_defaults();
    p.n_params = 2;
    p.param[0] = (rc_opt_param){ "", s->alo, s->ahi };
    p.param[1] = (rc_opt_param){ "", s->blo, s->bhi };
    snprintf(p.param[0].path, sizeof p.param[0].path, "%s", s->a);
    snprintf(p.param[1].path, sizeof p.param[1].path, "%s", s->b);
    snprintf(p.objective, sizeof p.objective, "%s", s->objective);
    p.objective_mission = s->objective_mission;
    p.n_constraints = 1;
    p.con[0] = (rc_opt_constraint){ "", s->con_mission, s->op, s->bound };
    snprintf(p.con[0].result, sizeof p.con[0].result, "%s", s->con);
    return p;
}

typedef opt_grid grid_best;

/* The best feasible point of an n x n grid over [lo, hi] of each parameter (clipped to the box). */
static void grid(const rc_opt_context *c, const rc_opt_problem *p, const double lo[2], const double hi[2], int n,
                 grid_best *g)
{
    opt_grid_best(c, p, lo, hi, n, NULL, g);
}

/* The grid refined around its best point: +-2 spacings, twice. */
static void refine(const rc_opt_context *c, const rc_opt_problem *p, const grid_best *g, const double h[2], grid_best *r)
{
    *r = *g;
    double s[2] = { h[0], h[1] };
    for (int round = 0; round < 2; round++) {
        double lo[2], hi[2];
        for (int k = 0; k < 2; k++) {
            lo[k] = fmax(p->param[k].lo, r->best[k] - 2 * s[k]);
            hi[k] = fmin(p->param[k].hi, r->best[k] + 2 * s[k]);
            s[k] = (hi[k] - lo[k]) / 40;
        }
        grid_best t;
        grid(c, p, lo, hi, 41, &t);
        if (t.f_best < r->f_best) *r = t;
    }
}

static void explore(const rc_opt_context *c, int k)
{
    rc_opt_problem p = make_problem(&problems[k]);
    printf("%s: rows %s, columns %s; objective / constraint\n", problems[k].name, p.param[0].path, p.param[1].path);
    for (int i = 0; i < 9; i++) {
        double xa = p.param[0].lo + (p.param[0].hi - p.param[0].lo) * i / 8;
        printf("%10.4g:", xa);
        for (int j = 0; j < 9; j++) {
            double x[2] = { xa, p.param[1].lo + (p.param[1].hi - p.param[1].lo) * j / 8 };
            rc_opt_eval e;
            if (rc_opt_evaluate(c, &p, x, &e, NULL) != RC_OK || e.status != RC_OK) printf("    failed     ");
            else printf(" %7.4g/%-7.4g", e.objective, e.con_value[0]);
        }
        printf("\n");
    }
}

/* From each start of a 5 x 5 grid of the box (the interior points of a 7 x 7 grid): how many
 * optima lie within one spacing of the reference in each parameter and no worse than the sweep,
 * the worst objective gap to the reference, designs evaluated (least, most). */
static void starts(const rc_opt_context *c, int k, int n)
{
    const study_problem *s = &problems[k];
    rc_opt_problem p = make_problem(s);
    double lo[2] = { p.param[0].lo, p.param[1].lo }, hi[2] = { p.param[0].hi, p.param[1].hi };
    double h[2] = { (hi[0] - lo[0]) / (n - 1), (hi[1] - lo[1]) / (n - 1) };
    grid_best g, ref;
    grid(c, &p, lo, hi, n, &g);
    refine(c, &p, &g, h, &ref);
    int good = 0, total = 0, emin = 1 << 30, emax = 0, unconv = 0;
    double worst = 0;
    for (int i = 1; i <= 5; i++)
        for (int j = 1; j <= 5; j++) {
            double x0[2] = { lo[0] + (hi[0] - lo[0]) * i / 6, lo[1] + (hi[1] - lo[1]) * j / 6 };
            rc_opt_result r;
            if (rc_optimize(c, &p, x0, &r, NULL, NULL, NULL) != RC_OK) continue;
            total++;
            if (getenv("OPT_STUDY_DUMP"))
                printf("  from %g, %g: %g, %g, %.6f, %d designs, %d searches, %d iterations, converged %d\n", x0[0], x0[1],
                       r.best.x[0], r.best.x[1], r.best.objective, r.evaluations, r.searches, r.iterations, r.converged);
            bool ok = r.best.status == RC_OK && r.best.violation == 0 && r.best.objective <= g.f_best * (1 + 1e-9) &&
                      fabs(r.best.x[0] - ref.best[0]) <= h[0] && fabs(r.best.x[1] - ref.best[1]) <= h[1];
            good += ok;
            unconv += !r.converged;
            double gap = r.best.violation == 0 ? (r.best.objective - ref.f_best) / ref.f_best : INFINITY;
            if (gap > worst) worst = gap;
            if (r.evaluations < emin) emin = r.evaluations;
            if (r.evaluations > emax) emax = r.evaluations;
        }
    printf("%-18s %2d of %2d starts within one spacing of the reference (%.6f), worst %+.3g %%, %d-%d designs, "
           "%d not converged\n", s->name, good, total, ref.f_best, 100 * worst, emin, emax, unconv);
}

/* Designs per local search and stage, and each search's best feasible objective. */
typedef struct {
    int n[1 + RC_OPT_MAX_STARTS + 1][2];
    double best[1 + RC_OPT_MAX_STARTS + 1];
} tally;

static void count(void *user, const rc_opt_eval *e)
{
    tally *t = user;
    int k = e->search + 1;
    t->n[k][e->stage]++;
    if (getenv("OPT_STUDY_DUMP"))
        printf("    %d %d %d %d %.10g %.10g %.10g %.10g %g\n", e->evaluation, e->search, e->stage, e->iteration, e->x[0],
               e->x[1], e->objective, e->con_value[0], e->violation);
    if (e->status == RC_OK && e->violation == 0 && e->objective < t->best[k]) t->best[k] = e->objective;
}

static void start_of(const rc_vehicle_source *src, const study_problem *s, double x0[2])
{
    (void)src;
    x0[0] = s->x0a;
    x0[1] = s->x0b;
    if (getenv("OPT_STUDY_X0")) sscanf(getenv("OPT_STUDY_X0"), "%lf,%lf", &x0[0], &x0[1]);
}

static void study(const rc_opt_context *c, int k, int n)
{
    const study_problem *s = &problems[k];
    rc_opt_problem p = make_problem(s);
    double lo[2] = { p.param[0].lo, p.param[1].lo }, hi[2] = { p.param[0].hi, p.param[1].hi };
    double h[2] = { (hi[0] - lo[0]) / (n - 1), (hi[1] - lo[1]) / (n - 1) };
    grid_best g, ref;
    grid(c, &p, lo, hi, n, &g);
    refine(c, &p, &g, h, &ref);
    double x0[2];
    start_of(c->source, s, x0);
    rc_opt_result r;
    clock_t t0 = clock();
    tally t;
    memset(&t, 0, sizeof t);
    for (int i = 0; i <= RC_OPT_MAX_STARTS + 1; i++) t.best[i] = INFINITY;
    rc_status st = rc_optimize(c, &p, x0, &r, count, &t, NULL);
    double ms = 1e3 * (double)(clock() - t0) / CLOCKS_PER_SEC;
    printf("\n%s: min %s%s%s s.t. %s %s %g (%d of %d grid points feasible)\n", s->name, s->objective,
           s->objective_mission >= 0 ? "@" : "", s->objective_mission >= 0 ? mission_file[s->objective_mission] : "",
           s->con, s->op == RC_CON_LE ? "<=" : ">=", s->bound, g.feasible, n * n);
    printf("  %s %g-%g (spacing %.6g), %s %g-%g (spacing %.6g)\n", s->a, lo[0], hi[0], h[0], s->b, lo[1], hi[1], h[1]);
    printf("  sweep %dx%d best feasible: %.6g, %.6g, objective %.6f, constraint %.6g\n", n, n, g.best[0], g.best[1],
           g.f_best, g.con);
    printf("  refined reference:        %.6g, %.6g, objective %.6f, constraint %.6g\n", ref.best[0], ref.best[1],
           ref.f_best, ref.con);
    if (st != RC_OK) { printf("  optimize: error %d\n", (int)st); return; }
    printf("  optimize: %.6g, %.6g, objective %.6f, constraint %.6g, violation %g, %d designs, %d restarts%s, %.0f ms\n",
           r.best.x[0], r.best.x[1], r.best.objective, r.best.con_value[0], r.best.violation, r.evaluations,
           r.restarts, r.converged ? "" : " (NOT converged)", ms);
    printf("  scan %d designs (best %.6f); searches:", t.n[0][0], t.best[0]);
    for (int i = 1; i <= r.searches; i++) printf(" [%d simplex + %d boundary, best %.6f]", t.n[i][0], t.n[i][1], t.best[i]);
    printf("\n");
    printf("  gap to the sweep: objective %+.3g %% ; %+.2f, %+.2f spacings; to the reference: %+.3g %%; %+.2f, %+.2f "
           "spacings\n", 100 * (r.best.objective - g.f_best) / g.f_best, (r.best.x[0] - g.best[0]) / h[0],
           (r.best.x[1] - g.best[1]) / h[1], 100 * (r.best.objective - ref.f_best) / ref.f_best,
           (r.best.x[0] - ref.best[0]) / h[0], (r.best.x[1] - ref.best[1]) / h[1]);
}

int main(int argc, char **argv)
{
    rc_vehicle_source *src = NULL;
    rc_diag_list d = { 0 };
    rc_mission ms[N_MISSIONS];
    int fail = rc_vehicle_source_load(RC_SOURCE_DIR "/vehicles/scooter150.yaml", &src, &d) != RC_OK;
    for (int k = 0; k < N_MISSIONS && !fail; k++) {
        char path[512];
        snprintf(path, sizeof path, "%s/vehicles/missions/%s.yaml", RC_SOURCE_DIR, mission_file[k]);
        fail = rc_config_load_mission(path, &ms[k], &d) != RC_OK;
    }
    rc_diag_list_clear(&d);
    if (fail) { fprintf(stderr, "optimize_study: cannot load the vehicle or the missions\n"); return 1; }
    rc_opt_context c = { .source = src, .missions = ms, .n_missions = N_MISSIONS, .analysis = rc_analysis_defaults(),
                         .need_sag = true };
    c.analysis.n_speeds = 0;
    rc_study *st = NULL;
    rc_study_workspace *ws = NULL;
    rc_study_options so = rc_study_defaults();
    char why[300];
    if (rc_study_create(src, ms, N_MISSIONS, &so, &st, why, sizeof why) != RC_OK ||
        rc_study_workspace_create(st, &ws) != RC_OK) { fprintf(stderr, "optimize_study: %s\n", why); return 1; }
    c.study = st;
    c.ws = ws;
    if (argc > 2 && !strcmp(argv[1], "explore")) explore(&c, atoi(argv[2]));
    else if (argc > 1 && !strcmp(argv[1], "starts")) {
        for (int k = 0; k < N_PROBLEMS; k++)
            if (argc < 3 || atoi(argv[2]) == k) starts(&c, k, 41);
    }
    else {
        int n = argc > 1 ? atoi(argv[1]) : 41;
        int only = argc > 2 ? atoi(argv[2]) : -1;
        for (int k = 0; k < N_PROBLEMS; k++)
            if (only < 0 || only == k) study(&c, k, n < 3 ? 41 : n);
    }
    rc_study_workspace_destroy(ws);
    rc_study_destroy(st);
    rc_vehicle_source_destroy(src);
    return 0;
}
