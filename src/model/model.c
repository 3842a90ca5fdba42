/* SPDX-License-Identifier: GPL-3.0-or-later */
/* In-plane multibody model: a kinematic tree of rigid bodies (frame with
 * rider, swingarm, fork sliders, two wheels), force elements, and the
 * equations of motion by virtual power. */
#include "ridecomfort/model.h"
#include "model_internal.h"
#include "model_renew.h"

#include <math.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_interp.h>

#define G_ACCEL 9.80665 /* m/s^2, standard gravity */

enum { JOINT_FLOATING, JOINT_REVOLUTE, JOINT_PRISMATIC };

typedef struct {
    int parent;      /* body index, -1 for the frame */
    int type;        /* JOINT_* */
    int coord;       /* coordinate driving the joint */
    double sign;     /* revolute: angle = parent angle + sign*q */
    double a[2];     /* joint point in parent local coordinates */
    double d[2];     /* prismatic: unit direction in parent local coordinates */
} joint;

typedef struct {
    const rc_suspension *p;
    gsl_interp *curve;    /* NULL for a linear spring; evaluated without an accelerator, so
                             that a const model can be shared between threads */
    double length0;       /* m, element length at travel 0 */
    int body_upper, body_lower;
    double upper[2], lower[2]; /* local coordinates */
    bool separate_damper;      /* damper on its own line */
    double damper_upper[2], damper_lower[2]; /* local coordinates (same bodies) */
} spring_damper;

struct rc_model {
    rc_vehicle v;
    double mass[RC_NBODY], inertia[RC_NBODY];
    double com[RC_NBODY][2];        /* local */
    double origin[RC_NBODY][2];     /* design position of each body's local origin */
    joint joint[RC_NBODY];
    spring_damper susp[2];          /* RC_FRONT, RC_REAR */
    double cp[2];                   /* centre of pressure, frame local */
    double g;                       /* m/s^2 */
    unsigned full_mask[RC_NQ], moved_mask[RC_NQ]; /* kin_update: bodies coordinate c changes */
    _Atomic(rc_model_cache *) cache;  /* a solver's scratch, rc_model_cache_take */
};

/* Kinematics of every body at (q, qd). */

static const char *const coord_names[RC_NQ] = {
    "x", "z", "pitch", "swingarm", "fork", "rear_spin", "front_spin"
};

const char *rc_coord_name(int i) { return (i >= 0 && i < RC_NQ) ? coord_names[i] : "?"; }

bool rc_coord_is_cyclic(int i)
{
    return i == RC_Q_X || i == RC_Q_REAR_SPIN || i == RC_Q_FRONT_SPIN;
}

const rc_vehicle *rc_model_vehicle(const rc_model *m) { return &m->v; }

double rc_model_total_mass(const rc_model *m)
{
    double s = 0;
    for (int b = 0; b < RC_NBODY; b++) s += m->mass[b];
    return s;
}

/* Rotate p by the angle whose cosine and sine are c, s. */
static void rot(double c, double s, const double p[2], double out[2])
{
    out[0] = c * p[0] - s * p[1];
    out[1] = s * p[0] + c * p[1];
}

/* Counter-clockwise quarter turn: omega x r in the plane is omega * perp(r). */
static void perp(const double r[2], double out[2])
{
    out[0] = -r[1];
    out[1] = r[0];
}

/* The kinematics of the coordinates q alone: origins, angles and Jacobians,
 * and the lever arms the rates need (kin_rates). */
typedef rc_kin kin;

/* Body b of kin_positions from its parent's fields (the fields it does not
 * write are zero, as kin_positions leaves them). */
static void kin_body(const rc_model *m, const double *q, kin *k, int b)
{
    const joint *j = &m->joint[b];
    if (j->type == JOINT_FLOATING) {
        k->o[b][0] = q[RC_Q_X];
        k->o[b][1] = q[RC_Q_Z];
        k->beta[b] = q[RC_Q_PITCH];
        k->cb[b] = cos(k->beta[b]);
        k->sb[b] = sin(k->beta[b]);
        k->Jo[b][0][RC_Q_X] = 1;
        k->Jo[b][1][RC_Q_Z] = 1;
        k->Jb[b][RC_Q_PITCH] = 1;
        return;
    }
    int p = j->parent, c = j->coord;
    double local[2] = { j->a[0], j->a[1] };
    if (j->type == JOINT_PRISMATIC) {
        local[0] += j->d[0] * q[c];
        local[1] += j->d[1] * q[c];
    }
    double *r = k->r[b], *pr = k->pr[b];
    rot(k->cb[p], k->sb[p], local, r);
    perp(r, pr);
    for (int i = 0; i < 2; i++) {
        k->o[b][i] = k->o[p][i] + r[i];
        for (int n = 0; n < RC_NQ; n++)
            k->Jo[b][i][n] = k->Jo[p][i][n] + pr[i] * k->Jb[p][n];
    }
    memcpy(k->Jb[b], k->Jb[p], sizeof k->Jb[b]);
    k->beta[b] = k->beta[p];
    k->cb[b] = k->cb[p];
    k->sb[b] = k->sb[p];
    if (j->type == JOINT_REVOLUTE) {
        k->beta[b] += j->sign * q[c];
        if (memcmp(&k->beta[b], &k->beta[p], sizeof k->beta[b])) { /* else the parent's, the same bits */
            k->cb[b] = cos(k->beta[b]);
            k->sb[b] = sin(k->beta[b]);
        }
        k->Jb[b][c] += j->sign;
    } else {
        rot(k->cb[p], k->sb[p], j->d, k->rd[b]);
        perp(k->rd[b], k->prd[b]);
        for (int i = 0; i < 2; i++) k->Jo[b][i][c] += k->rd[b][i];
    }
}

static void kin_positions(const rc_model *m, const double *q, kin *k)
{
    memset(k, 0, sizeof *k);
    for (int b = 0; b < RC_NBODY; b++) kin_body(m, q, k, b);
}

/* The velocities and accelerations (qdd = 0) of rates qd (NULL: at rest)
 * on the positions of k (kin_positions): every rate field written. */
