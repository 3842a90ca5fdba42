/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Design optimisation (optimize.h): GSL's Nelder-Mead simplex
 * (nmsimplex2) in bounded coordinates, constraints by an extreme barrier
 * ordered by violation. */
#include "ridecomfort/optimize.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multimin.h>

#include "gsl_errors.h"


rc_opt_problem rc_opt_defaults(void)
{
    rc_opt_problem p;
    memset(&p, 0, sizeof p);
    p.objective_mission = -1;
    p.tolerance = 1e-5;
    p.max_iterations = 400;
    p.max_evaluations = 2000;
    p.initial_step = 0.25;
    p.starts = 3;
    return p;
}

/* ---- one design ---- */

/* A result over the missions it applies to: mission k, the mean over all (mean), or the worst. */
static bool result_over(const rc_result_set *s, const char *name, int k, int n_missions, bool mean, bool worst_high,
                        double *out)
{
    if (rc_result_scope(name) != 1 || k >= 0) return rc_result_value(s, name, k, out);
    double acc = 0;
    for (int j = 0; j < n_missions; j++) {
        double v;
        if (!rc_result_value(s, name, j, &v)) return false;
        if (mean) acc += v / n_missions;
        else if (j == 0 || (worst_high ? v > acc : v < acc)) acc = v;
    }
    *out = acc;
    return true;
}

/* Relative violation of one constraint by value v. */
static double violation(const rc_opt_constraint *c, double v)
{
    double scale = fabs(c->bound) > 1e-12 ? fabs(c->bound) : 1;
    double d = c->op == RC_CON_LE ? v - c->bound : c->bound - v;
    return d > 0 ? d / scale : 0;
}

/* Results of a valid design: analysis, sag, objective and constraints. */
static rc_status design_results(const rc_opt_context *c, const rc_opt_problem *p, const rc_vehicle *v, rc_opt_eval *e)
{
    rc_model *m = NULL;
    rc_results *r = NULL;
    char why[300];
    rc_result_set s = { 0 };
    rc_status st = rc_model_create(v, &m);
    if (st == RC_OK) st = rc_analyze(m, c->missions, c->n_missions, &c->analysis, &r, why, sizeof why);
    if (st == RC_OK && c->need_sag) st = rc_static_sag(m, s.static_sag, why, sizeof why);
    s.r = r;
    if (st == RC_OK && !result_over(&s, p->objective, p->objective_mission, c->n_missions, true, true, &e->objective))
        st = RC_ERR_INPUT;
    for (int i = 0; i < p->n_constraints && st == RC_OK; i++) {
        const rc_opt_constraint *k = &p->con[i];
        if (!result_over(&s, k->result, k->mission, c->n_missions, false, k->op == RC_CON_LE, &e->con_value[i]))
            st = RC_ERR_INPUT;
        else e->violation += violation(k, e->con_value[i]);
    }
    rc_results_destroy(r);
    rc_model_destroy(m);
    return st;
}

/* ---- one design through the design engine of sweeps ---- */

static int engine_mode(const char *key, size_t len)
{
    for (int k = 0; k < RC_STUDY_N_MODES; k++)
        if (strlen(rc_study_mode_name(k)) == len && !strncmp(rc_study_mode_name(k), key, len)) return k;
    return -1;
}

bool rc_opt_engine_result(const char *name)
{
    static const char *const direct[] = { "I", "I0", "Q", "Q0", "adhesion_index.front", "adhesion_index.rear",
                                          "static_sag.front", "static_sag.rear", NULL };
    for (const char *const *d = direct; *d; d++)
        if (!strcmp(name, *d)) return true;
    if (strncmp(name, "modes.", 6) || rc_result_scope(name) != 0) return false;
    const char *key = name + 6, *dot = strrchr(key, '.');
    return dot && engine_mode(key, (size_t)(dot - key)) >= 0;
}

