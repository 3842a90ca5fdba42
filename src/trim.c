/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Trim: steady straight running at constant speed, all accelerations zero.
 * Unknowns: heave, pitch, swingarm angle, fork travel, both spin rates and
 * the drive torque; GSL's scaled hybrid (Powell) solver. */
#include "ridecomfort/trim.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multiroots.h>
#include <gsl/gsl_vector.h>

enum { U_Z, U_PITCH, U_SWINGARM, U_FORK, U_RSPIN, U_FSPIN, U_TORQUE, NU };

typedef struct {
    const rc_model *m;
    double speed;
} trim_ctx;

static void unpack(const trim_ctx *c, const gsl_vector *u, rc_state *s)
{
    memset(s, 0, sizeof *s);
    s->q[RC_Q_Z] = gsl_vector_get(u, U_Z);
    s->q[RC_Q_PITCH] = gsl_vector_get(u, U_PITCH);
    s->q[RC_Q_SWINGARM] = gsl_vector_get(u, U_SWINGARM);
    s->q[RC_Q_FORK] = gsl_vector_get(u, U_FORK);
    s->qd[RC_Q_X] = c->speed;
    s->qd[RC_Q_REAR_SPIN] = gsl_vector_get(u, U_RSPIN);
    s->qd[RC_Q_FRONT_SPIN] = gsl_vector_get(u, U_FSPIN);
    s->drive_torque = gsl_vector_get(u, U_TORQUE);
}

static int residual(const gsl_vector *u, void *params, gsl_vector *f)
{
    const trim_ctx *c = params;
    rc_state s;
    unpack(c, u, &s);
    double r[RC_NQ];
    rc_model_residual(c->m, &s, NULL, r);
    for (int i = 0; i < RC_NQ; i++) {
        if (!isfinite(r[i])) return GSL_EBADFUNC;
        gsl_vector_set(f, (size_t)i, r[i]);
    }
    return GSL_SUCCESS;
}

static double max_abs(const gsl_vector *f)
{
    double mx = 0;
    for (size_t i = 0; i < f->size; i++) mx = fmax(mx, fabs(gsl_vector_get(f, i)));
    return mx;
}

/* One solve from an initial guess in which the vehicle has sunk by `sink`. */
static int solve_from(trim_ctx *c, double sink, double tol, gsl_vector *best, int *iters)
{
    const rc_vehicle *v = rc_model_vehicle(c->m);
    gsl_vector *u = gsl_vector_calloc(NU);
    gsl_multiroot_function fn = { residual, NU, c };
    gsl_multiroot_fsolver *s = gsl_multiroot_fsolver_alloc(gsl_multiroot_fsolver_hybrids, NU);
    if (!u || !s) { gsl_vector_free(u); gsl_multiroot_fsolver_free(s); return GSL_ENOMEM; }
    gsl_vector_set(u, U_Z, -sink);
    gsl_vector_set(u, U_RSPIN, c->speed / v->rear_wheel.radius);
    gsl_vector_set(u, U_FSPIN, c->speed / v->front_wheel.radius);
    int status = gsl_multiroot_fsolver_set(s, &fn, u);
    int it = 0;
    while (status == GSL_SUCCESS && it < 500) {
        it++;
        status = gsl_multiroot_fsolver_iterate(s);
        if (status != GSL_SUCCESS) break;
        if (max_abs(s->f) < tol) break;
    }
    int ok = status == GSL_SUCCESS && max_abs(s->f) < tol;
    if (ok) gsl_vector_memcpy(best, s->x);
    *iters = it;
    gsl_multiroot_fsolver_free(s);
    gsl_vector_free(u);
    return ok ? GSL_SUCCESS : GSL_EMAXITER;
}

rc_status rc_trim_solve(const rc_model *m, double speed, rc_trim *out)
{
    memset(out, 0, sizeof *out);
    out->speed = speed;
    if (!(speed > 0) || !isfinite(speed)) {
        snprintf(out->message, sizeof out->message, "speed must be positive, got %g m/s", speed);
        return RC_ERR_NO_TRIM;
    }
    const rc_vehicle *v = rc_model_vehicle(m);
    double weight = rc_model_total_mass(m) * 9.80665;
    double tol = 1e-9 * weight; /* N (and N m for the moment equations) */
    trim_ctx c = { m, speed };
    gsl_error_handler_t *old = gsl_set_error_handler_off();
    gsl_vector *u = gsl_vector_alloc(NU);
    if (!u) { gsl_set_error_handler(old); return RC_ERR_NOMEM; }
    /* initial sink: the static tyre deflection, then deeper guesses */
    double kt = v->front_tyre.radial_stiffness + v->rear_tyre.radial_stiffness;
    double sinks[] = { weight / kt, 0.02, 0.05, 0.1, 0.0 };
    int found = 0, iters = 0;
    for (size_t i = 0; i < sizeof sinks / sizeof *sinks && !found; i++)
        found = solve_from(&c, sinks[i], tol, u, &iters) == GSL_SUCCESS;
    gsl_set_error_handler(old);
    if (!found) {
        gsl_vector_free(u);
        snprintf(out->message, sizeof out->message,
                 "the trim solver did not converge at %g m/s", speed);
        return RC_ERR_NO_TRIM;
    }
    unpack(&c, u, &out->state);
    gsl_vector_free(u);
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

    static const char *const end[2] = { "front", "rear" };
    const rc_suspension *susp[2] = { &v->front, &v->rear };
    for (int i = 0; i < 2; i++) {
        if (!(out->forces.tyre_load[i] > 0)) {
            snprintf(out->message, sizeof out->message,
                     "the %s tyre lifts off the road at %g m/s", end[i], speed);
            return RC_ERR_NO_TRIM;
        }
        if (out->forces.travel[i] < 0 || out->forces.travel[i] > susp[i]->stroke) {
            snprintf(out->message, sizeof out->message,
                     "the %s suspension rests on its %s stop at %g m/s (travel %.4g m, stroke %.4g m)",
                     end[i], out->forces.travel[i] < 0 ? "top-out" : "bump", speed,
                     out->forces.travel[i], susp[i]->stroke);
            return RC_ERR_NO_TRIM;
        }
    }
    return RC_OK;
}