static void kin_rates(const rc_model *m, const double *qd, kin *k)
{
    for (int b = 0; b < RC_NBODY; b++) {
        const joint *j = &m->joint[b];
        if (j->type == JOINT_FLOATING) {
            k->omega[b] = qd ? qd[RC_Q_PITCH] : 0;
            k->vo[b][0] = qd ? qd[RC_Q_X] : 0;
            k->vo[b][1] = qd ? qd[RC_Q_Z] : 0;
            k->ao[b][0] = k->ao[b][1] = 0;
            continue;
        }
        int p = j->parent, c = j->coord;
        double wp = k->omega[p];
        const double *r = k->r[b], *pr = k->pr[b];
        for (int i = 0; i < 2; i++) {
            k->vo[b][i] = k->vo[p][i] + wp * pr[i];
            k->ao[b][i] = k->ao[p][i] - wp * wp * r[i];
        }
        k->omega[b] = wp;
        if (j->type == JOINT_REVOLUTE) {
            if (qd) k->omega[b] += j->sign * qd[c];
        } else {
            double qdc = qd ? qd[c] : 0;
            for (int i = 0; i < 2; i++) {
                k->vo[b][i] += k->rd[b][i] * qdc;
                k->ao[b][i] += 2 * wp * k->prd[b][i] * qdc;
            }
        }
    }
}

/* Positions, then rates: the same operations as one pass over the bodies. */
static void kinematics(const rc_model *m, const double *q, const double *qd, kin *k)
{
    kin_positions(m, q, k);
    kin_rates(m, qd, k);
}

/* Point p (local coordinates of body b): position, velocity, Jacobian (2×n),
 * acceleration with qdd = 0. Any output may be NULL. */
static void point(const kin *restrict k, int b, const double p[2], double *restrict pos, double *restrict vel,
                  double (*restrict J)[RC_NQ], double *restrict acc)
{
    double r[2], pr[2];
    rot(k->cb[b], k->sb[b], p, r);
    perp(r, pr);
    double w = k->omega[b];
    for (int i = 0; i < 2; i++) {
        if (pos) pos[i] = k->o[b][i] + r[i];
        if (vel) vel[i] = k->vo[b][i] + w * pr[i];
        if (acc) acc[i] = k->ao[b][i] - w * w * r[i];
        if (J)
            for (int n = 0; n < RC_NQ; n++)
                J[i][n] = k->Jo[b][i][n] + pr[i] * k->Jb[b][n];
    }
}

/* Generalised force of a force F applied at a point with Jacobian J. */
static void add_force(double *restrict Q, const double *restrict Jx, const double *restrict Jz, const double F[2])
{
    double t[RC_NQ]; /* the terms first: two loops the compiler vectorises */
    for (int n = 0; n < RC_NQ; n++) t[n] = Jx[n] * F[0] + Jz[n] * F[1];
    for (int n = 0; n < RC_NQ; n++) Q[n] += t[n];
}

static void add_torque(double *restrict Q, const double *restrict Jb, double tau)
{
    for (int n = 0; n < RC_NQ; n++) Q[n] += Jb[n] * tau;
}

/* Spring force (N, compression positive) at travel c, including stops. */
static double spring_force(const spring_damper *s, double c)
{
    const rc_suspension *p = s->p;
    double f;
    if (s->curve) {
        int n = p->n_curve;
        double c0 = p->curve_travel[0], c1 = p->curve_travel[n - 1];
        if (c < c0) {
            double slope = gsl_interp_eval_deriv(s->curve, p->curve_travel, p->curve_force, c0, NULL);
            f = p->curve_force[0] + slope * (c - c0);
        } else if (c > c1) {
            double slope = gsl_interp_eval_deriv(s->curve, p->curve_travel, p->curve_force, c1, NULL);
            f = p->curve_force[n - 1] + slope * (c - c1);
        } else {
            f = gsl_interp_eval(s->curve, p->curve_travel, p->curve_force, c, NULL);
        }
    } else {
        f = p->preload + p->stiffness * c;
    }
    if (c > p->stroke) f += p->bumper_stiffness * (c - p->stroke);
    if (c < 0) f += p->bumper_stiffness * c;
    return f;
}

/* Damper (and friction) force along the element, N, compression positive, at the
 * compression rate v (m/s). Linear model: the mean of bump and rebound, no
 * friction. Simulation: bump and rebound slopes, beyond the knee the high-speed
 * slopes, plus Coulomb friction smoothed as friction tanh(v / friction_velocity). */
static double damper_force(const rc_suspension *p, double v, bool nonlinear)
{
    if (!nonlinear) return p->damping * v;
    bool bump = v > 0;
    /* the curve scales with `damping` (their mean as loaded), so a sweep of the
     * mean damping (a design's `damping` written into rc_vehicle) moves the whole curve */
    double mean = 0.5 * (p->damping_bump + p->damping_rebound);
    if (mean == 0) return p->damping * v + (p->friction > 0 ? p->friction * tanh(v / p->friction_velocity) : 0);
    double k = p->damping / mean;
    double c = k * (bump ? p->damping_bump : p->damping_rebound);
    double f;
    if (p->knee_velocity > 0 && fabs(v) > p->knee_velocity) {
        double ch = k * (bump ? p->damping_bump_high : p->damping_rebound_high);
        double sgn = bump ? 1.0 : -1.0;
        f = sgn * (c * p->knee_velocity + ch * (fabs(v) - p->knee_velocity));
    } else {
        f = c * v;
    }
    if (p->friction > 0) f += p->friction * tanh(v / p->friction_velocity);
    return f;
}

/* Length, unit direction and gradient d(length)/dq of a suspension element. */
static void element_geometry(const kin *k, const spring_damper *s, const double upper[2], const double lower[2],
                             rc_kin_element *g)
{
    const int b1 = s->body_upper, b2 = s->body_lower;
    double r1[2], pr1[2], r2[2], pr2[2];
    rot(k->cb[b1], k->sb[b1], upper, r1);
    perp(r1, pr1);
    rot(k->cb[b2], k->sb[b2], lower, r2);
    perp(r2, pr2);
    double e[2] = { (k->o[b1][0] + r1[0]) - (k->o[b2][0] + r2[0]), (k->o[b1][1] + r1[1]) - (k->o[b2][1] + r2[1]) };
    double l = hypot(e[0], e[1]);
    e[0] /= l; e[1] /= l;
    g->l = l;
    g->e[0] = e[0];
    g->e[1] = e[1];
    /* the two points' Jacobians (point's J) formed in the sum, not stored */
    for (int n = 0; n < RC_NQ; n++) {
        double j1x = k->Jo[b1][0][n] + pr1[0] * k->Jb[b1][n], j1z = k->Jo[b1][1][n] + pr1[1] * k->Jb[b1][n];
        double j2x = k->Jo[b2][0][n] + pr2[0] * k->Jb[b2][n], j2z = k->Jo[b2][1][n] + pr2[1] * k->Jb[b2][n];
        g->dl[n] = e[0] * (j1x - j2x) + e[1] * (j1z - j2z);
    }
}

