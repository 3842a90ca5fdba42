/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Trim: steady straight running at constant speed, all accelerations zero.
 * Unknowns: heave, pitch, swingarm angle, fork travel, both spin rates and
 * the drive torque; GSL's scaled hybrid (Powell) solver. */
#include "ridecomfort/trim.h"

#include "gsl_errors.h"
#include "model_internal.h"

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multiroots.h>
#include <gsl/gsl_vector.h>

enum { U_Z, U_PITCH, U_SWINGARM, U_FORK, U_RSPIN, U_FSPIN, U_TORQUE, NU };

/* find_structure's kinematics: at the coordinates key of a guess and at
 * its 8 coordinate differences, kept with the model (a design's later trims
 * start from its first trim's coordinates), and at the coordinate
 * differences of GSL's first Jacobian. */
typedef struct {
    bool have, diffs;       /* diffs: diff holds the differences about key */
    double key[U_FORK + 1];
    rc_kin base, diff[U_FORK + 1][2];
    /* the base with one coordinate unknown at fd_x (GSL's difference columns) */
    bool fd_have[U_FORK + 1];
    double fd_x[U_FORK + 1];
    rc_kin fd[U_FORK + 1];
} structure_kin;

/* Which unknowns and equations a solve keeps (find_structure's). */
typedef struct {
    int unknown[NU], nu;    /* active unknowns */
    int equation[RC_NQ], ne;/* active equations */
} trim_structure;

/* Unknowns or equations that are structurally absent (a wheel with zero slip
 * stiffness has no defined spin rate; without longitudinal forces the surge
 * equation is identically zero) are left out, so the solved system is square. */
typedef struct {
    const rc_model *m;
    double speed;
    double full[NU];        /* all unknowns; inactive ones keep their guess */
    trim_structure st;      /* the active unknowns and equations */
    bool have_base;         /* base: the kinematics of the coordinates of base_u */
    double base_u[NU];
    rc_kin base, scratch;
    bool have_sums;         /* sums: the evaluation at sums_u, its residual sums_r */
    double sums_u[NU], sums_r[RC_NQ];
    rc_eval_sums sums;
    structure_kin *sk;      /* the kept kinematics of the solve's guess */
} trim_ctx;

/* The coordinate of each unknown; -1: a rate or the torque, which move no body. */
static const int coord_of[NU] = { RC_Q_Z, RC_Q_PITCH, RC_Q_SWINGARM, RC_Q_FORK, -1, -1, -1 };

/* The input of rc_model_residual_loads_one of each unknown; -1: a coordinate. */
static const int input_of[NU] = { -1, -1, -1, -1, RC_Q_REAR_SPIN, RC_Q_FRONT_SPIN, RC_IN_TORQUE };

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

static bool same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* sk's slot for the base with coordinate unknown j at x, when the base is
 * sk's: *hit when it holds them. NULL: another base. */
static rc_kin *fd_slot(trim_ctx *c, int j, double x, bool *hit)
{
    structure_kin *sk = c->sk;
    if (!sk || !sk->have || sk->base.stamp != c->base.stamp) return NULL;
    *hit = sk->fd_have[j] && same_bits(sk->fd_x[j], x);
    sk->fd_have[j] = true;
    sk->fd_x[j] = x;
    return &sk->fd[j];
}

/* The kinematics of the coordinates of u (state s): the base's when u has
 * its coordinates, the base's with one coordinate recomputed when it differs
 * in one, else made again as the new base. The same bits every way. */
static rc_kin *kin_at(trim_ctx *c, const double *u, const rc_state *s)
{
    int moved = -1, n = 0;
    for (int j = 0; j < NU && c->have_base; j++)
        if (coord_of[j] >= 0 && !same_bits(u[j], c->base_u[j])) { moved = j; n++; }
    if (!c->have_base || n > 1) {
        rc_model_kin_positions(c->m, s->q, &c->base);
        memcpy(c->base_u, u, sizeof c->base_u);
        c->have_base = true;
        return &c->base;
    }
    if (n == 0) return &c->base;
    bool hit = false;
    rc_kin *k = fd_slot(c, moved, u[moved], &hit);
    if (hit) return k;
    if (!k) k = &c->scratch;
    rc_model_kin_update(c->m, s->q, coord_of[moved], &c->base, k);
    return k;
}