/* A result from the engine's record of a design (false: the design lacks it). */
static bool engine_value(const rc_study_result *r, const double sag[2], const char *name, int k, double *out)
{
    const rc_study_mission *m = k >= 0 ? &r->mission[k] : NULL;
    if (!strcmp(name, "I") && m) { *out = m->index_I; return true; }
    if (!strcmp(name, "I0") && m) { *out = m->index_I0; return true; }
    if (!strcmp(name, "Q") && m) { *out = m->index_Q; return true; }
    if (!strcmp(name, "Q0") && m) { *out = m->index_Q0; return true; }
    if (!strcmp(name, "adhesion_index.front") && m) { *out = m->adhesion[0]; return true; }
    if (!strcmp(name, "adhesion_index.rear") && m) { *out = m->adhesion[1]; return true; }
    if (!strcmp(name, "static_sag.front")) { *out = sag[0]; return true; }
    if (!strcmp(name, "static_sag.rear")) { *out = sag[1]; return true; }
    const char *key = name + 6, *dot = strrchr(key, '.');
    int mode = strncmp(name, "modes.", 6) || !dot ? -1 : engine_mode(key, (size_t)(dot - key));
    if (mode < 0 || !r->has_mode[mode]) return false;
    *out = !strcmp(dot + 1, "frequency_hz") ? r->mode_freq_hz[mode] : r->mode_damping[mode];
    return true;
}

/* A result over missions as result_over, from the engine's record. */
static bool engine_over(const rc_study_result *r, const double sag[2], const char *name, int k, int n_missions,
                        bool mean, bool worst_high, double *out)
{
    if (rc_result_scope(name) != 1 || k >= 0) return engine_value(r, sag, name, k, out);
    double acc = 0;
    for (int j = 0; j < n_missions; j++) {
        double v;
        if (!engine_value(r, sag, name, j, &v)) return false;
        if (mean) acc += v / n_missions;
        else if (j == 0 || (worst_high ? v > acc : v < acc)) acc = v;
    }
    *out = acc;
    return true;
}

static bool engine_serves(const rc_opt_context *c, const rc_opt_problem *p)
{
    if (!c->study || !c->ws || !rc_opt_engine_result(p->objective)) return false;
    for (int i = 0; i < p->n_constraints; i++)
        if (!rc_opt_engine_result(p->con[i].result)) return false;
    return true;
}

static rc_status engine_results(const rc_opt_context *c, const rc_opt_problem *p, const rc_vehicle *v, rc_opt_eval *e)
{
    rc_study_result r;
    rc_status st = rc_study_eval_vehicle(c->study, c->ws, v, &r);
    if (st == RC_OK) st = r.status;
    double sag[2] = { 0, 0 };
    if (st == RC_OK && c->need_sag) {
        rc_model *m = NULL;
        char why[300];
        st = rc_model_create(v, &m);
        if (st == RC_OK) st = rc_static_sag(m, sag, why, sizeof why);
        rc_model_destroy(m);
    }
    if (st == RC_OK && !engine_over(&r, sag, p->objective, p->objective_mission, c->n_missions, true, true, &e->objective))
        st = RC_ERR_INPUT;
    for (int i = 0; i < p->n_constraints && st == RC_OK; i++) {
        const rc_opt_constraint *k = &p->con[i];
        if (!engine_over(&r, sag, k->result, k->mission, c->n_missions, false, k->op == RC_CON_LE, &e->con_value[i]))
            st = RC_ERR_INPUT;
        else e->violation += violation(k, e->con_value[i]);
    }
    return st;
}

rc_status rc_opt_evaluate(const rc_opt_context *c, const rc_opt_problem *p, const double *x, rc_opt_eval *e,
                          rc_diag_list *diags)
{
    memset(e, 0, sizeof *e);
    rc_override ov[RC_OPT_MAX_PARAMS];
    for (int i = 0; i < p->n_params; i++) {
        e->x[i] = x[i];
        ov[i] = (rc_override){ .path = p->param[i].path, .value = x[i], .origin = "--vary" };
    }
    rc_vehicle v;
    rc_diag_list local = { 0 };
    rc_status st = rc_vehicle_source_apply(c->source, ov, p->n_params, &v, diags ? diags : &local);
    rc_diag_list_clear(&local);
    if (st != RC_OK) return st;
    /* RC_ERR_INPUT here: the design lacks a named result (a mode gone overdamped) */
    e->status = engine_serves(c, p) ? engine_results(c, p, &v, e) : design_results(c, p, &v, e);
    return e->status == RC_ERR_NOMEM ? RC_ERR_NOMEM : RC_OK; /* the run's failure, not the design's */
}

