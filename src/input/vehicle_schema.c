/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The vehicle schema: geometry, bodies, wheels, suspensions, tyres,
 * aerodynamics, drive and comfort points, read strictly into rc_vehicle. */
#include "ridecomfort/config.h"
#include "ridecomfort/study.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "schema.h"
#include "vehicle_schema.h"

static const char *const body_keys[] = { "mass", "center_of_mass", "pitch_inertia", NULL };

static void read_body(rc_scope *parent, const char *key, rc_body *b, bool mass_positive)
{
    rc_scope s;
    rc_open_scope(parent, &s, key, true, body_keys);
    b->mass = rc_number(&s, "mass", true, 1, mass_positive ? RC_POSITIVE : RC_NONNEG, "mass in kg");
    b->com = rc_point2(&s, "center_of_mass", true, b->com);
    b->inertia = rc_number(&s, "pitch_inertia", true, 0, RC_NONNEG, "pitch inertia about the centre of mass in kg m^2");
}

static void read_wheel(rc_scope *parent, const char *key, rc_wheel *w)
{
    static const char *const keys[] = { "radius", "mass", "spin_inertia", NULL };
    rc_scope s;
    rc_open_scope(parent, &s, key, true, keys);
    w->radius = rc_number(&s, "radius", true, 0.3, RC_POSITIVE, "unloaded radius in m");
    w->mass = rc_number(&s, "mass", true, 1, RC_POSITIVE, "mass in kg");
    w->spin_inertia = rc_number(&s, "spin_inertia", true, 0.1, RC_POSITIVE, "spin inertia in kg m^2");
}

static void read_tyre(rc_scope *parent, const char *key, rc_tyre *t)
{
    static const char *const keys[] = { "radial_stiffness", "radial_damping", "slip_stiffness",
                                        "rolling_resistance", NULL };
    rc_scope s;
    rc_open_scope(parent, &s, key, true, keys);
    t->radial_stiffness = rc_number(&s, "radial_stiffness", true, 1e5, RC_POSITIVE, "radial stiffness in N/m");
    t->radial_damping = rc_number(&s, "radial_damping", false, 0, RC_NONNEG, "radial damping in N s/m");
    t->slip_stiffness = rc_number(&s, "slip_stiffness", true, 0, RC_NONNEG, "longitudinal slip stiffness in N per unit slip");
    t->rolling_resistance = rc_number(&s, "rolling_resistance", false, 0, RC_NONNEG, "rolling resistance coefficient");
}

/* Progressive spring: [[travel m, force N], ...] from travel 0, both increasing. */
static void read_curve(rc_scope *s, rc_suspension *p)
{
    char path[512], b[300];
    const rc_node *v = rc_find(s, "curve", path, sizeof path);
    if (!v) return;
    if (v->type != RC_N_SEQ || v->n < 2 || v->n > RC_MAX_CURVE) {
        rc_err(s->L, v, "%s: expected a sequence of 2 to %d [travel m, force N] pairs, found %s", path,
            RC_MAX_CURVE, v->type == RC_N_SEQ ? "a sequence of another length" : rc_describe(v, b, sizeof b));
        return;
    }
    int ok = 1;
    for (int i = 0; i < v->n; i++) {
        const rc_node *pr = v->vals[i];
        char ip[540];
        snprintf(ip, sizeof ip, "%s[%d]", path, i);
        if (pr->type != RC_N_SEQ || pr->n != 2) {
            rc_err(s->L, pr, "%s: expected a [travel m, force N] pair, found %s", ip,
                pr->type == RC_N_SEQ ? "a sequence of another length" : rc_describe(pr, b, sizeof b));
            ok = 0;
            continue;
        }
        char jp[560];
        snprintf(jp, sizeof jp, "%s[0]", ip);
        ok &= rc_number_node(s, pr->vals[0], jp, RC_NONNEG, "travel in m", &p->curve_travel[i]);
        snprintf(jp, sizeof jp, "%s[1]", ip);
        ok &= rc_number_node(s, pr->vals[1], jp, RC_NONNEG, "spring force in N", &p->curve_force[i]);
        if (ok && i == 0 && p->curve_travel[0] != 0) {
            rc_err(s->L, pr, "%s: expected the first travel to be 0 (full extension), found %s", ip, pr->vals[0]->text);
            ok = 0;
        }
        if (ok && i > 0 && !(p->curve_travel[i] > p->curve_travel[i - 1] && p->curve_force[i] > p->curve_force[i - 1])) {
            rc_err(s->L, pr, "%s: expected travel and force to increase, found [%s, %s] after [%g, %g]", ip,
                pr->vals[0]->text, pr->vals[1]->text, p->curve_travel[i - 1], p->curve_force[i - 1]);
            ok = 0;
        }
    }
    if (ok) p->n_curve = v->n;
}

