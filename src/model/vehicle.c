/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "ridecomfort/vehicle.h"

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