/* ---- the search ---- */

#define RC_OPT_CACHE 8

typedef struct {
    const rc_opt_context *c;
    const rc_opt_problem *p;
    rc_opt_fn fn;
    void *user;
    rc_diag_list *diags;
    double barrier;
    int evaluations;
    int iteration;             /* simplex iterations of this local search */
    double size;
    int restart;               /* simplex runs of this local search before the current one */
    int search_no;             /* -1 the scan, 0 the search from the start, k from the k-th scan start */
    int stage;                 /* 0 the simplex in all parameters, 1 the boundary search */
    bool capped;               /* the evaluation limit was reached */
    rc_status error;           /* an input error stops the search */
    rc_opt_eval best;          /* the best design of the whole search */
    rc_opt_eval local;         /* the best design of this local search */
    /* the boundary search: constraint con held at its limit by solving for parameter j */
    int con, j;
    double grad[RC_OPT_MAX_PARAMS]; /* d slack / d x_i at the local optimum */
    double last[RC_OPT_MAX_PARAMS]; /* the last design projected onto the boundary (feasible) */
    bool held[RC_OPT_MAX_PARAMS];   /* parameters held at a bound they are within 1e-3 of the range of */
    int n_free;                     /* parameters of the boundary search's simplex */
    struct { double v[RC_OPT_MAX_PARAMS], merit; } cache[RC_OPT_CACHE];  /* the last projections */
    int n_cache, next_cache;
    /* optima of the earlier local searches */
    double found[1 + RC_OPT_MAX_STARTS][RC_OPT_MAX_PARAMS], found_merit[1 + RC_OPT_MAX_STARTS];
    int n_found;
} search;

static double to_x(const rc_opt_param *q, double u) { return q->lo + (q->hi - q->lo) * 0.5 * (1 + sin(u)); }

static double to_u(const rc_opt_param *q, double x)
{
    double t = 2 * (x - q->lo) / (q->hi - q->lo) - 1;
    return asin(t < -1 ? -1 : t > 1 ? 1 : t);
}

static double merit_of(const search *s, const rc_opt_eval *e)
{
    if (e->status != RC_OK) return 10 * s->barrier;
    return e->violation > 0 ? s->barrier * (1 + e->violation) : e->objective;
}

/* Evaluate the design x (into *e when e is given); its merit. Beyond the evaluation limit or
 * after an input error nothing is evaluated (e->status RC_ERR_INPUT, merit 100 B). */
static double evaluate(search *s, const double *x, rc_opt_eval *e)
{
    rc_opt_eval tmp;
    if (!e) e = &tmp;
    if (s->error == RC_OK && s->evaluations >= s->p->max_evaluations) s->capped = true;
    if (s->error != RC_OK || s->capped) {
        memset(e, 0, sizeof *e);
        e->status = RC_ERR_INPUT;
        return e->merit = 100 * s->barrier;
    }
    rc_status st = rc_opt_evaluate(s->c, s->p, x, e, s->diags);
    if (st != RC_OK) {
        s->error = st;
        e->status = RC_ERR_INPUT;
        return e->merit = 100 * s->barrier;
    }
    e->merit = merit_of(s, e);
    e->evaluation = ++s->evaluations;
    e->iteration = s->iteration;
    e->restart = s->restart;
    e->search = s->search_no;
    e->stage = s->stage;
    e->size = s->size;
    if (e->merit < s->best.merit) s->best = *e;
    if (e->merit < s->local.merit) s->local = *e;
    if (s->fn) s->fn(s->user, e);
    return e->merit;
}

static double merit_fn(const gsl_vector *u, void *params)
{
    search *s = params;
    double x[RC_OPT_MAX_PARAMS];
    for (int i = 0; i < s->p->n_params; i++) x[i] = to_x(&s->p->param[i], gsl_vector_get(u, (size_t)i));
    double m = evaluate(s, x, NULL);
    return s->error != RC_OK ? GSL_NAN : m;
}