/* Optional non-linear damper keys, used by the time-domain simulation only. */
#define DAMPER_KEYS "bump_damping", "rebound_damping", "knee_velocity", "bump_damping_high", \
                    "rebound_damping_high", "friction", "friction_velocity"

static void key_error(rc_scope *s, const char *key, const char *what)
{
    char path[512];
    const rc_node *v = rc_find(s, key, path, sizeof path);
    rc_err(s->L, v, "%s: %s", path, what);
}

/* damping, or bump_damping and rebound_damping (damping = their mean, the
 * linear model's); a knee with high-speed slopes; smoothed Coulomb friction. */
static void read_damper(rc_scope *s, rc_suspension *p)
{
    bool bump = rc_has(s, "bump_damping"), reb = rc_has(s, "rebound_damping");
    if (bump || reb) {
        if (!(bump && reb))
            key_error(s, bump ? "bump_damping" : "rebound_damping",
                      "expected together with its counterpart (bump_damping and rebound_damping), found it alone");
        p->damping_bump = rc_number(s, "bump_damping", bump, 0, RC_NONNEG, "compression damping in N s/m");
        p->damping_rebound = rc_number(s, "rebound_damping", reb, 0, RC_NONNEG, "rebound damping in N s/m");
        p->damping = 0.5 * (p->damping_bump + p->damping_rebound);
        /* damping beside the pair (a variant extending a linear file) must be their mean */
        if (rc_has(s, "damping")) {
            double d = rc_number(s, "damping", true, 0, RC_NONNEG, "damping coefficient in N s/m");
            if (fabs(d - p->damping) > 1e-9 * fmax(1.0, p->damping)) {
                char what[200];
                snprintf(what, sizeof what, "expected the mean of bump_damping and rebound_damping (%.6g), found %.6g",
                         p->damping, d);
                key_error(s, "damping", what);
            }
        }
    } else {
        /* bump and rebound stay 0: the model then uses `damping` both ways */
        p->damping = rc_number(s, "damping", true, 0, RC_NONNEG, "damping coefficient in N s/m");
    }
    if (rc_has(s, "knee_velocity")) {
        p->knee_velocity = rc_number(s, "knee_velocity", true, 0.1, RC_POSITIVE, "damper knee velocity in m/s");
        if (!bump) p->damping_bump = p->damping_rebound = p->damping; /* the knee needs the slopes */
        p->damping_bump_high = rc_number(s, "bump_damping_high", false, p->damping_bump, RC_NONNEG,
                                         "compression damping beyond the knee in N s/m");
        p->damping_rebound_high = rc_number(s, "rebound_damping_high", false, p->damping_rebound, RC_NONNEG,
                                            "rebound damping beyond the knee in N s/m");
    } else {
        static const char *const high[] = { "bump_damping_high", "rebound_damping_high", NULL };
        for (const char *const *k = high; *k; k++)
            if (rc_has(s, *k)) key_error(s, *k, "expected together with knee_velocity, found it alone");
    }
    p->friction = rc_number(s, "friction", false, 0, RC_NONNEG, "Coulomb friction force in N");
    p->friction_velocity = rc_number(s, "friction_velocity", false, 0.005, RC_POSITIVE,
                                     "friction smoothing velocity in m/s");
}