/* Its compression rate... as the length's rate along the unit direction. */
static double element_rate(const kin *k, const spring_damper *s, const double upper[2], const double lower[2],
                           const rc_kin_element *g)
{
    double v1[2], v2[2];
    point(k, s->body_upper, upper, NULL, v1, NULL, NULL);
    point(k, s->body_lower, lower, NULL, v2, NULL, NULL);
    return g->e[0] * (v1[0] - v2[0]) + g->e[1] * (v1[1] - v2[1]);
}

typedef struct {
    double load, deflection, fx;
} tyre_out;

/* Tyre forces on a wheel: radial (lift-off when unloaded), longitudinal from
 * slip with the effective rolling radius R - deflection/3, rolling resistance
 * as a forward shift of the normal force. */
#define TOUCHDOWN_DEFLECTION 5e-4 /* m: the simulation ramps the tyre's damping force in over
                                      the first 0.5 mm of deflection, so the radial force is
                                      continuous at touchdown and step control does not stall */

static void tyre(const rc_model *m, const kin *k, int wb, const rc_wheel *w, const rc_tyre *t,
                 double road, double road_rate, bool smooth, double *Q, tyre_out *out)
{
    const double *o = k->o[wb], *vo = k->vo[wb];
    double rho = o[1] - road;           /* loaded radius */
    double defl = w->radius - rho;
    double defl_rate = -(vo[1] - road_rate);
    double N = 0, Fx = 0;
    if (defl > 0) {
        double ramp = (smooth && defl < TOUCHDOWN_DEFLECTION) ? defl / TOUCHDOWN_DEFLECTION : 1.0;
        N = t->radial_stiffness * defl + ramp * t->radial_damping * defl_rate;
        if (N < 0) N = 0;
        double re = w->radius - defl / 3.0;
        double vslip = vo[0] + k->omega[wb] * re;
        double vref = fabs(vo[0]) > 0.1 ? fabs(vo[0]) : 0.1;
        Fx = -t->slip_stiffness * vslip / vref;
    }
    double e = t->rolling_resistance * rho * (vo[0] >= 0 ? 1.0 : -1.0);
    double F[2] = { Fx, N };
    add_force(Q, k->Jo[wb][0], k->Jo[wb][1], F);
    add_torque(Q, k->Jb[wb], e * N + rho * Fx);
    if (out) { out->load = N; out->deflection = defl; out->fx = Fx; }
}

/* What the forces take from the positions alone: the Jacobians of the
 * centres of mass, the generalised forces of gravity, the suspension
 * elements' geometry and the aerodynamic centre's Jacobian. */
/* Body b's centre-of-mass Jacobian and its weight's generalised force (the
 * term add_force adds). */
static void body_geometry(const rc_model *m, kin *k, int b)
{
    point(k, b, m->com[b], NULL, NULL, k->Jcom[b], NULL);
    double F[2] = { 0, -m->mass[b] * m->g };
    for (int n = 0; n < RC_NQ; n++) k->Qgb[b][n] = k->Jcom[b][0][n] * F[0] + k->Jcom[b][1][n] * F[1];
}

/* Gravity's generalised forces: the bodies' terms summed in body order, as
 * add_force on each body in turn. */
static void gravity_sum(kin *k)
{
    memset(k->Qg, 0, sizeof k->Qg);
    for (int b = 0; b < RC_NBODY; b++)
        for (int n = 0; n < RC_NQ; n++) k->Qg[n] += k->Qgb[b][n];
}

/* Suspension element i's geometry (its spring line, and its damper line if separate). */
static void suspension_geometry(const rc_model *m, kin *k, int i)
{
    const spring_damper *sd = &m->susp[i];
    element_geometry(k, sd, sd->upper, sd->lower, &k->el[2 * i]);
    if (sd->separate_damper) element_geometry(k, sd, sd->damper_upper, sd->damper_lower, &k->el[2 * i + 1]);
}

static void forces_geometry(const rc_model *m, kin *k)
{
    for (int b = 0; b < RC_NBODY; b++) body_geometry(m, k, b);
    gravity_sum(k);
    for (int i = 0; i < 2; i++) suspension_geometry(m, k, i);
    point(k, RC_BODY_FRAME, m->cp, NULL, NULL, k->Jcp, NULL);
}

/* k = base (kin_positions and forces_geometry at q but for coordinate c)
 * at q: the bodies the coordinate turns or shifts recomputed, the others
 * kept, so the same bits as kin_positions and forces_geometry at q. */
/* Whether suspension element i has a body of mask. */
static bool element_in(const rc_model *m, int i, unsigned mask)
{
    return (mask >> m->susp[i].body_upper & 1) || (mask >> m->susp[i].body_lower & 1);
}

/* The fields of k that kin_update changed for the bodies of k's dirty masks,
 * back from base (k equals base elsewhere). */