/* ---- one simplex run ---- */

/* The first step of a simplex from u, parameter q: a change of x by the fraction frac of
 * the range as a step in the bounded coordinate, towards the wider side of the range (the
 * narrower side when flip, if the step fits there: restarts alternate). */
static double first_step(const rc_opt_param *q, double frac, double u, bool flip)
{
    double x = to_x(q, u), t = (x - q->lo) / (q->hi - q->lo);
    bool down = (t > 0.5) != flip;
    if (down && t - frac < 0) down = false;
    else if (!down && t + frac > 1) down = true;
    double to = down ? t - frac : t + frac;
    return to_u(q, q->lo + (q->hi - q->lo) * to) - to_u(q, x);
}

/* One Nelder-Mead run of f from u with first steps step (nmsimplex2, a fresh simplex); ends
 * when its size is below the tolerance (*converged), after max_iter iterations, at the
 * evaluation limit, or on an error. */
static rc_status simplex_run(search *s, gsl_multimin_function *f, gsl_vector *u, gsl_vector *step, int max_iter,
                             bool *converged)
{
    *converged = false;
    gsl_multimin_fminimizer *mm = gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, f->n);
    if (!mm) return RC_ERR_NOMEM;
    s->size = 0;
    int gs = gsl_multimin_fminimizer_set(mm, f, u, step);
    for (int k = 0; gs == GSL_SUCCESS && s->error == RC_OK && k < max_iter && !s->capped; k++) {
        s->iteration++;
        gs = gsl_multimin_fminimizer_iterate(mm);
        s->size = gsl_multimin_fminimizer_size(mm);
        if (gs == GSL_SUCCESS && !s->capped && gsl_multimin_test_size(s->size, s->p->tolerance) == GSL_SUCCESS) {
            *converged = true;
            break;
        }
    }
    gsl_multimin_fminimizer_free(mm);
    if (s->error != RC_OK) return s->error;
    return RC_OK;
}

/* Whether a run found a better design than the best before it (by more than 1e-9 relative). */
static bool improved(double before, double after) { return after < before - 1e-9 * fabs(before); }

/* Iterations left to this local search. */
static int iterations_left(const search *s) { return s->p->max_iterations - s->iteration; }

/* ---- the boundary search: a simplex along an active constraint ---- */

/* Slack of constraint k at e, relative to its limit (>= 0 feasible); NAN for a failed design. */
static double slack(const rc_opt_problem *p, int k, const rc_opt_eval *e)
{
    if (e->status != RC_OK) return NAN;
    const rc_opt_constraint *c = &p->con[k];
    double scale = fabs(c->bound) > 1e-12 ? fabs(c->bound) : 1;
    return (c->op == RC_CON_LE ? c->bound - e->con_value[k] : e->con_value[k] - c->bound) / scale;
}

/* The active constraint at the local optimum (least slack, below 1e-3) and the parameter the
 * boundary is solved for (the one the slack is most sensitive to, as a fraction of its range:
 * one-sided differences of 1e-4 of each range, towards the wider side); false when none. */
static bool boundary_setup(search *s)
{
    const rc_opt_problem *p = s->p;
    const rc_opt_eval at = s->local;
    s->con = -1;
    double least = 1e-3;
    for (int k = 0; k < p->n_constraints; k++) {
        double h = slack(p, k, &at);
        if (h >= 0 && h < least) { least = h; s->con = k; }
    }
    if (s->con < 0 || p->n_params < 2 || at.violation > 0) return false;
    memcpy(s->last, at.x, sizeof s->last);
    for (int i = 0; i < p->n_params; i++) {
        const rc_opt_param *q = &p->param[i];
        double t = (at.x[i] - q->lo) / (q->hi - q->lo);
        s->held[i] = t < 1e-3 || t > 1 - 1e-3;
        if (s->held[i]) s->last[i] = t < 0.5 ? q->lo : q->hi;
    }
    double most = 0;
    s->n_free = 0;
    for (int i = 0; i < p->n_params; i++) {
        const rc_opt_param *q = &p->param[i];
        if (s->held[i]) continue;
        double d = 1e-4 * (q->hi - q->lo) * (at.x[i] < 0.5 * (q->lo + q->hi) ? 1 : -1), x[RC_OPT_MAX_PARAMS];
        memcpy(x, at.x, sizeof x);
        x[i] += d;
        rc_opt_eval e;
        evaluate(s, x, &e);
        double g = (slack(p, s->con, &e) - least) / d;
        if (!isfinite(g)) return false;
        s->grad[i] = g;
        s->n_free++;
        if (fabs(g) * (q->hi - q->lo) > most) { most = fabs(g) * (q->hi - q->lo); s->j = i; }
    }
    s->n_free--;              /* j is solved for */
    for (int i = 0; i < p->n_params; i++)
        if (s->held[i]) s->grad[i] = 0;
    return most > 0;
}

