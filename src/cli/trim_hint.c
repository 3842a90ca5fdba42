/* SPDX-License-Identifier: GPL-3.0-or-later */
/* After a trim failure: the vehicle key behind what the trim found, at its
 * file:line:col, and the likely cause. The model says which check failed on
 * which element (rc_trim_failure, no YAML in the numerical core); this maps
 * the element to its key, asks the vehicle file where the key is written
 * (rc_vehicle_source_mark) and tries the likely fix on a copy of the vehicle
 * (a stiffness written in kN/m where N/m is expected: the value times 1000).
 * A design of a sweep or a search is the file with overrides: a key one of
 * them sets is named by the override (path=value), the others by the file. */
#include <stdio.h>
#include <string.h>

#include "cli.h"

static const char *const end_name[2] = { "front", "rear" };

/* Below these a stiffness is suspected of being in kN/m (N/m expected): road
 * vehicles' springs are 5-200 kN/m, tyres 80-300 kN/m radially. */
#define RC_CLI_KN_SPRING 1000.0
#define RC_CLI_KN_TYRE 10000.0

/* Whether the vehicle trims at speed; *t is the trim. */
static bool trims(const rc_vehicle *v, double speed, rc_trim *t)
{
    rc_model *m;
    if (rc_model_create(v, &m) != RC_OK) return false;
    bool ok = rc_trim_solve(m, speed, t) == RC_OK;
    rc_model_destroy(m);
    return ok;
}

/* Where the vehicle came from: its file and the overrides applied to it. */
typedef struct {
    const char *path;
    const rc_override *ov;
    int n_ov;
} origin;

/* The override that sets key (the key itself or an element of it:
 * suspension.front.curve[2][1] sets suspension.front.curve), or NULL. */
static const rc_override *override_of(const origin *o, const char *key)
{
    size_t n = strlen(key);
    for (int i = o->n_ov - 1; i >= 0; i--) /* the last one written wins */
        if (!strncmp(o->ov[i].path, key, n) && (o->ov[i].path[n] == 0 || o->ov[i].path[n] == '['))
            return &o->ov[i];
    return NULL;
}

/* "FILE:L:C: note: KEY = VALUE UNIT: TEXT" with the source line, or where the
 * key is missing; "override PATH=VALUE: note: ..." for a key an override sets. */
static void note_at(const origin *o, const char *key, double value, const char *unit, const char *text)
{
    const rc_override *ov = override_of(o, key);
    if (ov) {
        fprintf(stderr, "override %s=%.10g: note: %s = %g %s: %s\n", ov->path, ov->value, key, value, unit, text);
        return;
    }
    const char *path = o->path;
    rc_vehicle_source *src = NULL;
    rc_diag_list d = { 0 };
    const char *file = path;
    int line = 0, col = 0;
    if (rc_vehicle_source_load(path, &src, &d) == RC_OK) rc_vehicle_source_mark(src, key, &file, &line, &col);
    rc_diag_list_clear(&d);
    if (line > 0) {
        fprintf(stderr, "%s:%d:%d: note: %s = %g %s: %s\n", file, line, col, key, value, unit, text);
        rc_cli_print_source_line(file, line, col);
    } else {
        fprintf(stderr, "%s: note: %s = %g %s (not set in the file: the default): %s\n", path, key, value, unit, text);
    }
    rc_vehicle_source_destroy(src);
}

/* A spring too soft for its load: kN/m written for N/m, or the stiffness it needs. */
static void soft_spring(const origin *at, const rc_vehicle *v, double speed, int e, const rc_trim_failure *f)
{
    char key[64], text[400];
    const rc_suspension *p = e ? &v->rear : &v->front;
    rc_vehicle w = *v;
    rc_suspension *q = e ? &w.rear : &w.front;
    rc_trim t;
    if (p->n_curve) {
        for (int i = 0; i < q->n_curve; i++) q->curve_force[i] *= 1000;
        snprintf(key, sizeof key, "suspension.%s.curve", end_name[e]);
        if (p->curve_force[p->n_curve - 1] < RC_CLI_KN_SPRING * p->stroke && trims(&w, speed, &t))
            snprintf(text, sizeof text, "the curve's forces look like kN where N is expected: with every force "
                     "times 1000 the vehicle trims (static sag %.3g m of the %.3g m stroke)", t.forces.travel[e],
                     p->stroke);
        else
            snprintf(text, sizeof text, "the curve is too soft for the load of about %.0f N on the %s spring",
                     f->found, end_name[e]);
        note_at(at, key, p->curve_force[p->n_curve - 1], "N (last curve force)", text);
        return;
    }
    q->stiffness *= 1000;
    snprintf(key, sizeof key, "suspension.%s.stiffness", end_name[e]);
    if (p->stiffness < RC_CLI_KN_SPRING && trims(&w, speed, &t))
        snprintf(text, sizeof text, "looks like kN/m where N/m is expected: %g kN/m is %g N/m (write %g), with "
                 "which the vehicle trims (static sag %.3g m of the %.3g m stroke)", p->stiffness, q->stiffness,
                 q->stiffness, t.forces.travel[e], p->stroke);
    else
        snprintf(text, sizeof text, "too soft for the load of about %.0f N on the %s spring: with this preload "
                 "and stroke it needs at least %.0f N/m", f->found, end_name[e],
                 (f->found - p->preload) / p->stroke);
    note_at(at, key, p->stiffness, "N/m", text);
}