static void read_suspension(rc_scope *parent, const char *key, rc_suspension *p, bool rear)
{
    static const char *const front_keys[] = { "stiffness", "preload", "free_length", "installed_length",
                                              "curve", "damping", "stroke", "bumper_stiffness", DAMPER_KEYS, NULL };
    static const char *const rear_keys[] = { "stiffness", "preload", "free_length", "curve", "damping", DAMPER_KEYS,
                                             "stroke", "bumper_stiffness", "upper_mount", "lower_mount",
                                             "damper_upper_mount", "damper_lower_mount", NULL };
    rc_scope s;
    rc_open_scope(parent, &s, key, true, rear ? rear_keys : front_keys);
    if (rear) {
        p->upper_mount = rc_point2(&s, "upper_mount", true, p->upper_mount);
        p->lower_mount = rc_point2(&s, "lower_mount", true, p->lower_mount);
        bool du = rc_has(&s, "damper_upper_mount"), dl = rc_has(&s, "damper_lower_mount");
        if (du || dl) {
            p->separate_damper = true;
            p->damper_upper_mount = rc_point2(&s, "damper_upper_mount", true, p->upper_mount);
            p->damper_lower_mount = rc_point2(&s, "damper_lower_mount", true, p->lower_mount);
        }
    }
    read_curve(&s, p);
    bool curve = rc_has(&s, "curve");
    if (curve) {
        static const char *const exclusive[] = { "stiffness", "preload", "free_length", NULL };
        for (const char *const *k = exclusive; *k; k++)
            if (rc_has(&s, *k)) {
                char path[512];
                const rc_node *v = rc_find(&s, *k, path, sizeof path);
                rc_err(s.L, v, "%s: expected either a curve or a linear spring, found both (%s.curve is given)",
                    path, s.path);
            }
    } else {
        p->stiffness = rc_number(&s, "stiffness", true, 1e4, RC_POSITIVE, "spring stiffness in N/m");
        if (rc_has(&s, "preload") && rc_has(&s, "free_length")) {
            char path[512];
            const rc_node *v = rc_find(&s, "free_length", path, sizeof path);
            rc_err(s.L, v, "%s: expected either preload or free_length, found both", path);
        } else if (rc_has(&s, "free_length")) {
            double fl = rc_number(&s, "free_length", true, 0, RC_POSITIVE, "spring free length in m");
            double inst;
            if (rear) inst = hypot(p->upper_mount.x - p->lower_mount.x, p->upper_mount.z - p->lower_mount.z);
            else inst = rc_number(&s, "installed_length", true, fl, RC_POSITIVE, "spring length at full extension in m");
            p->preload = p->stiffness * (fl - inst);
            if (p->preload < 0) {
                char path[512];
                const rc_node *v = rc_find(&s, "free_length", path, sizeof path);
                rc_err(s.L, v, "%s: expected a free length of at least the installed length %.4g m, found %s",
                    path, inst, v->text);
            }
        } else {
            p->preload = rc_number(&s, "preload", false, 0, RC_NONNEG, "spring force at full extension in N");
        }
    }
    if (!rear && rc_has(&s, "installed_length") && !rc_has(&s, "free_length")) {
        char path[512];
        const rc_node *v = rc_find(&s, "installed_length", path, sizeof path);
        rc_err(s.L, v, "%s: expected together with free_length, found it alone", path);
    }
    read_damper(&s, p);
    p->stroke = rc_number(&s, "stroke", true, 0.1, RC_POSITIVE, "travel to the bump stop in m");
    p->bumper_stiffness = rc_number(&s, "bumper_stiffness", false, 1e6, RC_POSITIVE, "stop stiffness in N/m");
}