/* Slack aimed at by the projection: just inside the feasible side, so that rounding leaves the
 * projected design feasible. */
#define RC_OPT_SLACK_TARGET 1e-9

/* x_j on the tangent plane of the boundary at the last projected design (the slack's
 * gradient at the local optimum), within the bounds. */
static double predict(const search *s, const double *x)
{
    const rc_opt_param *q = &s->p->param[s->j];
    double t = s->last[s->j];
    for (int i = 0; i < s->p->n_params; i++)
        if (i != s->j) t -= s->grad[i] / s->grad[s->j] * (x[i] - s->last[i]);
    return t < q->lo ? q->lo : t > q->hi ? q->hi : t;
}

/* The design x with x_j moved onto the boundary: slack between 0 and 2e-9 (relative), from
 * the tangent-plane prediction by secant steps (at most a tenth of the range each) until the
 * root is bracketed, then the Illinois rule, at most 12 designs; a root beyond a bound stops
 * at the bound. The least merit of the designs evaluated (their best feasible one's
 * objective). */
static double project(search *s, double *x)
{
    const rc_opt_param *q = &s->p->param[s->j];
    double range = q->hi - q->lo, slope = s->grad[s->j], tau = RC_OPT_SLACK_TARGET;
    double a = predict(s, x), b = a, fb = 0;
    bool bracket = false;
    x[s->j] = a;
    rc_opt_eval e;
    double best = evaluate(s, x, &e), best_xj = a, fa = slack(s->p, s->con, &e) - tau;
    for (int k = 0; k < 11 && isfinite(fa) && !(fabs(fa) < tau) && !s->capped; k++) {
        double t;
        if (bracket) t = b - fb * (b - a) / (fb - fa);
        else {
            double d = -fa / slope, lim = 0.1 * range;
            t = a + (d > lim ? lim : d < -lim ? -lim : d);
            t = t < q->lo ? q->lo : t > q->hi ? q->hi : t;
        }
        if (fabs(t - a) <= 1e-13 * range || (bracket && fabs(t - b) <= 1e-13 * range)) break;
        x[s->j] = t;
        double m = evaluate(s, x, &e), ft = slack(s->p, s->con, &e) - tau;
        if (m < best) { best = m; best_xj = t; }
        if (!isfinite(ft)) break;
        if (bracket) {
            if ((ft < 0) != (fb < 0)) { a = b; fa = fb; }
            else fa *= 0.5;
            b = t; fb = ft;
            continue;
        }
        double g = (ft - fa) / (t - a);
        if (isfinite(g) && g * slope > 0) slope = g;
        if ((ft < 0) != (fa < 0)) { bracket = true; b = t; fb = ft; }
        else { a = t; fa = ft; }
    }
    if (best < s->barrier) {                  /* continue from the last feasible projection */
        memcpy(s->last, x, sizeof s->last);
        s->last[s->j] = best_xj;
    }
    return best;
}

/* project, remembering the last few projections: the simplex re-evaluates some points. */
static double project_cached(search *s, const double *v, double *x)
{
    int m = s->n_free;
    for (int k = 0; k < s->n_cache; k++)
        if (!memcmp(s->cache[k].v, v, (size_t)m * sizeof *v)) return s->cache[k].merit;
    double merit = project(s, x);
    int slot = s->next_cache;
    s->next_cache = (s->next_cache + 1) % RC_OPT_CACHE;
    if (s->n_cache < RC_OPT_CACHE) s->n_cache++;
    memcpy(s->cache[slot].v, v, (size_t)m * sizeof *v);
    s->cache[slot].merit = merit;
    return merit;
}

