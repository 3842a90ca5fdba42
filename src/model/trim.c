/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Trim: steady straight running at constant speed, all accelerations zero.
 * Unknowns: heave, pitch, swingarm angle, fork travel, both spin rates and
 * the drive torque; GSL's scaled hybrid (Powell) solver. */
#include "ridecomfort/trim.h"

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multiroots.h>
#include <gsl/gsl_vector.h>

enum { U_Z, U_PITCH, U_SWINGARM, U_FORK, U_RSPIN, U_FSPIN, U_TORQUE, NU };

/* Unknowns or equations that are structurally absent (a wheel with zero slip
 * stiffness has no defined spin rate; without longitudinal forces the surge
 * equation is identically zero) are left out, so the solved system is square. */
typedef struct {
    const rc_model *m;
    double speed;
    double full[NU];        /* all unknowns; inactive ones keep their guess */
    int unknown[NU], nu;    /* active unknowns */
    int equation[RC_NQ], ne;/* active equations */
} trim_ctx;

static void unpack_full(const trim_ctx *c, const double *u, rc_state *s)
{
    memset(s, 0, sizeof *s);
    s->q[RC_Q_Z] = u[U_Z];
    s->q[RC_Q_PITCH] = u[U_PITCH];
    s->q[RC_Q_SWINGARM] = u[U_SWINGARM];
    s->q[RC_Q_FORK] = u[U_FORK];
    s->qd[RC_Q_X] = c->speed;
    s->qd[RC_Q_REAR_SPIN] = u[U_RSPIN];
    s->qd[RC_Q_FRONT_SPIN] = u[U_FSPIN];
    s->drive_torque = u[U_TORQUE];
}

static void unpack(const trim_ctx *c, const gsl_vector *x, rc_state *s)
{
    double u[NU];
    memcpy(u, c->full, sizeof u);
    for (int i = 0; i < c->nu; i++) u[c->unknown[i]] = gsl_vector_get(x, (size_t)i);
    unpack_full(c, u, s);
}

static int residual(const gsl_vector *x, void *params, gsl_vector *f)
{
    const trim_ctx *c = params;
    rc_state s;
    unpack(c, x, &s);
    double r[RC_NQ];
    rc_model_residual(c->m, &s, NULL, r);
    for (int i = 0; i < c->ne; i++) {
        double ri = r[c->equation[i]];
        if (!isfinite(ri)) return GSL_EBADFUNC;
        gsl_vector_set(f, (size_t)i, ri);
    }
    return GSL_SUCCESS;
}

/* Mark unknowns no equation depends on and equations no unknown enters
 * (exact zeros of a central-difference Jacobian at the guess). */
static void find_structure(trim_ctx *c)
{
    double J[RC_NQ][NU];
    for (int j = 0; j < NU; j++) {
        double u[NU], rp[RC_NQ], rm[RC_NQ];
        double h = 1e-6 * fmax(1.0, fabs(c->full[j]));
        rc_state s;
        memcpy(u, c->full, sizeof u);
        u[j] += h;
        unpack_full(c, u, &s);
        rc_model_residual(c->m, &s, NULL, rp);
        u[j] -= 2 * h;
        unpack_full(c, u, &s);
        rc_model_residual(c->m, &s, NULL, rm);
        for (int i = 0; i < RC_NQ; i++) J[i][j] = rp[i] - rm[i];
    }
    c->nu = c->ne = 0;
    for (int j = 0; j < NU; j++) {
        int any = 0;
        for (int i = 0; i < RC_NQ; i++) any |= J[i][j] != 0;
        if (any) c->unknown[c->nu++] = j;
    }
    for (int i = 0; i < RC_NQ; i++) {
        int any = 0;
        for (int j = 0; j < NU; j++) any |= J[i][j] != 0;
        if (any) c->equation[c->ne++] = i;
    }
}

static double max_abs(const gsl_vector *f)
{
    double mx = 0;
    for (size_t i = 0; i < f->size; i++) mx = fmax(mx, fabs(gsl_vector_get(f, i)));
    return mx;
}

