/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_VEHICLE_H
#define RIDECOMFORT_VEHICLE_H

#include <stdbool.h>
#include "ridecomfort/vec.h"
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

/* Vehicle description in the design configuration: x forward from the rear
 * contact point, z up from the road, both tyres touching the road undeformed,
 * both suspensions fully extended (travel 0). SI units, angles in radians. */

#define RC_MAX_CURVE 32
#define RC_MAX_POINTS 8
#define RC_NAME_LEN 64

/// A rigid body.
typedef struct {
    double mass;        ///< kg
    rc_vec2 com;        ///< m, centre of mass
    double inertia;     ///< kg m^2, pitch inertia about the centre of mass
} rc_body;

/// A wheel.
typedef struct {
    double radius;       ///< m, unloaded
    double mass;         ///< kg, centre of mass at the axle
    double spin_inertia; ///< kg m^2, about the axle
} rc_wheel;

/// A suspension (spring, damper and stops).
typedef struct {
    double stiffness;        ///< N/m along the element (linear spring)
    double preload;          ///< N at full extension (travel 0)
    int n_curve;             ///< > 0: progressive spring, force(travel) table
    double curve_travel[RC_MAX_CURVE]; ///< m, increasing, first 0
    double curve_force[RC_MAX_CURVE];  ///< N, increasing
    double damping;          ///< N s/m along the element, mean of bump and rebound (the linear model's)
    /* optional non-linear damper and friction, used by the time-domain simulation only
     * (rc_state.nonlinear); a file without them has bump = rebound = 0 (meaning: damping both ways),
     * no knee, no friction; the curve is scaled by damping / mean(bump, rebound) */
    /// N s/m below the knee, compression and extension
    ///@{
    double damping_bump, damping_rebound;
    ///@}
    double knee_velocity;                           ///< m/s, 0: no knee (one slope each way)
    /// N s/m beyond the knee
    ///@{
    double damping_bump_high, damping_rebound_high;
    ///@}
    double friction;                                ///< N, Coulomb friction force (0: none)
    double friction_velocity;                       ///< m/s, smoothing: F = friction tanh(v / friction_velocity)
    double stroke;           ///< m, travel at which the bump stop engages
    double bumper_stiffness; ///< N/m, bump stop and top-out stop
    rc_vec2 upper_mount;     ///< m, on the frame (rear only)
    rc_vec2 lower_mount;     ///< m, on the swingarm (rear only)
    bool separate_damper;    ///< rear only: damper on its own mounts
    /// m, frame and swingarm
    ///@{
    rc_vec2 damper_upper_mount, damper_lower_mount;
    ///@}
} rc_suspension;

/// A tyre.
typedef struct {
    double radial_stiffness;   ///< N/m
    double radial_damping;     ///< N s/m
    double slip_stiffness;     ///< N per unit longitudinal slip
    double rolling_resistance; ///< dimensionless coefficient
} rc_tyre;

/// Aerodynamic forces.
typedef struct {
    double air_density;  ///< kg/m^3
    double drag_area;    ///< m^2, Cd*A
    double lift_area;    ///< m^2, Cl*A, positive upwards
    rc_vec2 centre_of_pressure; ///< m, on the frame
} rc_aero;

typedef enum { RC_BODY_FRAME, RC_BODY_SWINGARM, RC_BODY_FORK,
               RC_BODY_REAR_WHEEL, RC_BODY_FRONT_WHEEL, RC_NBODY } rc_body_id;

/// A point where comfort is evaluated.
typedef struct {
    char name[RC_NAME_LEN];   ///< point name
    rc_body_id body;          ///< body the point is fixed to
    rc_vec2 position;    ///< m, design configuration
} rc_comfort_point;

/// The vehicle parameters.
typedef struct {
    char name[128];           ///< vehicle name
    char based_on[256];  ///< the file this one extends (as written), or empty
    /* geometry */
    double wheelbase;    ///< m
    double caster;       ///< rad, steering axis from vertical
    double fork_offset;  ///< m, front axle ahead of the steering axis
    rc_vec2 swingarm_pivot; ///< m, on the frame
    /* bodies */
    /// the rigid bodies
    ///@{
    rc_body frame, rider, swingarm, fork;
    ///@}
    /// the wheels
    ///@{
    rc_wheel front_wheel, rear_wheel;
    ///@}
    /// fork and rear shock
    ///@{
    rc_suspension front, rear;
    ///@}
    /// the tyres
    ///@{
    rc_tyre front_tyre, rear_tyre;
    ///@}
    rc_aero aero;             ///< aerodynamics
    bool drive_reaction_on_frame; ///< false: on the swingarm (scooter engine unit)
    int n_points;             ///< entries of points
    rc_comfort_point points[RC_MAX_POINTS]; ///< points where comfort is evaluated
} rc_vehicle;

/// Name of a body as used in vehicle files ("frame", "swingarm", ...).
RC_API const char *rc_body_name(rc_body_id b);

/// Design position of the front axle (m): (wheelbase, front radius).
RC_API rc_vec2 rc_vehicle_front_axle(const rc_vehicle *v);

/// Index of the comfort point with this name, or -1.
RC_API int rc_vehicle_find_point(const rc_vehicle *v, const char *name);

RC_END_DECLS

#endif