/* The merit of the boundary search at v (every parameter but j, bounded coordinates). */
static double boundary_fn(const gsl_vector *v, void *params)
{
    search *s = params;
    double x[RC_OPT_MAX_PARAMS];
    for (int i = 0, k = 0; i < s->p->n_params; i++)
        x[i] = i == s->j || s->held[i] ? s->last[i] : to_x(&s->p->param[i], gsl_vector_get(v, (size_t)k++));
    double vv[RC_OPT_MAX_PARAMS];
    for (size_t k = 0; k < (size_t)s->n_free; k++) vv[k] = gsl_vector_get(v, k);
    double m = project_cached(s, vv, x);
    return s->error != RC_OK ? GSL_NAN : m;
}

/* The boundary search's base design: this search's best, held parameters at their bounds. */
static void boundary_base(search *s)
{
    memcpy(s->last, s->local.x, sizeof s->last);
    for (int i = 0; i < s->p->n_params; i++) {
        const rc_opt_param *q = &s->p->param[i];
        if (s->held[i]) s->last[i] = s->last[i] < 0.5 * (q->lo + q->hi) ? q->lo : q->hi;
    }
}

/* Nelder-Mead along the active constraint: the simplex in the other parameters (those within
 * 1e-3 of the range of a bound held at it), each design projected onto the boundary
 * (project), first steps 5 % of each range, restarted from the best design until a run finds
 * nothing better; with no parameter left, the one design projected. Its designs improve
 * s->local only if better. */
static rc_status boundary_search(search *s, bool *converged)
{
    *converged = true;
    s->stage = 1;
    if (!boundary_setup(s)) { s->stage = 0; return s->error; }
    s->n_cache = s->next_cache = 0;
    const size_t m = (size_t)s->n_free;
    if (m == 0) {
        double x[RC_OPT_MAX_PARAMS];
        boundary_base(s);
        memcpy(x, s->last, sizeof x);
        project(s, x);
        s->stage = 0;
        return s->error;
    }
    gsl_vector *v = gsl_vector_alloc(m), *step = gsl_vector_alloc(m);
    rc_status st = v && step ? RC_OK : RC_ERR_NOMEM;
    gsl_multimin_function f = { boundary_fn, m, s };
    for (int run = 0; st == RC_OK; run++) {
        double before = s->local.merit;
        boundary_base(s);
        for (int i = 0, k = 0; i < s->p->n_params; i++) {
            if (i == s->j || s->held[i]) continue;
            double ui = to_u(&s->p->param[i], s->last[i]);
            gsl_vector_set(v, (size_t)k, ui);
            gsl_vector_set(step, (size_t)k++, first_step(&s->p->param[i], 0.05, ui, run % 2));
        }
        st = simplex_run(s, &f, v, step, iterations_left(s), converged);
        if (st != RC_OK || !*converged || !improved(before, s->local.merit)) break;
    }
    s->stage = 0;
    gsl_vector_free(v);
    gsl_vector_free(step);
    return st;
}

/* ---- one local search ---- */

/* Max-norm distance of two designs in fractions of the ranges. */
static double distance(const rc_opt_problem *p, const double *a, const double *b)
{
    double d = 0;
    for (int i = 0; i < p->n_params; i++) d = fmax(d, fabs(a[i] - b[i]) / (p->param[i].hi - p->param[i].lo));
    return d;
}


/* Whether the local search has reached an earlier one's optimum: within 1 % of each range and
 * no better (by 1e-9 relative); it stops there. */
static bool joins(const search *s)
{
    for (int f = 0; f < s->n_found; f++)
        if (distance(s->p, s->found[f], s->local.x) < 0.01 && !improved(s->found_merit[f], s->local.merit)) return true;
    return false;
}

