/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Time-domain simulation of the non-linear model.
 *
 * Stepper: GSL odeiv2's explicit embedded Runge-Kutta-Fehlberg 4(5) (rkf45)
 * with step control on every state (rtol 1e-6, atol 1e-9). Why explicit: the
 * fastest dynamics of the model are the tyres and stops (wheel hop about
 * 14 Hz, 2π·f ≈ 90 rad/s; a tyre on its 1e6 N/m bump stop about 300 rad/s;
 * smoothed friction c = F/v_s on the unsprung mass some 1e3 1/s), so the
 * explicit stability limit (about 3/|λ| ≈ 1 ms and more) is not below the
 * step the accuracy needs anyway to follow the road content that reaches
 * 175 Hz at 35 m/s (0.2 m shortest wavelength). An implicit method
 * (msbdf, rk4imp, bsimp) would need the 17×17 Jacobian by finite differences
 * (18 extra residual evaluations per Jacobian) for no larger step. Measured
 * on the reference scooter, 20 s of the mean-speed mission on the very good
 * road: rkf45 at rtol 1e-5 / atol 1e-6 took 41519 steps (249115 evaluations),
 * rkck 46166 steps (276997), rk8pd at 1e-6 / 1e-8 195236 steps (2538069);
 * rkf45 at 1e-6 / 1e-9 changed the saddle PSDs by less than 1e-3 relative
 * at 3.5 times the cost, so 1e-5 / 1e-6 is the default.
 *
 * Events: the only non-smooth points are tyre lift-off/touchdown and the
 * stops engaging. The spring and stop forces are continuous in the travel
 * (only their slope jumps), and in the simulation the tyre's damping force is
 * ramped in over the first 0.5 mm of deflection (model.c), so every force is
 * continuous in the state: an embedded pair then only shortens a few steps
 * around each event instead of stalling on a force jump.
 *
 * State: q (7), q' (7), the integral of the speed error, the low-passed
 * speed and the low-passed reference (3). The speed controller sets the drive
 * torque
 *     T = r [ m_eff (a_ref + kp e + ki ∫e) + F_drag(v_ref) + F_roll ]
 * with e = LP(v_ref) - LP(v), both speeds through the same first-order
 * low-pass (time constant 1 s: without it the controller answers the ride
 * motion's own surge at 2-5 Hz through the drive torque and its reaction,
 * and the saddle's x PSD there came out 4-10 times the linear model's, whose
 * torque is constant). The planned acceleration a_ref is fed forward; the
 * error compares like with like, so while the vehicle follows the plan e is
 * zero. (Comparing the raw reference with the low-passed speed, as an earlier
 * version did, read the filter's lag of a_ref * 1 s as a speed deficit and
 * drove the vehicle ahead of the plan: 5.4 % of a 20 s mean-speed run was
 * above vmax.) kp = 1 1/s, ki = 0.1 1/s^2, r the rear wheel radius, m_eff the total mass plus the
 * wheels' spin inertias over r², F_drag and F_roll feed-forward estimates
 * from the vehicle's aerodynamics and rolling resistance; the integral takes
 * up the rest. The surge and load transfer come from the torque through the
 * model (drive reaction on the frame or the swingarm), not from a formula. */
#include "ridecomfort/simulate.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "gsl_errors.h"

#define G_ACCEL 9.80665
#define NY (2 * RC_NQ + 3)
#define Y_INT (2 * RC_NQ)      /* integral of the speed error, m */
#define Y_VF (2 * RC_NQ + 1)   /* low-passed forward speed, m/s */
#define Y_VRF (2 * RC_NQ + 2)  /* low-passed reference speed, m/s */

rc_sim_options rc_sim_defaults(void)
{
    rc_sim_options o;
    memset(&o, 0, sizeof o);
    o.duration = 60;
    o.sample_rate = 400;
    o.rtol = 1e-5;
    o.atol = 1e-6;
    o.speed_gain = 1;
    o.speed_igain = 0.1;
    o.speed_filter = 1;
    return o;
}