/* One solve from the initial guess in c->full. */
static int solve_from(trim_ctx *c, double tol, int *iters)
{
    find_structure(c);
    if (c->nu != c->ne || c->nu == 0) return GSL_EINVAL;
    const size_t n = (size_t)c->nu;
    gsl_vector *u = gsl_vector_calloc(n);
    gsl_multiroot_function fn = { residual, n, c };
    gsl_multiroot_fsolver *s = gsl_multiroot_fsolver_alloc(gsl_multiroot_fsolver_hybrids, n);
    if (!u || !s) { gsl_vector_free(u); gsl_multiroot_fsolver_free(s); return GSL_ENOMEM; }
    for (int i = 0; i < c->nu; i++) gsl_vector_set(u, (size_t)i, c->full[c->unknown[i]]);
    int status = gsl_multiroot_fsolver_set(s, &fn, u);
    int it = 0;
    while (status == GSL_SUCCESS && it < 500) {
        it++;
        status = gsl_multiroot_fsolver_iterate(s);
        if (status != GSL_SUCCESS) break;
        if (max_abs(s->f) < tol) break;
    }
    int ok = status == GSL_SUCCESS && max_abs(s->f) < tol;
    if (ok)
        for (int i = 0; i < c->nu; i++) c->full[c->unknown[i]] = gsl_vector_get(s->x, (size_t)i);
    *iters = it;
    gsl_multiroot_fsolver_free(s);
    gsl_vector_free(u);
    return ok ? GSL_SUCCESS : GSL_EMAXITER;
}

static void sunk_guess(trim_ctx *c, double sink)
{
    const rc_vehicle *v = rc_model_vehicle(c->m);
    memset(c->full, 0, sizeof c->full);
    c->full[U_Z] = -sink;
    c->full[U_RSPIN] = c->speed / v->rear_wheel.radius;
    c->full[U_FSPIN] = c->speed / v->front_wheel.radius;
}

rc_status rc_trim_solve(const rc_model *m, double speed, rc_trim *out)
{
    return rc_trim_solve_from(m, speed, NULL, out);
}

/* Why no trim was found: structurally singular, or what the statics say, or
 * no convergence. */
static void no_trim_failure(const rc_model *m, double speed, const trim_ctx *c, int square, rc_trim *out)
{
    out->failure = (rc_trim_failure){ square ? RC_TRIM_NO_CONVERGENCE : RC_TRIM_SINGULAR, -1, 0, 0, 0 };
    if (!square) {
        snprintf(out->message, sizeof out->message,
                 "the trim equations are structurally singular at %g m/s (%d unknowns for %d equations)",
                 speed, c->nu, c->ne);
        return;
    }
    /* what the statics say, when they say something */
    rc_trim_static_check(m, speed, &out->failure, out->message, sizeof out->message);
    if (out->failure.check == RC_TRIM_FOUND_NOTHING) {
        out->failure = (rc_trim_failure){ RC_TRIM_NO_CONVERGENCE, -1, 0, 0, 0 };
        snprintf(out->message, sizeof out->message,
                 "the trim solver did not converge at %g m/s (a wheel may lift off or a suspension "
                 "reach its stop at this speed)", speed);
    }
}

/* A solved trim that is not a running vehicle: a tyre off the road or a
 * suspension on a stop (RC_ERR_NO_TRIM with the failure), else RC_OK. */
static rc_status check_contacts(const rc_vehicle *v, double speed, rc_trim *out)
{
    static const char *const end[2] = { "front", "rear" };
    const rc_suspension *susp[2] = { &v->front, &v->rear };
    for (int i = 0; i < 2; i++) {
        if (!(out->forces.tyre_load[i] > 0)) {
            snprintf(out->message, sizeof out->message,
                     "the %s tyre lifts off the road at %g m/s", end[i], speed);
            out->failure = (rc_trim_failure){ RC_TRIM_TYRE_OFF, i, out->forces.tyre_load[i], 0, 0 };
            return RC_ERR_NO_TRIM;
        }
        if (out->forces.travel[i] < 0 || out->forces.travel[i] > susp[i]->stroke) {
            bool top = out->forces.travel[i] < 0;
            snprintf(out->message, sizeof out->message,
                     "the %s suspension rests on its %s stop at %g m/s (travel %.4g m, stroke %.4g m)",
                     end[i], top ? "top-out" : "bump", speed,
                     out->forces.travel[i], susp[i]->stroke);
            out->failure = (rc_trim_failure){ top ? RC_TRIM_ON_TOP_OUT : RC_TRIM_ON_BUMP_STOP, i,
                                              out->forces.travel[i], top ? 0 : susp[i]->stroke, 0 };
            return RC_ERR_NO_TRIM;
        }
    }
    return RC_OK;
}