static void kin_restore(const rc_model *m, const kin *base, kin *k)
{
    unsigned full = k->dirty_full, any = full | k->dirty_moved;
    for (int b = 0; b < RC_NBODY; b++) {
        if (any >> b & 1) memcpy(k->o[b], base->o[b], sizeof k->o[b]);
        if (!(full >> b & 1)) continue;
        k->beta[b] = base->beta[b];
        k->cb[b] = base->cb[b];
        k->sb[b] = base->sb[b];
        memcpy(k->Jo[b], base->Jo[b], sizeof k->Jo[b]);
        memcpy(k->Jb[b], base->Jb[b], sizeof k->Jb[b]);
        memcpy(k->r[b], base->r[b], sizeof k->r[b]);
        memcpy(k->pr[b], base->pr[b], sizeof k->pr[b]);
        memcpy(k->rd[b], base->rd[b], sizeof k->rd[b]);
        memcpy(k->prd[b], base->prd[b], sizeof k->prd[b]);
        memcpy(k->Jcom[b], base->Jcom[b], sizeof k->Jcom[b]);
        memcpy(k->Qgb[b], base->Qgb[b], sizeof k->Qgb[b]);
    }
    if (full) memcpy(k->Qg, base->Qg, sizeof k->Qg);
    for (int i = 0; i < 2; i++)
        if (element_in(m, i, any)) memcpy(&k->el[2 * i], &base->el[2 * i], 2 * sizeof k->el[0]);
    if (full & 1u << RC_BODY_FRAME) memcpy(k->Jcp, base->Jcp, sizeof k->Jcp);
}

static void kin_update(const rc_model *m, const double *q, int c, const kin *base, kin *k)
{
    if (base->stamp && k->synced == base->stamp) kin_restore(m, base, k);
    else memcpy(k, base, sizeof *k);
    unsigned full = m->full_mask[c], moved = m->moved_mask[c];
    k->synced = base->stamp;
    k->dirty_full = full;
    k->dirty_moved = moved;
    for (int b = 0; b < RC_NBODY; b++) {
        if (full >> b & 1) {
            kin_body(m, q, k, b);
        } else if (moved >> b & 1) {   /* shifted: the origin only */
            const joint *j = &m->joint[b];
            if (j->type == JOINT_FLOATING) {
                k->o[b][0] = q[RC_Q_X];
                k->o[b][1] = q[RC_Q_Z];
            } else {
                for (int i = 0; i < 2; i++) k->o[b][i] = k->o[j->parent][i] + k->r[b][i];
            }
        }
    }
    for (int b = 0; b < RC_NBODY; b++)
        if (full >> b & 1) body_geometry(m, k, b);
    if (full) gravity_sum(k);
    for (int i = 0; i < 2; i++)
        if (element_in(m, i, full | moved)) suspension_geometry(m, k, i);
    if (full & 1u << RC_BODY_FRAME) point(k, RC_BODY_FRAME, m->cp, NULL, NULL, k->Jcp, NULL);
}

/* Which bodies coordinate c turns or moves in its joint (full_mask: every
 * field of kin_body changes) and which it only shifts (moved_mask: the
 * origin), from the kinematic tree. */
static void setup_masks(rc_model *m)
{
    for (int c = 0; c < RC_NQ; c++) {
        unsigned full = 0, moved = 0;
        for (int b = 0; b < RC_NBODY; b++) {
            const joint *j = &m->joint[b];
            bool f, mv;
            if (j->type == JOINT_FLOATING) {
                f = c == RC_Q_PITCH;
                mv = f || c == RC_Q_X || c == RC_Q_Z;
            } else {
                bool pf = full >> j->parent & 1, pm = moved >> j->parent & 1;
                f = pf || j->coord == c;
                mv = pf || pm || (j->type == JOINT_PRISMATIC && j->coord == c);
            }
            if (f) full |= 1u << b;
            if (mv && !f) moved |= 1u << b;
        }
        m->full_mask[c] = full;
        m->moved_mask[c] = moved;
    }
}

/* The force stages in the order Q sums them. */
enum { ST_SUSP_FRONT, ST_SUSP_REAR, ST_TYRE_FRONT, ST_TYRE_REAR, ST_AERO, ST_TORQUE };
_Static_assert(ST_TORQUE + 1 == RC_EVAL_STAGES, "stages");

/* Body b's term of the velocity terms h (its centre of mass's acceleration
 * with qdd = 0; the angular velocity-product term is zero in a planar tree). */
static inline void h_term(const rc_model *m, kin *k, int b, double *h)
{
    double acc[2];
    point(k, b, m->com[b], NULL, NULL, NULL, acc);
    double mf[2] = { m->mass[b] * acc[0], m->mass[b] * acc[1] };
    add_force(h, k->Jcom[b][0], k->Jcom[b][1], mf);
}

/* Suspension element i's spring, damper and bumper forces into Q. */
static inline void suspension_force(const rc_model *m, const rc_state *s, const kin *k, int i, double *Q, rc_forces *fo)
{
    const spring_damper *sd = &m->susp[i];
    const rc_kin_element *g = &k->el[2 * i];
    double c = sd->length0 - g->l;
    double fs = spring_force(sd, c);
    double F = fs;
    if (sd->separate_damper) {
        const rc_kin_element *gd = &k->el[2 * i + 1];
        double drate = element_rate(k, sd, sd->damper_upper, sd->damper_lower, gd);
        double fd = damper_force(sd->p, -drate, s->nonlinear);
        for (int n = 0; n < RC_NQ; n++) Q[n] += fd * gd->dl[n];
    } else {
        F += damper_force(sd->p, -element_rate(k, sd, sd->upper, sd->lower, g), s->nonlinear);
    }
    for (int n = 0; n < RC_NQ; n++) Q[n] += F * g->dl[n];
    fo->travel[i] = c;
    fo->spring_force[i] = fs;
}

/* Wheel w's tyre forces into Q. */
static inline void tyre_force(const rc_model *m, const rc_state *s, const kin *k, int w, double *Q, rc_forces *fo)
{
    const rc_vehicle *v = &m->v;
    tyre_out to;
    if (w == RC_FRONT)
        tyre(m, k, RC_BODY_FRONT_WHEEL, &v->front_wheel, &v->front_tyre, s->road[RC_FRONT],
             s->road_rate[RC_FRONT], s->nonlinear, Q, &to);
    else
        tyre(m, k, RC_BODY_REAR_WHEEL, &v->rear_wheel, &v->rear_tyre, s->road[RC_REAR],
             s->road_rate[RC_REAR], s->nonlinear, Q, &to);
    fo->tyre_load[w] = to.load;
    fo->tyre_deflection[w] = to.deflection;
    fo->tyre_long[w] = to.fx;
}