static void flat_tyre(const origin *at, const rc_vehicle *v, double speed, int e)
{
    char key[64], text[400];
    rc_vehicle w = *v;
    rc_tyre *q = e ? &w.rear_tyre : &w.front_tyre;
    double k = q->radial_stiffness;
    q->radial_stiffness *= 1000;
    rc_trim t;
    snprintf(key, sizeof key, "tyres.%s.radial_stiffness", end_name[e]);
    if (k < RC_CLI_KN_TYRE && trims(&w, speed, &t))
        snprintf(text, sizeof text, "looks like kN/m where N/m is expected: %g kN/m is %g N/m (write %g), with "
                 "which the vehicle trims", k, q->radial_stiffness, q->radial_stiffness);
    else
        snprintf(text, sizeof text, "too soft for the %s tyre's load", end_name[e]);
    note_at(at, key, k, "N/m", text);
}

static void tyre_off(const origin *at, const rc_vehicle *v, double speed, int e)
{
    char text[400];
    rc_vehicle w = *v;
    w.aero.lift_area = 0;
    rc_trim t;
    if (v->aero.lift_area > 0 && trims(&w, speed, &t)) {
        snprintf(text, sizeof text, "the lift at %g m/s lifts the %s tyre off the road (without it the vehicle "
                 "trims); lift_area is Cl*A in m^2, positive upwards", speed, end_name[e]);
        note_at(at, "aerodynamics.lift_area", v->aero.lift_area, "m^2", text);
        return;
    }
    snprintf(text, sizeof text, "the %s tyre carries no load: check the centres of mass against the wheelbase "
             "(x forward from the rear contact point)", end_name[e]);
    note_at(at, "bodies.frame.center_of_mass[0]", v->frame.com.x, "m", text);
}

/* What the trim of v at speed found (RC_TRIM_FOUND_NOTHING: it trims and no
 * static check fails, or no model). */
static rc_trim_failure diagnose(const rc_vehicle *v, double speed)
{
    rc_trim_failure f = { 0 };
    rc_model *m;
    if (rc_model_create(v, &m) != RC_OK) return f;
    rc_trim t;
    if (rc_trim_solve(m, speed, &t) != RC_OK) f = t.failure;
    else rc_trim_static_check(m, speed, &f, NULL, 0);
    /* on the bump stop: the static load says by how much */
    if (f.check == RC_TRIM_ON_BUMP_STOP || f.check == RC_TRIM_NO_CONVERGENCE) {
        rc_trim_failure s;
        rc_trim_static_check(m, speed, &s, NULL, 0);
        if (s.check != RC_TRIM_FOUND_NOTHING) f = s;
    }
    rc_model_destroy(m);
    return f;
}

static bool hint(const origin *at, const rc_vehicle *v, double speed)
{
    rc_trim_failure f = diagnose(v, speed);
    switch (f.check) {
    case RC_TRIM_SAG_BEYOND_STROKE:
    case RC_TRIM_ON_BUMP_STOP: soft_spring(at, v, speed, f.end, &f); return true;
    case RC_TRIM_TYRE_FLAT: flat_tyre(at, v, speed, f.end); return true;
    case RC_TRIM_TYRE_OFF: tyre_off(at, v, speed, f.end); return true;
    case RC_TRIM_ON_TOP_OUT: {
        char key[64];
        const rc_suspension *p = f.end ? &v->rear : &v->front;
        snprintf(key, sizeof key, "suspension.%s.preload", end_name[f.end]);
        note_at(at, key, p->preload, "N", "the spring's preload is above the load it carries at rest");
        return true;
    }
    default: return false;
    }
}

bool rc_cli_trim_hint(const char *path, const rc_vehicle *v, double speed)
{
    if (!path) return false;
    origin o = { path, NULL, 0 };
    return hint(&o, v, speed);
}

bool rc_cli_trim_hint_design(const char *path, const rc_vehicle *v, double speed, const rc_override *ov, int n)
{
    if (!path) return false;
    origin o = { path, ov, n };
    return hint(&o, v, speed);
}

bool rc_cli_trim_hint_analysis(const char *path, const rc_vehicle *v, const rc_analysis_options *opt)
{
    if (rc_cli_trim_hint(path, v, opt->frf_speed)) return true;
    for (int k = 0; k < opt->n_speeds; k++)
        if (opt->speeds[k] != opt->frf_speed && rc_cli_trim_hint(path, v, opt->speeds[k])) return true;
    return false;
}