/* Nelder-Mead with restarts from s->local: each round a fresh simplex at the best design of
 * this search (at most RC_OPT_RUN_ITERATIONS x N iterations: a simplex crawling along a
 * constraint hands over to the boundary search), then the boundary search when a constraint
 * is active there; rounds until one finds no better design (*converged), or a limit. */
#define RC_OPT_RUN_ITERATIONS 100
static rc_status local_search(search *s, gsl_vector *u, gsl_vector *step, bool *converged)
{
    const rc_opt_problem *p = s->p;
    gsl_multimin_function f = { merit_fn, (size_t)p->n_params, s };
    s->iteration = 0;
    *converged = false;
    for (s->restart = 0;; s->restart++) {
        double before = s->local.merit;
        for (int i = 0; i < p->n_params; i++) {
            double ui = to_u(&p->param[i], s->local.x[i]);
            gsl_vector_set(u, (size_t)i, ui);
            gsl_vector_set(step, (size_t)i, first_step(&p->param[i], p->initial_step, ui, s->restart % 2));
        }
        int cap = RC_OPT_RUN_ITERATIONS * p->n_params, left = iterations_left(s);
        bool run_conv, bound_conv = true;
        rc_status st = simplex_run(s, &f, u, step, cap < left ? cap : left, &run_conv);
        if (st == RC_OK && run_conv && joins(s)) { *converged = true; return RC_OK; }
        if (st == RC_OK && !s->capped && iterations_left(s) > 0) st = boundary_search(s, &bound_conv);
        if (st != RC_OK) return st;
        (void)run_conv;
        (void)bound_conv;
        if (s->capped || iterations_left(s) <= 0) return RC_OK;     /* a limit: not converged */
        if (!improved(before, s->local.merit)) { *converged = true; return RC_OK; }
    }
}

/* ---- the scan: a space-filling set of designs, starts for more local searches ---- */

/* Points of the scan: a full grid of 17, 9, 5 points per parameter for 1, 2, 3 parameters;
 * 32 N points of the Halton sequence beyond. */
int rc_opt_scan_size(int n) { return n <= 0 ? 0 : n == 1 ? 17 : n == 2 ? 81 : n == 3 ? 125 : 32 * n; }

static double radical_inverse(int i, int base)
{
    double f = 1, r = 0;
    for (; i > 0; i /= base) { f /= base; r += f * (i % base); }
    return r;
}

/* Scan point k as fractions t of each range. */
static void scan_point(int n, int k, double *t)
{
    static const int primes[RC_OPT_MAX_PARAMS] = { 2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53 };
    if (n <= 3) {
        int m = n == 1 ? 17 : n == 2 ? 9 : 5;
        for (int i = 0; i < n; i++, k /= m) t[i] = (double)(k % m) / (m - 1);
    } else
        for (int i = 0; i < n; i++) t[i] = radical_inverse(k + 1, primes[i]);
}

/* The scan's neighbourhood: max-norm distance in fractions of the ranges (one grid spacing,
 * or the mean spacing of the Halton points). */
static double scan_radius(int n)
{
    return n <= 3 ? 1.0 / (n == 1 ? 16 : n == 2 ? 8 : 4) + 1e-9 : pow(rc_opt_scan_size(n), -1.0 / n);
}

typedef struct {
    rc_opt_eval *e;
    int n;
} scan_set;

static void scan(search *s, scan_set *sc)
{
    const rc_opt_problem *p = s->p;
    s->search_no = -1;
    s->iteration = 0;
    s->restart = 0;
    for (int k = 0; k < sc->n && !s->capped && s->error == RC_OK; k++) {
        double t[RC_OPT_MAX_PARAMS], x[RC_OPT_MAX_PARAMS];
        scan_point(p->n_params, k, t);
        for (int i = 0; i < p->n_params; i++) x[i] = p->param[i].lo + (p->param[i].hi - p->param[i].lo) * t[i];
        evaluate(s, x, &sc->e[k]);
    }
}

/* The next start: the best scan design that no better scan design is within the radius of
 * (a local minimum of the scan), nor the optimum of an earlier local search; -1 when none.
 * Infeasible designs only when the scan has no feasible one. */
