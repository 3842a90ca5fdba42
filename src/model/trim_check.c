/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Why a trim fails, found without the solver: the static load on each spring
 * against what it holds at its stroke, each tyre's static deflection against
 * its radius, and the tyre loads at speed. Statics of the design configuration
 * (vehicle.h): x forward from the rear contact, z up, suspensions extended. */
#include "ridecomfort/trim.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define G 9.80665

static const char *const end_name[2] = { "front", "rear" };

/* Spring force at travel c: preload + k c, or the curve (linear beyond its ends). */
static double spring_at(const rc_suspension *p, double c)
{
    if (p->n_curve < 2) return p->preload + p->stiffness * c;
    int n = p->n_curve, i = 1;
    while (i < n - 1 && p->curve_travel[i] < c) i++;
    double t0 = p->curve_travel[i - 1], t1 = p->curve_travel[i];
    return p->curve_force[i - 1] + (p->curve_force[i] - p->curve_force[i - 1]) * (c - t0) / (t1 - t0);
}

/* Travel at which the spring carries force F (the linear spring's or the curve's inverse). */
static double travel_for(const rc_suspension *p, double F)
{
    if (p->n_curve < 2) return (F - p->preload) / p->stiffness;
    int n = p->n_curve, i = 1;
    while (i < n - 1 && p->curve_force[i] < F) i++;
    double f0 = p->curve_force[i - 1], f1 = p->curve_force[i];
    return p->curve_travel[i - 1] + (p->curve_travel[i] - p->curve_travel[i - 1]) * (F - f0) / (f1 - f0);
}

/* Tyre loads at speed (N): weights, aerodynamic lift at the centre of pressure,
 * drag at its height (the thrust at the rear contact balancing it). */
static void tyre_loads(const rc_vehicle *v, double speed, double load[2])
{
    const rc_body *b[] = { &v->frame, &v->rider, &v->swingarm, &v->fork };
    rc_vec2 fa = rc_vehicle_front_axle(v);
    double mass = v->front_wheel.mass + v->rear_wheel.mass, mx = v->front_wheel.mass * fa.x;
    for (int i = 0; i < 4; i++) {
        mass += b[i]->mass;
        mx += b[i]->mass * b[i]->com.x;
    }
    double q = 0.5 * v->aero.air_density * speed * speed;
    double lift = q * v->aero.lift_area, drag = q * v->aero.drag_area;
    rc_vec2 cp = v->aero.centre_of_pressure;
    /* moments about the rear contact point, nose-up positive */
    load[0] = (G * mx - lift * cp.x - drag * cp.z) / v->wheelbase;
    load[1] = G * mass - lift - load[0];
}

/* Force each spring must carry at rest (N, along the element). */
static void spring_loads(const rc_vehicle *v, const double load[2], double F[2])
{
    /* front: the sprung part of the front load, along the steering axis */
    F[0] = (load[0] - G * (v->front_wheel.mass + v->fork.mass)) * cos(v->caster);
    /* rear: moments about the swingarm pivot of the tyre load, the wheel's and the
     * swingarm's weights, and the spring pushing its lower mount away from the upper */
    const rc_suspension *r = &v->rear;
    rc_vec2 P = v->swingarm_pivot, L = r->lower_mount;
    double ux = L.x - r->upper_mount.x, uz = L.z - r->upper_mount.z, len = hypot(ux, uz);
    double arm = ((L.x - P.x) * uz - (L.z - P.z) * ux) / len;
    double moment = -P.x * load[1] + P.x * G * v->rear_wheel.mass - (v->swingarm.com.x - P.x) * G * v->swingarm.mass;
    F[1] = fabs(arm) > 1e-9 ? fabs(moment / arm) : 0;
}

void rc_trim_static_check(const rc_model *m, double speed, rc_trim_failure *f, char *msg, size_t n)
{
    const rc_vehicle *v = rc_model_vehicle(m);
    memset(f, 0, sizeof *f);
    f->end = -1;
    if (msg && n) msg[0] = 0;
    double rest[2], F[2], load[2];
    tyre_loads(v, 0, rest);
    spring_loads(v, rest, F);
    const rc_suspension *susp[2] = { &v->front, &v->rear };
    const rc_tyre *tyre[2] = { &v->front_tyre, &v->rear_tyre };
    const rc_wheel *wheel[2] = { &v->front_wheel, &v->rear_wheel };
    for (int e = 0; e < 2; e++) {
        double held = spring_at(susp[e], susp[e]->stroke);
        if (F[e] > held) {
            *f = (rc_trim_failure){ RC_TRIM_SAG_BEYOND_STROKE, e, F[e], held, travel_for(susp[e], F[e]) };
            if (msg)
                snprintf(msg, n, "static sag beyond the stroke: the %s spring must carry about %.0f N at rest and "
                         "holds %.0f N at its full stroke of %.3g m (sag about %.3g m)", end_name[e], F[e], held,
                         susp[e]->stroke, f->sag);
            return;
        }
    }
    for (int e = 0; e < 2; e++) {
        double defl = rest[e] / tyre[e]->radial_stiffness;
        if (rest[e] > 0 && defl > wheel[e]->radius) {
            *f = (rc_trim_failure){ RC_TRIM_TYRE_FLAT, e, defl, wheel[e]->radius, 0 };
            if (msg)
                snprintf(msg, n, "the %s tyre would deflect %.3g m under its static load of %.0f N, more than "
                         "the wheel radius %.3g m", end_name[e], defl, rest[e], wheel[e]->radius);
            return;
        }
    }
    tyre_loads(v, speed, load);
    for (int e = 0; e < 2; e++)
        if (!(load[e] > 0)) {
            *f = (rc_trim_failure){ RC_TRIM_TYRE_OFF, e, load[e], 0, 0 };
            if (msg)
                snprintf(msg, n, "the %s tyre is off the road at %g m/s: its load would be %.0f N (%.0f N at rest)",
                         end_name[e], speed, load[e], rest[e]);
            return;
        }
}