rc_status rc_trim_solve_from(const rc_model *m, double speed, const rc_state *guess, rc_trim *out)
{
    memset(out, 0, sizeof *out);
    out->speed = speed;
    if (!(speed > 0) || !isfinite(speed)) {
        snprintf(out->message, sizeof out->message, "speed must be positive, got %g m/s", speed);
        out->failure = (rc_trim_failure){ RC_TRIM_BAD_SPEED, -1, speed, 0, 0 };
        return RC_ERR_NO_TRIM;
    }
    const rc_vehicle *v = rc_model_vehicle(m);
    double weight = rc_model_total_mass(m) * 9.80665;
    double tol = 1e-9 * weight; /* N (and N m for the moment equations) */
    trim_ctx c = { .m = m, .speed = speed };
    gsl_error_handler_t *old = gsl_set_error_handler_off();
    /* initial sink: the static tyre deflection, then deeper guesses */
    double kt = v->front_tyre.radial_stiffness + v->rear_tyre.radial_stiffness;
    double sinks[] = { weight / kt, 0.02, 0.05, 0.1, 0.0 };
    int found = 0, iters = 0, status = GSL_SUCCESS, square = 0;
    if (guess) {
        c.full[U_Z] = guess->q[RC_Q_Z];
        c.full[U_PITCH] = guess->q[RC_Q_PITCH];
        c.full[U_SWINGARM] = guess->q[RC_Q_SWINGARM];
        c.full[U_FORK] = guess->q[RC_Q_FORK];
        /* spin rates scale with speed */
        double r = guess->qd[RC_Q_X] > 0 ? speed / guess->qd[RC_Q_X] : 1;
        c.full[U_RSPIN] = guess->qd[RC_Q_REAR_SPIN] * r;
        c.full[U_FSPIN] = guess->qd[RC_Q_FRONT_SPIN] * r;
        c.full[U_TORQUE] = guess->drive_torque;
        status = solve_from(&c, tol, &iters);
        found = status == GSL_SUCCESS;
        square |= status != GSL_EINVAL;
    }
    for (size_t i = 0; i < sizeof sinks / sizeof *sinks && !found && status != GSL_ENOMEM; i++) {
        sunk_guess(&c, sinks[i]);
        status = solve_from(&c, tol, &iters);
        found = status == GSL_SUCCESS;
        square |= status != GSL_EINVAL;
    }
    gsl_set_error_handler(old);
    if (status == GSL_ENOMEM) return RC_ERR_NOMEM;
    if (!found) {
        no_trim_failure(m, speed, &c, square, out);
        return RC_ERR_NO_TRIM;
    }
    unpack_full(&c, c.full, &out->state);
    out->iterations = iters;
    double r[RC_NQ];
    rc_model_residual(m, &out->state, NULL, r);
    for (int i = 0; i < RC_NQ; i++) out->residual = fmax(out->residual, fabs(r[i]));
    rc_model_forces(m, &out->state, &out->forces);
    double pf[2], pr[2];
    rc_vec2 fa = rc_vehicle_front_axle(v), ra = { 0, v->rear_wheel.radius };
    rc_model_point(m, RC_BODY_FRONT_WHEEL, fa, out->state.q, pf, NULL);
    rc_model_point(m, RC_BODY_REAR_WHEEL, ra, out->state.q, pr, NULL);
    out->wheelbase = pf[0] - pr[0];
    return check_contacts(v, speed, out);
}
