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


rc_opt_problem rc_opt_defaults(void)
{
    rc_opt_problem p;
    memset(&p, 0, sizeof p);
    p.objective_mission = -1;
    p.tolerance = 1e-5;
    p.max_iterations = 400;
    p.max_evaluations = 2000;
    p.initial_step = 0.25;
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
    return RC_OK;
}

/* ---- the search ---- */

typedef struct {
    const rc_opt_context *c;
    const rc_opt_problem *p;
    rc_opt_fn fn;
    void *user;
    rc_diag_list *diags;
    double barrier;
    int evaluations, iteration;
    double size;
    int restart;               /* restarts before this simplex run */
    bool capped;               /* the evaluation limit was reached */
    rc_status error;           /* an input error stops the search */
    rc_opt_eval best;
    bool have_best;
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

static double merit_fn(const gsl_vector *u, void *params)
{
    search *s = params;
    if (s->error != RC_OK) return GSL_NAN;
    /* beyond the evaluation limit nothing is evaluated; the run stops after this iteration */
    if (s->evaluations >= s->p->max_evaluations) { s->capped = true; return 100 * s->barrier; }
    double x[RC_OPT_MAX_PARAMS];
    for (int i = 0; i < s->p->n_params; i++) x[i] = to_x(&s->p->param[i], gsl_vector_get(u, (size_t)i));
    rc_opt_eval e;
    rc_status st = rc_opt_evaluate(s->c, s->p, x, &e, s->diags);
    if (st != RC_OK) { s->error = st; return GSL_NAN; }
    e.merit = merit_of(s, &e);
    e.evaluation = ++s->evaluations;
    e.iteration = s->iteration;
    e.restart = s->restart;
    e.size = s->size;
    if (!s->have_best || e.merit < s->best.merit) { s->best = e; s->have_best = true; }
    if (s->fn) s->fn(s->user, &e);
    return e.merit;
}

/* ---- one simplex run ---- */

/* The first step of a simplex from u, parameter i: a change of x by the problem's fraction of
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

/* One Nelder-Mead run from the design x (nmsimplex2, a fresh simplex); ends when its size is
 * below the tolerance (*converged), at the iteration or evaluation limit, or on an error. */
static rc_status simplex_run(search *s, gsl_multimin_fminimizer *mm, gsl_vector *u, gsl_vector *step,
                             const double *x, rc_opt_result *out, bool *converged)
{
    const rc_opt_problem *p = s->p;
    *converged = false;
    for (int i = 0; i < p->n_params; i++) {
        double ui = to_u(&p->param[i], x[i]);
        gsl_vector_set(u, (size_t)i, ui);
        gsl_vector_set(step, (size_t)i, first_step(&p->param[i], p->initial_step, ui, s->restart % 2));
    }
    gsl_multimin_function f = { merit_fn, (size_t)p->n_params, s };
    s->size = 0;
    int gs = gsl_multimin_fminimizer_set(mm, &f, u, step);
    if (s->error != RC_OK) return s->error;
    if (gs != GSL_SUCCESS) return RC_ERR_NOMEM;
    while (out->iterations < p->max_iterations && !s->capped) {
        s->iteration = ++out->iterations;
        gs = gsl_multimin_fminimizer_iterate(mm);
        if (s->error != RC_OK) return s->error;
        s->size = gsl_multimin_fminimizer_size(mm);
        if (gs != GSL_SUCCESS || s->capped) break;
        if (gsl_multimin_test_size(s->size, p->tolerance) == GSL_SUCCESS) { *converged = true; break; }
    }
    return RC_OK;
}

/* Whether a restart found a better design than the best before it (by more than rounding). */
static bool improved(double before, double after) { return after < before - 1e-12 * fabs(before); }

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
    s.have_best = true;
    gsl_set_error_handler_off();
    gsl_vector *u = gsl_vector_alloc(n), *step = gsl_vector_alloc(n);
    gsl_multimin_fminimizer *mm = gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, n);
    if (!u || !step || !mm) st = RC_ERR_NOMEM;
    /* restarts: a fresh simplex from the best design until a run finds nothing better */
    for (int run = 0; st == RC_OK; run++) {
        double before = s.best.merit, x[RC_OPT_MAX_PARAMS];
        memcpy(x, s.best.x, sizeof x);
        s.restart = run;
        bool converged;
        st = simplex_run(&s, mm, u, step, x, out, &converged);
        out->restarts = run;
        if (st != RC_OK || !converged) break;               /* a limit: not converged */
        if (!improved(before, s.best.merit)) { out->converged = true; break; }
    }
    gsl_multimin_fminimizer_free(mm);
    gsl_vector_free(u);
    gsl_vector_free(step);
    out->evaluations = s.evaluations;
    out->best = s.best;
    return st;
}