/* Drag and lift at the aerodynamic centre into Q. */
static inline void aero_force(const rc_model *m, kin *k, double *Q, rc_forces *fo)
{
    const rc_vehicle *v = &m->v;
    double vcp[2];
    point(k, RC_BODY_FRAME, m->cp, NULL, vcp, NULL, NULL);
    double qdyn = 0.5 * v->aero.air_density * vcp[0] * fabs(vcp[0]);
    double drag = v->aero.drag_area * qdyn;
    double lift = v->aero.lift_area * fabs(qdyn);
    double Fa[2] = { -drag, lift };
    add_force(Q, k->Jcp[0], k->Jcp[1], Fa);
    fo->drag = drag;
    fo->lift = lift;
}

/* Drive torque: forward (clockwise) on the wheel, reaction on the carrier. */
static void torque_force(const rc_model *m, const rc_state *s, const kin *k, double *Q)
{
    int carrier = m->v.drive_reaction_on_frame ? RC_BODY_FRAME : RC_BODY_SWINGARM;
    add_torque(Q, k->Jb[RC_BODY_REAR_WHEEL], -s->drive_torque);
    add_torque(Q, k->Jb[carrier], s->drive_torque);
}

/* Generalised forces Q(state), velocity terms h (NULL: none) and the
 * element outputs fo, on the geometry of k by forces_geometry, summed in
 * a fixed order: h over the bodies, Q from gravity over the stages. With
 * from, h from body hb and Q from stage qs on, the sums before them and
 * the outputs of the stages before qs taken from from; rec (or NULL)
 * records the sums and outputs. */
static void forces_stages(const rc_model *m, const rc_state *s, kin *k, int hb, int qs, const rc_eval_sums *from,
                          rc_eval_sums *rec, double *Q, double *h, rc_forces *fo)
{
    if (from) {
        memcpy(Q, from->Q[qs], RC_NQ * sizeof *Q);
        if (h) memcpy(h, from->h[hb], RC_NQ * sizeof *h);
        *fo = from->fo;
    } else {
        memcpy(Q, k->Qg, RC_NQ * sizeof *Q);
        if (h) memset(h, 0, RC_NQ * sizeof *h);
    }
    for (int b = hb; h && b < RC_NBODY; b++) {
        if (rec) memcpy(rec->h[b], h, sizeof rec->h[b]);
        h_term(m, k, b, h);
    }
    if (rec && h) memcpy(rec->h[RC_NBODY], h, sizeof rec->h[RC_NBODY]);
    for (int st = qs; st <= ST_SUSP_REAR; st++) {
        if (rec) memcpy(rec->Q[st], Q, sizeof rec->Q[st]);
        suspension_force(m, s, k, st - ST_SUSP_FRONT, Q, fo);
    }
    for (int st = qs > ST_TYRE_FRONT ? qs : ST_TYRE_FRONT; st <= ST_TYRE_REAR; st++) {
        if (rec) memcpy(rec->Q[st], Q, sizeof rec->Q[st]);
        tyre_force(m, s, k, st - ST_TYRE_FRONT, Q, fo);
    }
    if (rec) memcpy(rec->Q[ST_AERO], Q, sizeof rec->Q[ST_AERO]);
    if (qs <= ST_AERO) aero_force(m, k, Q, fo);
    if (rec) memcpy(rec->Q[ST_TORQUE], Q, sizeof rec->Q[ST_TORQUE]);
    if (qs <= ST_TORQUE) torque_force(m, s, k, Q);
    if (rec) {
        memcpy(rec->Q[RC_EVAL_STAGES], Q, sizeof rec->Q[RC_EVAL_STAGES]);
        rec->fo = *fo;
    }
}

static void forces_rates(const rc_model *m, const rc_state *s, kin *k, double *Q, double *h, rc_forces *fo)
{
    rc_forces local;
    forces_stages(m, s, k, 0, 0, NULL, NULL, Q, h, fo ? fo : &local);
}

static void forces(const rc_model *m, const rc_state *s, kin *k, double *Q, double *h, rc_forces *fo)
{
    forces_geometry(m, k);
    forces_rates(m, s, k, Q, h, fo);
}

/* The upper triangle summed, the lower one its mirror: each term of M[c][r]
 * is the one of M[r][c] to the bit (the products commute, and the angle
 * Jacobians are 0 or +-1, so (I Jb_c) Jb_r is exactly (I Jb_r) Jb_c). */
static void mass_matrix(const rc_model *m, const kin *k, double *M)
{
    memset(M, 0, RC_NQ * RC_NQ * sizeof *M);
    for (int b = 0; b < RC_NBODY; b++) {
        double J[2][RC_NQ];
        point(k, b, m->com[b], NULL, NULL, J, NULL);
        for (int r = 0; r < RC_NQ; r++)
            for (int c = r; c < RC_NQ; c++)
                M[r * RC_NQ + c] += m->mass[b] * (J[0][r] * J[0][c] + J[1][r] * J[1][c])
                                  + m->inertia[b] * k->Jb[b][r] * k->Jb[b][c];
    }
    for (int r = 1; r < RC_NQ; r++)
        for (int c = 0; c < r; c++) M[r * RC_NQ + c] = M[c * RC_NQ + r];
}

void rc_model_mass_matrix(const rc_model *m, const double *q, double *M)
{
    kin k;
    kinematics(m, q, NULL, &k);
    mass_matrix(m, &k, M);
}

void rc_model_residual(const rc_model *m, const rc_state *s, const double *qdd, double *r)
{
    kin k;
    kinematics(m, s->q, s->qd, &k);
    double Q[RC_NQ], h[RC_NQ];
    forces(m, s, &k, Q, h, NULL);
    if (qdd) {
        double M[RC_NQ * RC_NQ];
        mass_matrix(m, &k, M);
        for (int i = 0; i < RC_NQ; i++) {
            double acc = 0;
            for (int j = 0; j < RC_NQ; j++) acc += M[i * RC_NQ + j] * qdd[j];
            h[i] += acc;
        }
    }
    for (int i = 0; i < RC_NQ; i++) r[i] = h[i] - Q[i];
}

/* Stamps (rc_kin.stamp) unique across threads: each thread takes a block of
 * them from the shared counter and hands them out alone, so that threads do
 * not contend for the counter's cache line on every kinematics. */
enum { STAMP_BLOCK = 1 << 16 };
static atomic_ulong kin_stamps;   /* the last stamp of the last block taken */
static _Thread_local unsigned long stamp_next, stamp_end;