static void read_points(rc_scope *parent, rc_vehicle *v)
{
    rc_scope s;
    static const char *const none[] = { NULL };
    memset(&s, 0, sizeof s);
    s.L = parent->L;
    s.allowed = none;
    char path[512], b[300];
    const rc_node *m = rc_find(parent, "comfort_points", path, sizeof path);
    snprintf(s.path, sizeof s.path, "%s", path);
    if (!m) {
        rc_err(parent->L, parent->map, "comfort_points: expected a mapping with at least 'saddle', found nothing (missing key)");
        return;
    }
    if (m->type != RC_N_MAP) {
        rc_err(parent->L, m, "comfort_points: expected a mapping of named points, found %s", rc_describe(m, b, sizeof b));
        return;
    }
    static const char *const keys[] = { "body", "position", NULL };
    static const char *const bodies[] = { "frame", "swingarm", "fork", "rear_wheel", "front_wheel", NULL };
    for (int i = 0; i < m->n; i++) {
        const char *name = m->keys[i]->text;
        rc_scope ps;
        rc_scope holder = { .L = parent->L, .map = m };
        snprintf(holder.path, sizeof holder.path, "comfort_points");
        if (!rc_open_scope(&holder, &ps, name, true, keys)) continue;
        if (v->n_points >= RC_MAX_POINTS) {
            rc_err(parent->L, m->keys[i], "%s: expected at most %d comfort points, found more", ps.path, RC_MAX_POINTS);
            break;
        }
        if (strlen(name) >= RC_NAME_LEN || !name[0]) {
            rc_err(parent->L, m->keys[i], "%s: expected a name of 1 to %d characters, found %zu", ps.path,
                RC_NAME_LEN - 1, strlen(name));
            continue;
        }
        rc_comfort_point *cp = &v->points[v->n_points];
        snprintf(cp->name, sizeof cp->name, "%s", name);
        cp->body = RC_BODY_FRAME;
        const rc_node *bn = rc_string_node(&ps, "body", false, "a body name (frame, swingarm, fork, rear_wheel, front_wheel)");
        if (bn) {
            int found = -1;
            for (int k = 0; bodies[k]; k++)
                if (strcmp(bodies[k], bn->text) == 0) found = k;
            if (found < 0) {
                char bp[600];
                snprintf(bp, sizeof bp, "%s.body", ps.path);
                rc_err(parent->L, bn, "%s: expected one of frame, swingarm, fork, rear_wheel, front_wheel, found %s",
                    bp, rc_describe(bn, b, sizeof b));
            } else {
                cp->body = (rc_body_id)found;
            }
        }
        cp->position = rc_point2(&ps, "position", true, cp->position);
        v->n_points++;
    }
    if (rc_vehicle_find_point(v, "saddle") < 0)
        rc_err(parent->L, m, "comfort_points.saddle: expected a saddle point, found nothing (missing key)");
}
/* Physical consistency of values that are each valid on their own. */
static void check_physics(rc_loader *L, const rc_node *root, rc_vehicle *v)
{
    if (L->errors) return;
    char path[512];
    rc_scope top = { .L = L, .map = root };
    rc_scope g = top;
    int gi = rc_map_find(root, "geometry");
    g.map = root->vals[gi];
    snprintf(g.path, sizeof g.path, "geometry");
    if (v->front_wheel.radius + v->rear_wheel.radius >= v->wheelbase) {
        const rc_node *n = rc_find(&g, "wheelbase", path, sizeof path);
        rc_err(L, n, "%s: expected more than the sum of the wheel radii (%.4g m), found %s", path,
            v->front_wheel.radius + v->rear_wheel.radius, n->text);
    }
    if (!(v->swingarm_pivot.x > 0 && v->swingarm_pivot.x < v->wheelbase)) {
        const rc_node *n = rc_find(&g, "swingarm_pivot", path, sizeof path);
        rc_err(L, n, "%s: expected a pivot between the axles (0 < x < %.4g m), found x = %g", path,
            v->wheelbase, v->swingarm_pivot.x);
    }
    if (fabs(v->fork_offset) >= v->front_wheel.radius) {
        const rc_node *n = rc_find(&g, "fork_offset", path, sizeof path);
        rc_err(L, n, "%s: expected less than the front wheel radius (%.4g m), found %s", path,
            v->front_wheel.radius, n->text);
    }
    double len = hypot(v->rear.upper_mount.x - v->rear.lower_mount.x, v->rear.upper_mount.z - v->rear.lower_mount.z);
    int si = rc_map_find(root, "suspension");
    const rc_node *sr = root->vals[si]->vals[rc_map_find(root->vals[si], "rear")];
    rc_scope rs = { .L = L, .map = sr };
    snprintf(rs.path, sizeof rs.path, "suspension.rear");
    if (len <= v->rear.stroke) {
        const rc_node *n = rc_find(&rs, "lower_mount", path, sizeof path);
        rc_err(L, n, "%s: expected a shock longer than its stroke (%.4g m), found length %.4g m", path,
            v->rear.stroke, len);
    }
}

/* The keys check_physics and read_suspension compare with other keys. */
bool rc_vehicle_path_is_coupled(const char *path)
{
    static const char *const prefixes[] = { "geometry.", "wheels.front.radius", "wheels.rear.radius",
                                            "suspension.rear.upper_mount", "suspension.rear.lower_mount",
                                            "suspension.rear.stroke", NULL };
    static const char *const keys[] = { ".free_length", ".installed_length", ".curve", NULL };
    for (const char *const *p = prefixes; *p; p++)
        if (!strncmp(path, *p, strlen(*p))) return true;
    for (const char *const *k = keys; *k; k++)
        if (strstr(path, *k)) return true;
    return false;
}