static int next_start(const search *s, const scan_set *sc, const bool *used)
{
    const rc_opt_problem *p = s->p;
    double r = scan_radius(p->n_params);
    bool any_feasible = false;
    for (int k = 0; k < sc->n; k++) any_feasible |= sc->e[k].evaluation > 0 && sc->e[k].merit < s->barrier;
    int pick = -1;
    for (int k = 0; k < sc->n; k++) {
        const rc_opt_eval *e = &sc->e[k];
        if (used[k] || e->evaluation == 0 || (any_feasible && e->merit >= s->barrier)) continue;
        if (pick >= 0 && e->merit >= sc->e[pick].merit) continue;
        bool minimum = true;
        for (int m = 0; m < sc->n && minimum; m++)
            minimum = m == k || sc->e[m].evaluation == 0 || sc->e[m].merit >= e->merit ||
                      distance(p, sc->e[m].x, e->x) > r;
        for (int f = 0; f < s->n_found && minimum; f++) minimum = distance(p, s->found[f], e->x) > r;
        if (minimum) pick = k;
    }
    return pick;
}

/* One local search from the design e (already evaluated), its optimum noted in sc. */
static rc_status search_from(search *s, const rc_opt_eval *e, int no, gsl_vector *u, gsl_vector *step,
                             rc_opt_result *out)
{
    s->search_no = no;
    s->local = *e;
    bool converged;
    rc_status st = local_search(s, u, step, &converged);
    out->iterations += s->iteration;
    out->restarts += s->restart;
    out->searches++;
    out->converged &= converged;
    if (s->n_found <= RC_OPT_MAX_STARTS) {
        memcpy(s->found[s->n_found], s->local.x, sizeof s->found[0]);
        s->found_merit[s->n_found++] = s->local.merit;
    }
    return st;
}

rc_status rc_optimize(const rc_opt_context *c, const rc_opt_problem *p, const double *x0, rc_opt_result *out,
                      rc_opt_fn fn, void *user, rc_diag_list *diags)
{
    memset(out, 0, sizeof *out);
    search s = { .c = c, .p = p, .fn = fn, .user = user, .diags = diags, .barrier = 1e6 };
    const size_t n = (size_t)p->n_params;
    /* the start fixes the barrier's level */
    rc_status st = rc_opt_evaluate(c, p, x0, &out->start, diags);
    if (st != RC_OK) return st;
    if (out->start.status == RC_ERR_INPUT) { out->best = out->start; return RC_OK; } /* names it lacks */
    if (out->start.status == RC_OK) s.barrier = 1e6 * (1 + fabs(out->start.objective));
    out->start.merit = merit_of(&s, &out->start);
    s.best = out->start;
    rc_gsl_errors_off();
    int starts = p->starts < 0 ? 0 : p->starts > RC_OPT_MAX_STARTS ? RC_OPT_MAX_STARTS : p->starts;
    scan_set sc = { .n = starts ? rc_opt_scan_size(p->n_params) : 0 };
    sc.e = sc.n ? calloc((size_t)sc.n, sizeof *sc.e) : NULL;
    bool *used = sc.n ? calloc((size_t)sc.n, sizeof *used) : NULL;
    gsl_vector *u = gsl_vector_alloc(n), *step = gsl_vector_alloc(n);
    if (!u || !step || (sc.n && (!sc.e || !used))) st = RC_ERR_NOMEM;
    out->converged = true;
    if (st == RC_OK) st = search_from(&s, &out->start, 0, u, step, out);
    int before_scan = s.evaluations;
    if (st == RC_OK && sc.n && !s.capped) scan(&s, &sc);
    out->scanned = s.evaluations - before_scan;
    for (int k = 1; st == RC_OK && k <= starts && !s.capped; k++) {
        int pick = next_start(&s, &sc, used);
        if (pick < 0) break;
        used[pick] = true;
        st = search_from(&s, &sc.e[pick], k, u, step, out);
    }
    out->converged &= !s.capped && st == RC_OK;
    gsl_vector_free(u);
    gsl_vector_free(step);
    free(sc.e);
    free(used);
    out->evaluations = s.evaluations;
    out->best = s.best;
    return st;
}