/* The unknown in which u differs from sums_u: -1 none, -2 a coordinate, more
 * than one or no sums. */
static int sums_diff(const trim_ctx *c, const double *u)
{
    if (!c->have_sums) return -2;
    int d = -1;
    for (int j = 0; j < NU; j++)
        if (!same_bits(u[j], c->sums_u[j])) {
            if (d != -1 || input_of[j] < 0) return -2;
            d = j;
        }
    return d;
}

/* rc_model_residual (no accelerations) at the unknowns u, the same bits:
 * at sums_u the kept residual, in one rate or the torque from sums. */
static void residual_at(trim_ctx *c, const double *u, double r[RC_NQ])
{
    int d = sums_diff(c, u);
    if (d == -1) {
        memcpy(r, c->sums_r, sizeof c->sums_r);
        return;
    }
    rc_state s;
    unpack_full(c, u, &s);
    double load[2];
    rc_kin *k = kin_at(c, u, &s);
    if (d >= 0) rc_model_residual_loads_one(c->m, &s, k, &c->sums, input_of[d], r, load);
    else rc_model_residual_loads_kin(c->m, &s, k, r, load);
}

/* The evaluation at the guess c->full, kept for residual_at. */
static void record_guess(trim_ctx *c)
{
    rc_state s;
    unpack_full(c, c->full, &s);
    double load[2];
    rc_model_residual_loads_rec(c->m, &s, kin_at(c, c->full, &s), &c->sums, c->sums_r, load);
    memcpy(c->sums_u, c->full, sizeof c->sums_u);
    c->have_sums = true;
}

static int residual(const gsl_vector *x, void *params, gsl_vector *f)
{
    trim_ctx *c = params;
    double u[NU], r[RC_NQ];
    memcpy(u, c->full, sizeof u);
    for (int i = 0; i < c->st.nu; i++) u[c->st.unknown[i]] = x->data[(size_t)i * x->stride];
    residual_at(c, u, r);
    for (int i = 0; i < c->st.ne; i++) {
        double ri = r[c->st.equation[i]];
        if (!isfinite(ri)) return GSL_EBADFUNC;
        f->data[(size_t)i * f->stride] = ri;
    }
    return GSL_SUCCESS;
}

/* Whether sk holds the kinematics of the coordinates of u. */
static bool structure_kin_hit(const structure_kin *sk, const double *u)
{
    if (!sk->have) return false;
    for (int j = 0; j <= U_FORK; j++)
        if (!same_bits(u[j], sk->key[j])) return false;
    return true;
}

/* The base kinematics of the guess, from sk when it holds them, else made
 * and kept in sk. */
static void guess_kin(trim_ctx *c, structure_kin *sk, bool hit)
{
    if (hit) {
        c->base = sk->base;
        memcpy(c->base_u, c->full, sizeof c->base_u);
        c->have_base = true;
        return;
    }
    rc_state s0;
    unpack_full(c, c->full, &s0);
    kin_at(c, c->full, &s0);
    sk->base = c->base;
    memcpy(sk->key, c->full, sizeof sk->key);
    sk->have = true;
    sk->diffs = false;
    memset(sk->fd_have, 0, sizeof sk->fd_have);
}

/* The guess's kinematics (sk's when hit) and its evaluation, recorded: the
 * base for the differences and the solver's first evaluation. */
static void guess_eval(trim_ctx *c, structure_kin *sk, bool hit)
{
    if (!hit) sk->have = false;
    guess_kin(c, sk, hit);
    record_guess(c);
}

/* The residual at u, which differs from the guess in coordinate unknown j
 * (side 0: +h, 1: -h): on sk's kinematics, made from the guess's unless hit. */
static void coord_diff_residual(trim_ctx *c, structure_kin *sk, bool hit, const double *u, int j, int side,
                                double r[RC_NQ])
{
    rc_state s;
    unpack_full(c, u, &s);
    rc_kin *k = &sk->diff[j][side];
    if (!hit) rc_model_kin_update(c->m, s.q, coord_of[j], &c->base, k);
    double load[2];
    rc_model_residual_loads_kin(c->m, &s, k, r, load);
}