typedef struct {
    const rc_model *m;
    const rc_sim_options *o;
    double radius, m_eff, f_roll;
    long evaluations;
    rc_status fail;
} sim_ctx;

/* Drive torque of the speed controller at time t and state y. */
static double drive_torque(const sim_ctx *c, double t, const double *y, double *vref_out)
{
    const rc_vehicle *v = rc_model_vehicle(c->m);
    double vr, ar;
    c->o->speed(c->o->speed_ctx, t, &vr, &ar);
    double e = y[Y_VRF] - y[Y_VF];
    double drag = 0.5 * v->aero.air_density * v->aero.drag_area * vr * vr;
    if (vref_out) *vref_out = vr;
    return c->radius * (c->m_eff * (ar + c->o->speed_gain * e + c->o->speed_igain * y[Y_INT])
                        + drag + c->f_roll);
}

/* Full state (road under both contacts included) at time t. */
static void make_state(const sim_ctx *c, double t, const double *y, rc_state *s)
{
    memset(s, 0, sizeof *s);
    memcpy(s->q, y, sizeof s->q);
    memcpy(s->qd, y + RC_NQ, sizeof s->qd);
    s->nonlinear = !c->o->linear_elements;
    s->drive_torque = drive_torque(c, t, y, NULL);
    if (!c->o->road) return;
    double x[2], vx[2];
    rc_model_contact_x(c->m, s->q, s->qd, x, vx);
    for (int w = 0; w < 2; w++) {
        double slope;
        c->o->road(c->o->road_ctx, c->o->road_start + x[w], &s->road[w], &slope);
        s->road_rate[w] = slope * vx[w];
    }
}

static int rhs(double t, const double *y, double *dy, void *params)
{
    sim_ctx *c = params;
    rc_state s;
    make_state(c, t, y, &s);
    c->evaluations++;
    memcpy(dy, y + RC_NQ, RC_NQ * sizeof *dy);
    rc_status st = rc_model_accel(c->m, &s, dy + RC_NQ);
    double vr, ar;
    c->o->speed(c->o->speed_ctx, t, &vr, &ar);
    dy[Y_INT] = y[Y_VRF] - y[Y_VF];
    dy[Y_VF] = (y[RC_NQ + RC_Q_X] - y[Y_VF]) / c->o->speed_filter;
    dy[Y_VRF] = (vr - y[Y_VRF]) / c->o->speed_filter;
    for (int i = 0; i < NY; i++)
        if (!isfinite(dy[i])) st = RC_ERR_INTEGRATION;
    if (st != RC_OK) { c->fail = st; return GSL_EBADFUNC; }
    return GSL_SUCCESS;
}

void rc_sim_result_destroy(rc_sim_result *r)
{
    if (!r) return;
    free(r->acc); free(r->speed); free(r->speed_ref); free(r->distance); free(r->pitch_rate);
    free(r->tyre_load); free(r->tyre_deflection); free(r->travel); free(r->travel_rate);
    free(r->road); free(r->drive_torque); free(r->q); free(r->qd);
    free(r);
}