static unsigned long new_stamp(void)
{
    if (stamp_next == stamp_end) {
        stamp_end = atomic_fetch_add(&kin_stamps, STAMP_BLOCK) + STAMP_BLOCK;
        stamp_next = stamp_end - STAMP_BLOCK;
    }
    return ++stamp_next;
}

void rc_model_kin_positions(const rc_model *m, const double *q, rc_kin *k)
{
    kin_positions(m, q, k);
    forces_geometry(m, k);
    k->stamp = new_stamp();
}

void rc_model_residual_loads_kin(const rc_model *m, const rc_state *s, rc_kin *k, double *r, double load[2])
{
    kin_rates(m, s->qd, k);
    double Q[RC_NQ], h[RC_NQ];
    rc_forces fo;
    forces_rates(m, s, k, Q, h, &fo);
    for (int i = 0; i < RC_NQ; i++) r[i] = h[i] - Q[i];
    load[0] = fo.tyre_load[0];
    load[1] = fo.tyre_load[1];
}

void rc_model_residual_loads_rec(const rc_model *m, const rc_state *s, rc_kin *k, rc_eval_sums *rec, double *r,
                                 double load[2])
{
    kin_rates(m, s->qd, k);
    double Q[RC_NQ], h[RC_NQ];
    rc_forces fo;
    forces_stages(m, s, k, 0, 0, NULL, rec, Q, h, &fo);
    for (int i = 0; i < RC_NQ; i++) r[i] = h[i] - Q[i];
    load[0] = fo.tyre_load[0];
    load[1] = fo.tyre_load[1];
}

/* The first body whose h term and the first force stage that read input
 * in: a rate moves the bodies of its coordinate's masks (kin_rates of the
 * others reads no other rate), a road input a tyre, the torque its stage. */
static void first_reader(const rc_model *m, int in, int *hb, int *qs)
{
    *hb = RC_NBODY;
    if (in >= RC_NQ) {
        *qs = in == RC_IN_TORQUE ? ST_TORQUE : in == RC_IN_ROAD_FRONT ? ST_TYRE_FRONT : ST_TYRE_REAR;
        return;
    }
    unsigned mask = m->full_mask[in] | m->moved_mask[in];
    /* x and z rates move the velocities only, which no h term reads (kin_rates) */
    for (int b = RC_NBODY - 1; b >= 0 && in != RC_Q_X && in != RC_Q_Z; b--)
        if (mask >> b & 1) *hb = b;
    if (element_in(m, RC_FRONT, mask)) *qs = ST_SUSP_FRONT;
    else if (element_in(m, RC_REAR, mask)) *qs = ST_SUSP_REAR;
    else if (mask >> RC_BODY_FRONT_WHEEL & 1) *qs = ST_TYRE_FRONT;
    else if (mask >> RC_BODY_REAR_WHEEL & 1) *qs = ST_TYRE_REAR;
    else if (mask & 1u << RC_BODY_FRAME) *qs = ST_AERO;
    else *qs = RC_EVAL_STAGES;
}

void rc_model_residual_loads_one(const rc_model *m, const rc_state *s, rc_kin *k, const rc_eval_sums *from, int in,
                                 double *r, double load[2])
{
    int hb, qs;
    first_reader(m, in, &hb, &qs);
    kin_rates(m, s->qd, k);
    double Q[RC_NQ], h[RC_NQ];
    rc_forces fo;
    forces_stages(m, s, k, hb, qs, from, NULL, Q, h, &fo);
    for (int i = 0; i < RC_NQ; i++) r[i] = h[i] - Q[i];
    load[0] = fo.tyre_load[0];
    load[1] = fo.tyre_load[1];
}

void rc_model_residual_loads(const rc_model *m, const rc_state *s, double *r, double load[2])
{
    kin k;
    kinematics(m, s->q, s->qd, &k);
    double Q[RC_NQ], h[RC_NQ];
    rc_forces fo;
    forces(m, s, &k, Q, h, &fo);
    for (int i = 0; i < RC_NQ; i++) r[i] = h[i] - Q[i];
    load[0] = fo.tyre_load[0];
    load[1] = fo.tyre_load[1];
}

void rc_model_kin_update(const rc_model *m, const double *q, int c, const rc_kin *base, rc_kin *k)
{
    kin_update(m, q, c, base, k);
}

void rc_model_residual_forces_kin(const rc_model *m, const rc_state *s, rc_kin *k, double *r, rc_forces *fo)
{
    kin_rates(m, s->qd, k);
    double Q[RC_NQ], h[RC_NQ];
    memset(fo, 0, sizeof *fo);
    forces_rates(m, s, k, Q, h, fo);
    for (int i = 0; i < RC_NQ; i++) r[i] = h[i] - Q[i];
}

void rc_model_mass_matrix_kin(const rc_model *m, const rc_kin *k, double *M)
{
    mass_matrix(m, k, M);
}

void rc_model_point_kin(const rc_model *m, const rc_kin *k, rc_body_id b, rc_vec2 design, double pos[2], double *J)
{
    double p[2] = { design.x - m->origin[b][0], design.z - m->origin[b][1] };
    double Jp[2][RC_NQ];
    point(k, (int)b, p, pos, NULL, Jp, NULL);
    if (J) memcpy(J, Jp, sizeof Jp);
}

rc_model_cache *rc_model_cache_take(const rc_model *m)
{
    return atomic_exchange(&((rc_model *)m)->cache, NULL);
}

void rc_model_cache_put(const rc_model *m, rc_model_cache *c)
{
    rc_model_cache *none = NULL;
    if (c && !atomic_compare_exchange_strong(&((rc_model *)m)->cache, &none, c)) c->destroy(c);
}