/* Mark unknowns no equation depends on and equations no unknown enters
 * (exact zeros of a central-difference Jacobian at the guess). */
static void find_structure(trim_ctx *c, structure_kin *sk)
{
    double J[RC_NQ][NU];
    bool hit = structure_kin_hit(sk, c->full) && sk->diffs;
    guess_eval(c, sk, hit);
    sk->diffs = true;
    for (int j = 0; j < NU; j++) {
        double u[NU], rp[RC_NQ], rm[RC_NQ];
        double h = 1e-6 * fmax(1.0, fabs(c->full[j]));
        memcpy(u, c->full, sizeof u);
        u[j] += h;
        if (coord_of[j] >= 0) coord_diff_residual(c, sk, hit, u, j, 0, rp);
        else residual_at(c, u, rp);
        u[j] -= 2 * h;
        if (coord_of[j] >= 0) coord_diff_residual(c, sk, hit, u, j, 1, rm);
        else residual_at(c, u, rm);
        for (int i = 0; i < RC_NQ; i++) J[i][j] = rp[i] - rm[i];
    }
    c->st.nu = c->st.ne = 0;
    for (int j = 0; j < NU; j++) {
        int any = 0;
        for (int i = 0; i < RC_NQ; i++) any |= J[i][j] != 0;
        if (any) c->st.unknown[c->st.nu++] = j;
    }
    for (int i = 0; i < RC_NQ; i++) {
        int any = 0;
        for (int j = 0; j < NU; j++) any |= J[i][j] != 0;
        if (any) c->st.equation[c->st.ne++] = i;
    }
}

static double max_abs(const gsl_vector *f)
{
    double mx = 0;
    for (size_t i = 0; i < f->size; i++) mx = fmax(mx, fabs(f->data[i * f->stride]));
    return mx;
}

/* The solver and its start vector for n unknowns, find_structure's
 * kinematics and the structure of the model's last converged solve, kept
 * with the model between solves (gsl_multiroot_fsolver_set initialises all
 * of the solver's state). */
typedef struct {
    rc_model_cache base;
    size_t n;
    gsl_multiroot_fsolver *s;
    gsl_vector *u;
    structure_kin kin;
    bool have_structure;
    trim_structure structure;
} solver_cache;

static void solver_cache_destroy(rc_model_cache *p)
{
    solver_cache *sc = (solver_cache *)p;
    gsl_multiroot_fsolver_free(sc->s);
    gsl_vector_free(sc->u);
    free(sc);
}

/* Nothing kept of a model: no kinematics, no structure (the solver stays). */
static void solver_cache_forget(rc_model_cache *p)
{
    solver_cache *sc = (solver_cache *)p;
    sc->kin.have = sc->kin.diffs = false;
    sc->have_structure = false;
    for (int j = 0; j <= U_FORK; j++)
        sc->kin.diff[j][0].synced = sc->kin.diff[j][1].synced = sc->kin.fd[j].synced = 0;
}

/* The model's kept cache, or a new one; NULL: no memory. */
static solver_cache *cache_take(const rc_model *m)
{
    solver_cache *sc = (solver_cache *)rc_model_cache_take(m);
    if (sc) return sc;
    sc = malloc(sizeof *sc); /* not calloc: the kinematics are written before read */
    if (!sc) return NULL;
    sc->base.destroy = solver_cache_destroy;
    sc->base.forget = solver_cache_forget;
    sc->n = 0;
    sc->s = NULL;
    sc->u = NULL;
    solver_cache_forget(&sc->base);
    return sc;
}

/* sc's solver and start vector for n unknowns, made when they are for
 * another n; false: no memory. */
static bool solver_for(solver_cache *sc, size_t n)
{
    if (sc->s && sc->u && sc->n == n) return true;
    gsl_multiroot_fsolver_free(sc->s);
    gsl_vector_free(sc->u);
    sc->n = n;
    sc->u = gsl_vector_calloc(n);
    sc->s = gsl_multiroot_fsolver_alloc(gsl_multiroot_fsolver_hybrids, n);
    return sc->u && sc->s;
}

