/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "ridecomfort/vehicle.h"

#include <stddef.h>
#include <string.h>

const char *rc_body_name(rc_body_id b)
{
    static const char *const names[RC_NBODY] = {
        "frame", "swingarm", "fork", "rear_wheel", "front_wheel"
    };
    return (b >= 0 && b < RC_NBODY) ? names[b] : "?";
}

rc_vec2 rc_vehicle_front_axle(const rc_vehicle *v)
{
    rc_vec2 a = { v->wheelbase, v->front_wheel.radius };
    return a;
}

int rc_vehicle_find_point(const rc_vehicle *v, const char *name)
{
    for (int i = 0; i < v->n_points; i++)
        if (strcmp(v->points[i].name, name) == 0) return i;
    return -1;
}

bool rc_vehicle_set(rc_vehicle *v, const char *path, double value)
{
    static const struct { const char *path; size_t offset; } keys[] = {
        { "suspension.front.stiffness", offsetof(rc_vehicle, front.stiffness) },
        { "suspension.front.damping", offsetof(rc_vehicle, front.damping) },
        { "suspension.front.preload", offsetof(rc_vehicle, front.preload) },
        { "suspension.rear.stiffness", offsetof(rc_vehicle, rear.stiffness) },
        { "suspension.rear.damping", offsetof(rc_vehicle, rear.damping) },
        { "suspension.rear.preload", offsetof(rc_vehicle, rear.preload) },
        { "tyres.front.radial_stiffness", offsetof(rc_vehicle, front_tyre.radial_stiffness) },
        { "tyres.rear.radial_stiffness", offsetof(rc_vehicle, rear_tyre.radial_stiffness) },
        { "tyres.front.radial_damping", offsetof(rc_vehicle, front_tyre.radial_damping) },
        { "tyres.rear.radial_damping", offsetof(rc_vehicle, rear_tyre.radial_damping) },
        { "bodies.rider.mass", offsetof(rc_vehicle, rider.mass) },
    };
    for (size_t i = 0; i < sizeof keys / sizeof *keys; i++)
        if (!strcmp(keys[i].path, path)) {
            double *x = (double *)((char *)v + keys[i].offset);
            *x = value;
            return true;
        }
    return false;
}