/* Cholesky factorisation and solve of the n×n SPD matrix A (overwritten) for b. */
static bool cholesky_solve(double *A, double *b, int n)
{
    for (int j = 0; j < n; j++) {
        double d = A[j * n + j];
        for (int k = 0; k < j; k++) d -= A[j * n + k] * A[j * n + k];
        if (!(d > 0)) return false;
        d = sqrt(d);
        A[j * n + j] = d;
        for (int i = j + 1; i < n; i++) {
            double s = A[i * n + j];
            for (int k = 0; k < j; k++) s -= A[i * n + k] * A[j * n + k];
            A[i * n + j] = s / d;
        }
    }
    for (int i = 0; i < n; i++) {
        double s = b[i];
        for (int k = 0; k < i; k++) s -= A[i * n + k] * b[k];
        b[i] = s / A[i * n + i];
    }
    for (int i = n - 1; i >= 0; i--) {
        double s = b[i];
        for (int k = i + 1; k < n; k++) s -= A[k * n + i] * b[k];
        b[i] = s / A[i * n + i];
    }
    return true;
}

rc_status rc_model_accel(const rc_model *m, const rc_state *s, double *qdd)
{
    kin k;
    kinematics(m, s->q, s->qd, &k);
    double Q[RC_NQ], h[RC_NQ], M[RC_NQ * RC_NQ];
    forces(m, s, &k, Q, h, NULL);
    mass_matrix(m, &k, M);
    for (int i = 0; i < RC_NQ; i++) qdd[i] = Q[i] - h[i];
    return cholesky_solve(M, qdd, RC_NQ) ? RC_OK : RC_ERR_NOT_SPD;
}

void rc_model_contact_x(const rc_model *m, const double *q, const double *qd, double x[2], double vx[2])
{
    kin k;
    kinematics(m, q, qd, &k);
    x[RC_FRONT] = k.o[RC_BODY_FRONT_WHEEL][0];
    x[RC_REAR] = k.o[RC_BODY_REAR_WHEEL][0];
    if (vx) {
        vx[RC_FRONT] = k.vo[RC_BODY_FRONT_WHEEL][0];
        vx[RC_REAR] = k.vo[RC_BODY_REAR_WHEEL][0];
    }
}

void rc_model_forces(const rc_model *m, const rc_state *s, rc_forces *out)
{
    kin k;
    kinematics(m, s->q, s->qd, &k);
    double Q[RC_NQ];
    memset(out, 0, sizeof *out);
    forces(m, s, &k, Q, NULL, out);
}

void rc_model_bodies(const rc_model *m, const double *q, rc_body_kin out[RC_NBODY])
{
    kin k;
    kinematics(m, q, NULL, &k);
    for (int b = 0; b < RC_NBODY; b++) {
        out[b].mass = m->mass[b];
        out[b].inertia = m->inertia[b];
        point(&k, b, m->com[b], out[b].com, NULL, out[b].J_com, NULL);
        memcpy(out[b].J_angle, k.Jb[b], sizeof out[b].J_angle);
    }
}

void rc_model_point(const rc_model *m, rc_body_id b, rc_vec2 design, const double *q,
                    double pos[2], double *J)
{
    kin k;
    kinematics(m, q, NULL, &k);
    double p[2] = { design.x - m->origin[b][0], design.z - m->origin[b][1] };
    double Jp[2][RC_NQ];
    point(&k, (int)b, p, pos, NULL, Jp, NULL);
    if (J) memcpy(J, Jp, sizeof Jp);
}

void rc_model_point_accel(const rc_model *m, rc_body_id b, rc_vec2 design, const double *q,
                          const double *qd, const double *qdd, double acc[2])
{
    kin k;
    kinematics(m, q, qd, &k);
    double p[2] = { design.x - m->origin[b][0], design.z - m->origin[b][1] };
    double J[2][RC_NQ];
    point(&k, (int)b, p, NULL, NULL, J, acc);
    for (int i = 0; i < 2; i++)
        for (int n = 0; n < RC_NQ; n++) acc[i] += J[i][n] * qdd[n];
}

static void to_local(const rc_model *m, int b, rc_vec2 d, double out[2])
{
    out[0] = d.x - m->origin[b][0];
    out[1] = d.z - m->origin[b][1];
}

static rc_status setup_spring(spring_damper *s, const rc_suspension *p)
{
    s->p = p;
    if (p->n_curve > 0) {
        s->curve = gsl_interp_alloc(gsl_interp_steffen, (size_t)p->n_curve);
        if (!s->curve) return RC_ERR_NOMEM;
        gsl_interp_init(s->curve, p->curve_travel, p->curve_force, (size_t)p->n_curve);
    }
    return RC_OK;
}

/* The kinematic tree: body origins at their design positions, joints from
 * each parent (frame floating; swingarm and wheels revolute; fork prismatic
 * along the steering axis, `up`). */
static void setup_joints(rc_model *m, const double up[2])
{
    const rc_vehicle *v = &m->v;
    rc_vec2 rear_axle = { 0, v->rear_wheel.radius };
    rc_vec2 front_axle = rc_vehicle_front_axle(v);
    /* design positions of the body origins */
    double origin[RC_NBODY][2] = {
        [RC_BODY_FRAME] = { 0, 0 },
        [RC_BODY_SWINGARM] = { v->swingarm_pivot.x, v->swingarm_pivot.z },
        [RC_BODY_FORK] = { 0, 0 },
        [RC_BODY_REAR_WHEEL] = { rear_axle.x, rear_axle.z },
        [RC_BODY_FRONT_WHEEL] = { front_axle.x, front_axle.z },
    };
    memcpy(m->origin, origin, sizeof origin);
    static const int parent[RC_NBODY] = { -1, RC_BODY_FRAME, RC_BODY_FRAME,
                                          RC_BODY_SWINGARM, RC_BODY_FORK };
    static const int type[RC_NBODY] = { JOINT_FLOATING, JOINT_REVOLUTE, JOINT_PRISMATIC,
                                        JOINT_REVOLUTE, JOINT_REVOLUTE };
    static const int coord[RC_NBODY] = { -1, RC_Q_SWINGARM, RC_Q_FORK, RC_Q_REAR_SPIN,
                                         RC_Q_FRONT_SPIN };
    for (int b = 0; b < RC_NBODY; b++) {
        joint *j = &m->joint[b];
        j->parent = parent[b];
        j->type = type[b];
        j->coord = coord[b];
        j->sign = -1; /* swingarm bump and forward wheel spin are clockwise */
        if (b != RC_BODY_FRAME) {
            j->a[0] = origin[b][0] - origin[parent[b]][0];
            j->a[1] = origin[b][1] - origin[parent[b]][1];
        }
    }
    m->joint[RC_BODY_FORK].d[0] = up[0];
    m->joint[RC_BODY_FORK].d[1] = up[1];

}