/* The iterations of a solve of c's n unknowns from c->full with sc's solver. */
static int iterate(trim_ctx *c, solver_cache *sc, size_t n, double tol, int *iters)
{
    gsl_multiroot_function fn = { residual, n, c };
    gsl_vector *u = sc->u;
    gsl_multiroot_fsolver *s = sc->s;
    for (int i = 0; i < c->st.nu; i++) gsl_vector_set(u, (size_t)i, c->full[c->st.unknown[i]]);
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
        for (int i = 0; i < c->st.nu; i++) c->full[c->st.unknown[i]] = gsl_vector_get(s->x, (size_t)i);
    *iters = it;
    return ok ? GSL_SUCCESS : GSL_EMAXITER;
}

/* The kept structure of the model's last converged solve in c, with the
 * evaluation at the guess that find_structure records (the same bits). */
static void kept_structure(trim_ctx *c, solver_cache *sc)
{
    guess_eval(c, &sc->kin, structure_kin_hit(&sc->kin, c->full));
    c->st = sc->structure;
}

/* One solve from the initial guess in c->full. A guess from an earlier
 * trim (from_trim) takes the structure of the model's last converged solve:
 * which unknowns and equations are absent follows from the vehicle (a tyre
 * without slip stiffness, no longitudinal force), not from the speed or
 * the trim it starts from. */
static int solve_from(trim_ctx *c, double tol, bool from_trim, int *iters)
{
    solver_cache *sc = cache_take(c->m);
    if (!sc) return GSL_ENOMEM;
    c->sk = &sc->kin;
    bool kept = from_trim && sc->have_structure;
    if (kept) kept_structure(c, sc);
    else find_structure(c, &sc->kin);
    int status = c->st.nu != c->st.ne || c->st.nu == 0 ? GSL_EINVAL : GSL_SUCCESS;
    const size_t n = (size_t)c->st.nu;
    if (status == GSL_SUCCESS && !solver_for(sc, n)) status = GSL_ENOMEM;
    if (status == GSL_SUCCESS) status = iterate(c, sc, n, tol, iters);
    if (status == GSL_SUCCESS && !kept) {
        sc->structure = c->st;
        sc->have_structure = true;
    }
    c->sk = NULL;
    rc_model_cache_put(c->m, &sc->base);
    return status;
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
                 speed, c->st.nu, c->st.ne);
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
    rc_gsl_errors_off();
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
        status = solve_from(&c, tol, true, &iters);
        found = status == GSL_SUCCESS;
        square |= status != GSL_EINVAL;
    }
    for (size_t i = 0; i < sizeof sinks / sizeof *sinks && !found && status != GSL_ENOMEM; i++) {
        sunk_guess(&c, sinks[i]);
        status = solve_from(&c, tol, false, &iters);
        found = status == GSL_SUCCESS;
        square |= status != GSL_EINVAL;
    }
    if (status == GSL_ENOMEM) return RC_ERR_NOMEM;
    if (!found) {
        no_trim_failure(m, speed, &c, square, out);
        return RC_ERR_NO_TRIM;
    }
    unpack_full(&c, c.full, &out->state);
    out->iterations = iters;
    /* residual, forces and contact points from one kinematics (the same bits
     * as rc_model_residual, rc_model_forces and rc_model_point) */
    double r[RC_NQ];
    rc_kin *k = kin_at(&c, c.full, &out->state);
    rc_model_residual_forces_kin(m, &out->state, k, r, &out->forces);
    for (int i = 0; i < RC_NQ; i++) out->residual = fmax(out->residual, fabs(r[i]));
    double pf[2], pr[2];
    rc_vec2 fa = rc_vehicle_front_axle(v), ra = { 0, v->rear_wheel.radius };
    rc_model_point_kin(m, k, RC_BODY_FRONT_WHEEL, fa, pf, NULL);
    rc_model_point_kin(m, k, RC_BODY_REAR_WHEEL, ra, pr, NULL);
    out->wheelbase = pf[0] - pr[0];
    return check_contacts(v, speed, out);
}