rc_status rc_config_load_vehicle(const char *path, rc_vehicle *v, rc_diag_list *diags)
{
    memset(v, 0, sizeof *v);
    rc_loader L = { .diags = diags };
    rc_node *root = rc_yaml_load_tree(&L, path, 0);
    rc_status st = RC_OK;
    if (!root) st = rc_parse_status(&L);
    else rc_vehicle_walk(&L, root, path, v);
    return rc_finish_loading(&L, root, path, st);
}

void rc_vehicle_walk(rc_loader *L, const rc_node *root, const char *path, rc_vehicle *v)
{
    memset(v, 0, sizeof *v);
    static const char *const top_keys[] = { "name", "geometry", "bodies", "wheels", "suspension", "tyres",
                                            "aerodynamics", "drive", "comfort_points", NULL };
    rc_scope top = { .L = L, .map = root, .allowed = top_keys };
    rc_check_keys(&top);

    rc_read_name(&top, path, "a vehicle name", v->name, sizeof v->name);
    snprintf(v->based_on, sizeof v->based_on, "%s", L->extends);

    static const char *const geo_keys[] = { "wheelbase", "caster_angle", "fork_offset", "swingarm_pivot", NULL };
    rc_scope s;
    rc_open_scope(&top, &s, "geometry", true, geo_keys);
    v->wheelbase = rc_number(&s, "wheelbase", true, 1.4, RC_POSITIVE, "wheelbase in m");
    v->caster = rc_number(&s, "caster_angle", true, 0.45, RC_NONNEG, "steering axis angle from vertical in rad");
    if (v->caster >= 1.2) {
        char p[512];
        rc_err(L, rc_find(&s, "caster_angle", p, sizeof p), "%s: expected an angle in rad below 1.2 (69 deg), found %g", p, v->caster);
    }
    v->fork_offset = rc_number(&s, "fork_offset", true, 0.03, RC_ANY, "fork offset in m");
    v->swingarm_pivot = rc_point2(&s, "swingarm_pivot", true, v->swingarm_pivot);

    static const char *const body_names[] = { "frame", "rider", "swingarm", "fork", NULL };
    rc_open_scope(&top, &s, "bodies", true, body_names);
    read_body(&s, "frame", &v->frame, true);
    read_body(&s, "rider", &v->rider, false);
    read_body(&s, "swingarm", &v->swingarm, true);
    read_body(&s, "fork", &v->fork, true);

    static const char *const ends[] = { "front", "rear", NULL };
    rc_open_scope(&top, &s, "wheels", true, ends);
    read_wheel(&s, "front", &v->front_wheel);
    read_wheel(&s, "rear", &v->rear_wheel);
    rc_open_scope(&top, &s, "suspension", true, ends);
    read_suspension(&s, "front", &v->front, false);
    read_suspension(&s, "rear", &v->rear, true);
    rc_open_scope(&top, &s, "tyres", true, ends);
    read_tyre(&s, "front", &v->front_tyre);
    read_tyre(&s, "rear", &v->rear_tyre);

    static const char *const aero_keys[] = { "drag_area", "lift_area", "centre_of_pressure", "air_density", NULL };
    rc_open_scope(&top, &s, "aerodynamics", false, aero_keys);
    v->aero.drag_area = rc_number(&s, "drag_area", s.map != NULL, 0, RC_NONNEG, "drag area Cd*A in m^2");
    v->aero.lift_area = rc_number(&s, "lift_area", false, 0, RC_ANY, "lift area Cl*A in m^2, positive upwards");
    rc_vec2 cp0 = { v->wheelbase / 2, 0.8 };
    v->aero.centre_of_pressure = rc_point2(&s, "centre_of_pressure", s.map != NULL, cp0);
    v->aero.air_density = rc_number(&s, "air_density", false, 1.2, RC_POSITIVE, "air density in kg/m^3");

    static const char *const drive_keys[] = { "reaction", NULL };
    rc_open_scope(&top, &s, "drive", false, drive_keys);
    const rc_node *rn = rc_string_node(&s, "reaction", false, "swingarm or frame");
    if (rn) {
        if (strcmp(rn->text, "frame") == 0) v->drive_reaction_on_frame = true;
        else if (strcmp(rn->text, "swingarm") != 0) {
            char b[300];
            rc_err(L, rn, "drive.reaction: expected swingarm or frame, found %s", rc_describe(rn, b, sizeof b));
        }
    }
    read_points(&top, v);
    check_physics(L, root, v);
}
