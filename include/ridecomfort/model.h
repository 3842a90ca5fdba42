/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_MODEL_H
#define RIDECOMFORT_MODEL_H

#include <stdbool.h>
#include "ridecomfort/status.h"
#include "ridecomfort/vehicle.h"
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

/* Generalised coordinates of the in-plane model. Angles are counter-clockwise
 * positive seen from the right (x forward, z up), except where noted. */
enum {
    RC_Q_X,          ///< m, frame surge (cyclic)
    RC_Q_Z,          ///< m, frame heave
    RC_Q_PITCH,      ///< rad, frame pitch, nose up positive
    RC_Q_SWINGARM,   ///< rad, swingarm rotation from design, bump positive
    RC_Q_FORK,       ///< m, fork travel along the steering axis, bump positive
    RC_Q_REAR_SPIN,  ///< rad, rear wheel spin relative to the swingarm, forward positive (cyclic)
    RC_Q_FRONT_SPIN, ///< rad, front wheel spin relative to the fork, forward positive (cyclic)
    RC_NQ
};

enum { RC_FRONT = 0, RC_REAR = 1 };

typedef struct rc_model rc_model;

/// Inputs of one evaluation: coordinates, rates, road and drive torque.
typedef struct {
    double q[RC_NQ];      ///< coordinates, units above
    double qd[RC_NQ];     ///< rates
    double road[2];       ///< m, road elevation under the front and rear contact
    double road_rate[2];  ///< m/s
    double drive_torque;  ///< N m on the rear wheel, forward positive
    bool nonlinear;       ///< false (trim, linearisation): dampers at the mean of bump and
                          ///< rebound, no friction; true (simulation): the full damper curves
} rc_state;

/// Kinematics of one body at a state: mass data and Jacobians.
typedef struct {
    double mass;          ///< kg
    double inertia;       ///< kg m^2 about the centre of mass
    double com[2];        ///< m, world x, z
    double J_com[2][RC_NQ];  ///< d(com)/dq, m per coordinate unit
    double J_angle[RC_NQ];   ///< d(angle)/dq
} rc_body_kin;

/// Forces at a state, for reports and checks.
typedef struct {
    double tyre_load[2];      ///< N, radial tyre force front, rear
    double tyre_deflection[2]; ///< m
    double tyre_long[2];      ///< N, longitudinal tyre force, forward positive
    double travel[2];         ///< m, fork and shock travel (bump positive)
    double spring_force[2];   ///< N, spring + bumper force front, rear
    /// N
    ///@{
    double drag, lift;
    ///@}
} rc_forces;

/// Build the model of a validated vehicle. Errors: RC_ERR_NOMEM.
RC_API rc_status rc_model_create(const rc_vehicle *v, rc_model **out);
/// Free a model; accepts NULL.
RC_API void rc_model_destroy(rc_model *m);
/// The vehicle the model was built from (borrowed).
RC_API const rc_vehicle *rc_model_vehicle(const rc_model *m);
/// Total mass in kg.
RC_API double rc_model_total_mass(const rc_model *m);

/// Name of coordinate i ("x", "z", "pitch", ...).
RC_API const char *rc_coord_name(int i);
/// True for coordinates that no force depends on (surge, wheel spins).
RC_API bool rc_coord_is_cyclic(int i);

/// Mass matrix at q, n×n row-major (kg, kg m, kg m^2).
RC_API void rc_model_mass_matrix(const rc_model *m, const double *q, double *M);
/// Residual of the equations of motion: r = M(q) qdd + h(q, qd) - Q(state), length n.
RC_API void rc_model_residual(const rc_model *m, const rc_state *s, const double *qdd, double *r);
/// Body kinematics at q (all bodies, indexed by rc_body_id).
RC_API void rc_model_bodies(const rc_model *m, const double *q, rc_body_kin out[RC_NBODY]);
/// World position (m) and Jacobian d(pos)/dq (2×n row-major, may be NULL) of a
/// point given in design coordinates and attached to body b.
RC_API void rc_model_point(const rc_model *m, rc_body_id b, rc_vec2 design, const double *q,
                           double pos[2], double *J);
/// World acceleration (m/s^2, x and z) of a point given in design coordinates
/// and attached to body b, at coordinates q, rates qd and accelerations qdd.
RC_API void rc_model_point_accel(const rc_model *m, rc_body_id b, rc_vec2 design, const double *q,
                                 const double *qd, const double *qdd, double acc[2]);
/// Pose of body b at q as the rigid map from design coordinates to the
/// world: world = R(angle) design + (tx, tz), R counter-clockwise in x-z.
RC_API void rc_model_pose(const rc_model *m, rc_body_id b, const double *q, double *tx, double *tz, double *angle);
/// Accelerations qdd (length n) at a state: solves M(q) qdd = Q - h by
/// Cholesky. Errors: RC_ERR_NOT_SPD when the mass matrix is not positive definite.
RC_API rc_status rc_model_accel(const rc_model *m, const rc_state *s, double *qdd);
/// World x (m) and its rate (m/s) of the front and rear wheel centres, under which
/// the radial tyres touch the road (index RC_FRONT, RC_REAR); vx may be NULL.
RC_API void rc_model_contact_x(const rc_model *m, const double *q, const double *qd, double x[2], double vx[2]);
/// Element forces at a state.
RC_API void rc_model_forces(const rc_model *m, const rc_state *s, rc_forces *out);

RC_END_DECLS

#endif
