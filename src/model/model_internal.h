/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Model functions shared inside src/model, not part of the public API. */
#ifndef RC_MODEL_INTERNAL_H
#define RC_MODEL_INTERNAL_H

#include "ridecomfort/model.h"

/* rc_model_residual (no accelerations) and the radial tyre loads of
 * rc_model_forces from one evaluation of the kinematics and forces: the same
 * operations as the two calls, so the same bits, at half the cost. */
void rc_model_residual_loads(const rc_model *m, const rc_state *s, double *r, double load[2]);

/* A suspension element's length, unit direction (upper minus lower) and
 * gradient d(length)/dq. */
typedef struct {
    double l, e[2], dl[RC_NQ];
} rc_kin_element;

/* Kinematics of the bodies at one state, and what the forces take from the
 * positions alone (model.c). */
typedef struct rc_kin {
    double o[RC_NBODY][2];          /* origin, world */
    double beta[RC_NBODY];          /* angle */
    double cb[RC_NBODY], sb[RC_NBODY]; /* its cosine and sine */
    double Jo[RC_NBODY][2][RC_NQ];
    double Jb[RC_NBODY][RC_NQ];
    double omega[RC_NBODY];         /* angular velocity */
    double vo[RC_NBODY][2];         /* origin velocity */
    double ao[RC_NBODY][2];         /* origin acceleration with qdd = 0 */
    double r[RC_NBODY][2], pr[RC_NBODY][2];   /* joint point from the parent's origin, its quarter turn */
    double rd[RC_NBODY][2], prd[RC_NBODY][2]; /* prismatic: the world direction, its quarter turn */
    double Jcom[RC_NBODY][2][RC_NQ]; /* Jacobians of the centres of mass */
    double Qg[RC_NQ];                /* generalised forces of gravity */
    double Qgb[RC_NBODY][RC_NQ];     /* each body's term of Qg */
    rc_kin_element el[4];            /* front spring, its damper line, rear spring, its damper line */
    double Jcp[2][RC_NQ];            /* Jacobian of the aerodynamic centre */
    unsigned long stamp;             /* rc_model_kin_positions' stamp of these positions, 0: none */
    /* as rc_model_kin_update's scratch: equal to the kinematics stamped synced
     * but for the bodies of dirty_full and dirty_moved (0: unknown) */
    unsigned long synced;
    unsigned dirty_full, dirty_moved;
} rc_kin;

/* The kinematics of the coordinates q alone (positions, angles, Jacobians)
 * and the force geometry, for evaluations that change only the rates (the
 * rate terms of a linearisation). */
void rc_model_kin_positions(const rc_model *m, const double *q, rc_kin *k);
/* The partial sums of a residual evaluation: h before each body's term
 * (and after the last), Q before each force stage (suspension front, rear,
 * tyre front, rear, aerodynamics, drive torque; and after the last), and
 * the stages' outputs. */
#define RC_EVAL_STAGES 6
typedef struct {
    double h[RC_NBODY + 1][RC_NQ];
    double Q[RC_EVAL_STAGES + 1][RC_NQ];
    rc_forces fo;
} rc_eval_sums;

/* Inputs of rc_model_residual_loads_one: a rate qd[c] (0 .. RC_NQ-1), a
 * road input (height or rate) of the front or rear wheel, the drive torque. */
enum { RC_IN_ROAD_FRONT = RC_NQ, RC_IN_ROAD_REAR, RC_IN_TORQUE };

/* rc_model_residual_loads at s, whose q is the one of k: the same bits, the
 * kinematics of the positions not done again (k's rate fields are scratch). */
void rc_model_residual_loads_kin(const rc_model *m, const rc_state *s, rc_kin *k, double *r, double load[2]);

/* rc_model_residual_loads_kin, its partial sums recorded in rec. */
void rc_model_residual_loads_rec(const rc_model *m, const rc_state *s, rc_kin *k, rc_eval_sums *rec, double *r,
                                 double load[2]);
/* rc_model_residual_loads_kin at s, which differs from the state from was
 * recorded at (on kinematics of the same bits as k) in input in alone: the
 * sums before the first term that reads it taken from from; the same bits. */
void rc_model_residual_loads_one(const rc_model *m, const rc_state *s, rc_kin *k, const rc_eval_sums *from, int in,
                                 double *r, double load[2]);

/* k = base (rc_model_kin_positions at q but for coordinate c) at q: only
 * what coordinate c changes recomputed, the same bits as
 * rc_model_kin_positions at q. k is scratch whose synced field must be 0 at
 * its first use; later calls on the same base restore only what the previous
 * one changed. */
void rc_model_kin_update(const rc_model *m, const double *q, int c, const rc_kin *base, rc_kin *k);
/* The residual (no accelerations) and rc_model_forces at s, whose q is the
 * one of k: the same bits as the two calls (k's rate fields are scratch). */
void rc_model_residual_forces_kin(const rc_model *m, const rc_state *s, rc_kin *k, double *r, rc_forces *fo);
/* rc_model_mass_matrix and rc_model_point at the q of k. */
void rc_model_mass_matrix_kin(const rc_model *m, const rc_kin *k, double *M);
void rc_model_point_kin(const rc_model *m, const rc_kin *k, rc_body_id b, rc_vec2 design, double pos[2], double *J);

/* Scratch memory a solver keeps with a model between calls (the trim's GSL
 * solver): one slot, thread-safe. take: the kept one or NULL (then the
 * caller makes its own); put: kept, or destroyed when the slot is taken
 * meanwhile (another thread) or at rc_model_destroy. */
typedef struct rc_model_cache {
    void (*destroy)(struct rc_model_cache *c);
    void (*forget)(struct rc_model_cache *c); /* the model is made again (rc_model_renew): drop what it kept of it */
} rc_model_cache;
rc_model_cache *rc_model_cache_take(const rc_model *m);
void rc_model_cache_put(const rc_model *m, rc_model_cache *c);

#endif