static rc_sim_result *result_alloc(const rc_model *m, int n, double fs)
{
    rc_sim_result *r = calloc(1, sizeof *r);
    if (!r) return NULL;
    const rc_vehicle *v = rc_model_vehicle(m);
    r->n = n;
    r->sample_rate = fs;
    for (int p = 0; p < v->n_points; p++)
        for (int a = 0; a < 2; a++)
            snprintf(r->out_name[r->n_out++], sizeof r->out_name[0], "%s_%c", v->points[p].name, a ? 'z' : 'x');
    size_t un = (size_t)n;
    r->acc = calloc(un * (size_t)r->n_out, sizeof(double));
    r->speed = calloc(un, sizeof(double));
    r->speed_ref = calloc(un, sizeof(double));
    r->distance = calloc(un, sizeof(double));
    r->pitch_rate = calloc(un, sizeof(double));
    r->tyre_load = calloc(2 * un, sizeof(double));
    r->tyre_deflection = calloc(2 * un, sizeof(double));
    r->travel = calloc(2 * un, sizeof(double));
    r->travel_rate = calloc(2 * un, sizeof(double));
    r->road = calloc(2 * un, sizeof(double));
    r->drive_torque = calloc(un, sizeof(double));
    r->q = calloc(un * RC_NQ, sizeof(double));
    r->qd = calloc(un * RC_NQ, sizeof(double));
    if (!r->acc || !r->speed || !r->speed_ref || !r->distance || !r->pitch_rate || !r->tyre_load
        || !r->tyre_deflection || !r->travel || !r->travel_rate || !r->road || !r->drive_torque
        || !r->q || !r->qd) {
        rc_sim_result_destroy(r);
        return NULL;
    }
    return r;
}

/* Travel (bump positive) of both suspensions at q by the model's own
 * element forces; the rates by a central difference along q'. */
static void travels(const rc_model *m, const rc_state *s, double travel[2], double rate[2])
{
    rc_forces f;
    rc_model_forces(m, s, &f);
    travel[0] = f.travel[0];
    travel[1] = f.travel[1];
    const double h = 1e-6; /* s */
    rc_state sp = *s, sm = *s;
    for (int i = 0; i < RC_NQ; i++) {
        sp.q[i] += h * s->qd[i];
        sm.q[i] -= h * s->qd[i];
    }
    rc_forces fp, fm;
    rc_model_forces(m, &sp, &fp);
    rc_model_forces(m, &sm, &fm);
    for (int w = 0; w < 2; w++) rate[w] = (fp.travel[w] - fm.travel[w]) / (2 * h);
}

/* Record sample i from the state y at time t. */
static rc_status record(const sim_ctx *c, rc_sim_result *r, int i, double t, const double *y)
{
    const rc_vehicle *v = rc_model_vehicle(c->m);
    rc_state s;
    make_state(c, t, y, &s);
    double qdd[RC_NQ];
    rc_status st = rc_model_accel(c->m, &s, qdd);
    if (st != RC_OK) return st;
    int n = r->n;
    for (int p = 0; p < v->n_points; p++) {
        double a[2];
        rc_model_point_accel(c->m, v->points[p].body, v->points[p].position, s.q, s.qd, qdd, a);
        r->acc[(2 * p) * n + i] = a[0];
        r->acc[(2 * p + 1) * n + i] = a[1];
    }
    rc_forces f;
    rc_model_forces(c->m, &s, &f);
    double tr[2], trr[2];
    travels(c->m, &s, tr, trr);
    drive_torque(c, t, y, &r->speed_ref[i]);
    r->speed[i] = s.qd[RC_Q_X];
    r->distance[i] = s.q[RC_Q_X];
    r->pitch_rate[i] = s.qd[RC_Q_PITCH];
    r->drive_torque[i] = s.drive_torque;
    for (int w = 0; w < 2; w++) {
        r->tyre_load[w * n + i] = f.tyre_load[w];
        r->tyre_deflection[w * n + i] = f.tyre_deflection[w];
        r->travel[w * n + i] = tr[w];
        r->travel_rate[w * n + i] = trr[w];
        r->road[w * n + i] = s.road[w];
    }
    memcpy(&r->q[(size_t)i * RC_NQ], s.q, sizeof s.q);
    memcpy(&r->qd[(size_t)i * RC_NQ], s.qd, sizeof s.qd);
    return RC_OK;
}

/* Initial state: the given one, or the trim at the reference speed of t = 0;
 * the integral state makes the controller's torque equal the trim torque. */