/* Masses, inertias and centres of mass of the bodies; the rider is rigidly
 * attached to the frame. */
static void setup_bodies(rc_model *m)
{
    const rc_vehicle *v = &m->v;
    const rc_body *fr = &v->frame, *ri = &v->rider;
    double mf = fr->mass + ri->mass;
    rc_vec2 cf = { (fr->mass * fr->com.x + ri->mass * ri->com.x) / mf,
                   (fr->mass * fr->com.z + ri->mass * ri->com.z) / mf };
    double dfx = fr->com.x - cf.x, dfz = fr->com.z - cf.z;
    double drx = ri->com.x - cf.x, drz = ri->com.z - cf.z;
    m->mass[RC_BODY_FRAME] = mf;
    m->inertia[RC_BODY_FRAME] = fr->inertia + fr->mass * (dfx * dfx + dfz * dfz)
                              + ri->inertia + ri->mass * (drx * drx + drz * drz);
    to_local(m, RC_BODY_FRAME, cf, m->com[RC_BODY_FRAME]);
    m->mass[RC_BODY_SWINGARM] = v->swingarm.mass;
    m->inertia[RC_BODY_SWINGARM] = v->swingarm.inertia;
    to_local(m, RC_BODY_SWINGARM, v->swingarm.com, m->com[RC_BODY_SWINGARM]);
    m->mass[RC_BODY_FORK] = v->fork.mass;
    m->inertia[RC_BODY_FORK] = v->fork.inertia;
    to_local(m, RC_BODY_FORK, v->fork.com, m->com[RC_BODY_FORK]);
    m->mass[RC_BODY_REAR_WHEEL] = v->rear_wheel.mass;
    m->inertia[RC_BODY_REAR_WHEEL] = v->rear_wheel.spin_inertia;
    m->mass[RC_BODY_FRONT_WHEEL] = v->front_wheel.mass;
    m->inertia[RC_BODY_FRONT_WHEEL] = v->front_wheel.spin_inertia;

}

/* Spring-damper geometry: the front along the steering axis, the rear
 * between its mounts (and its separate damper); the aerodynamic centre. */
static void setup_suspension_mounts(rc_model *m, const double up[2])
{
    const rc_vehicle *v = &m->v;
    rc_vec2 front_axle = rc_vehicle_front_axle(v);
    /* front spring-damper along the steering axis: from the axle's foot on the
     * axis (fork) to a point 0.5 m above it (frame); its length is l0 - travel */
    spring_damper *sf = &m->susp[RC_FRONT];
    double foot[2] = { front_axle.x - v->fork_offset * up[1], front_axle.z + v->fork_offset * up[0] };
    sf->body_upper = RC_BODY_FRAME;
    sf->body_lower = RC_BODY_FORK;
    sf->lower[0] = foot[0]; sf->lower[1] = foot[1];
    sf->upper[0] = foot[0] + 0.5 * up[0]; sf->upper[1] = foot[1] + 0.5 * up[1];
    sf->length0 = 0.5;
    spring_damper *sr = &m->susp[RC_REAR];
    sr->body_upper = RC_BODY_FRAME;
    sr->body_lower = RC_BODY_SWINGARM;
    to_local(m, RC_BODY_FRAME, v->rear.upper_mount, sr->upper);
    to_local(m, RC_BODY_SWINGARM, v->rear.lower_mount, sr->lower);
    sr->length0 = hypot(v->rear.upper_mount.x - v->rear.lower_mount.x,
                        v->rear.upper_mount.z - v->rear.lower_mount.z);
    if (v->rear.separate_damper) {
        sr->separate_damper = true;
        to_local(m, RC_BODY_FRAME, v->rear.damper_upper_mount, sr->damper_upper);
        to_local(m, RC_BODY_SWINGARM, v->rear.damper_lower_mount, sr->damper_lower);
    }
    to_local(m, RC_BODY_FRAME, v->aero.centre_of_pressure, m->cp);

}

/* The model of v in m (all zero but its cache slot, empty). */
static rc_status model_setup(rc_model *m, const rc_vehicle *v)
{
    m->v = *v;
    v = &m->v;
    m->g = G_ACCEL;
    double up[2] = { -sin(v->caster), cos(v->caster) }; /* along the steering axis, upwards */
    setup_joints(m, up);
    setup_bodies(m);
    setup_suspension_mounts(m, up);
    setup_masks(m);
    atomic_init(&m->cache, NULL);
    rc_status st = setup_spring(&m->susp[RC_FRONT], &v->front);
    if (st == RC_OK) st = setup_spring(&m->susp[RC_REAR], &v->rear);
    return st;
}

static void free_curves(rc_model *m)
{
    for (int i = 0; i < 2; i++)
        if (m->susp[i].curve) gsl_interp_free(m->susp[i].curve);
}

rc_status rc_model_create(const rc_vehicle *v, rc_model **out)
{
    *out = NULL;
    rc_model *m = calloc(1, sizeof *m);
    if (!m) return RC_ERR_NOMEM;
    rc_status st = model_setup(m, v);
    if (st != RC_OK) { rc_model_destroy(m); return st; }
    *out = m;
    return RC_OK;
}

rc_status rc_model_renew(rc_model *m, const rc_vehicle *v)
{
    rc_model_cache *c = rc_model_cache_take(m);
    free_curves(m);
    memset(m, 0, sizeof *m); /* as rc_model_create's calloc */
    rc_status st = model_setup(m, v);
    if (c) {
        c->forget(c);
        rc_model_cache_put(m, c);
    }
    return st;
}

void rc_model_destroy(rc_model *m)
{
    if (!m) return;
    free_curves(m);
    rc_model_cache *c = atomic_load(&m->cache);
    if (c) c->destroy(c);
    free(m);
}

void rc_model_pose(const rc_model *m, rc_body_id b, const double *q, double *tx, double *tz, double *angle)
{
    kin k;
    kinematics(m, q, NULL, &k);
    double r[2];
    rot(k.cb[b], k.sb[b], m->origin[b], r);
    *tx = k.o[b][0] - r[0];
    *tz = k.o[b][1] - r[1];
    *angle = k.beta[b];
}