static rc_status initial_state(sim_ctx *c, double *y, char *why, size_t nw)
{
    double vr, ar;
    c->o->speed(c->o->speed_ctx, 0, &vr, &ar);
    rc_state s0;
    if (c->o->initial) {
        s0 = *c->o->initial;
    } else {
        rc_trim t;
        rc_status st = rc_trim_solve(c->m, vr, &t);
        if (st != RC_OK) {
            snprintf(why, nw, "at the initial speed %.4g m/s: %s", vr, t.message);
            return st;
        }
        s0 = t.state;
    }
    memcpy(y, s0.q, sizeof s0.q);
    memcpy(y + RC_NQ, s0.qd, sizeof s0.qd);
    y[Y_INT] = 0;
    y[Y_VF] = s0.qd[RC_Q_X];
    y[Y_VRF] = vr;
    double t0 = drive_torque(c, 0, y, NULL);
    if (c->o->speed_igain > 0)
        y[Y_INT] = (s0.drive_torque - t0) / (c->radius * c->m_eff * c->o->speed_igain);
    return RC_OK;
}

static void setup_ctx(sim_ctx *c, const rc_model *m, const rc_sim_options *o)
{
    const rc_vehicle *v = rc_model_vehicle(m);
    memset(c, 0, sizeof *c);
    c->m = m;
    c->o = o;
    c->radius = v->rear_wheel.radius;
    double r2 = c->radius * c->radius;
    c->m_eff = rc_model_total_mass(m) + (v->rear_wheel.spin_inertia + v->front_wheel.spin_inertia) / r2;
    c->f_roll = 0.5 * (v->front_tyre.rolling_resistance + v->rear_tyre.rolling_resistance)
              * rc_model_total_mass(m) * G_ACCEL;
}

static rc_status integrate(sim_ctx *c, rc_sim_result *r, double *y, char *why, size_t nw)
{
    gsl_odeiv2_system sys = { rhs, NULL, NY, c };
    const gsl_odeiv2_step_type *T = gsl_odeiv2_step_rkf45;

    double dt = 1.0 / r->sample_rate;
    gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(&sys, T, 0.25 * dt, c->o->atol, c->o->rtol);
    if (!d) return RC_ERR_NOMEM;
    gsl_odeiv2_driver_set_nmax(d, 100000);
    double t = 0;
    rc_status st = record(c, r, 0, t, y);
    for (int i = 1; i < r->n && st == RC_OK; i++) {
        int g = gsl_odeiv2_driver_apply(d, &t, i * dt, y);
        if (g != GSL_SUCCESS) {
            st = c->fail != RC_OK ? c->fail : RC_ERR_INTEGRATION;
            snprintf(why, nw, "at t = %.4f s: %s", t, g == GSL_EMAXITER ? "too many steps" : gsl_strerror(g));
            break;
        }
        st = record(c, r, i, t, y);
    }
    r->steps = (long)d->e->count;
    r->failed_steps = (long)d->e->failed_steps;
    gsl_odeiv2_driver_free(d);
    return st;
}

rc_status rc_simulate(const rc_model *m, const rc_sim_options *opt, rc_sim_result **out,
                      char *why, size_t nw)
{
    *out = NULL;
    if (nw) why[0] = 0;
    if (!opt->speed || !(opt->duration > 0) || !(opt->sample_rate >= 200) || !(opt->rtol > 0)) {
        snprintf(why, nw, "options: a speed function, duration > 0 and a sample rate of at least 200 Hz");
        return RC_ERR_INPUT;
    }
    sim_ctx c;
    setup_ctx(&c, m, opt);
    double y[NY];
    rc_status st = initial_state(&c, y, why, nw);
    if (st != RC_OK) return st;
    int n = (int)floor(opt->duration * opt->sample_rate + 0.5) + 1;
    rc_sim_result *r = result_alloc(m, n, opt->sample_rate);
    if (!r) return RC_ERR_NOMEM;
    rc_gsl_errors_off();
    st = integrate(&c, r, y, why, nw);
    r->evaluations = c.evaluations;
    if (st != RC_OK) { rc_sim_result_destroy(r); return st; }
    *out = r;
    return RC_OK;
}
