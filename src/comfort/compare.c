/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Named results of an analysis and thresholds on them (compare.h). One
 * table of names serves the comparison files, the thresholds and the
 * optimiser's objective and constraints. */
#include "ridecomfort/compare.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ridecomfort/trim.h"

rc_status rc_static_sag(const rc_model *m, double sag[2], char *why, size_t n)
{
    rc_trim t;
    rc_status st = rc_trim_solve(m, RC_STATIC_SPEED, &t);
    if (st != RC_OK) {
        snprintf(why, n, "static trim: %s", t.message);
        return st;
    }
    sag[0] = t.forces.travel[0];
    sag[1] = t.forces.travel[1];
    return RC_OK;
}

/* ---- names ---- */

typedef enum { Q_I, Q_I0, Q_Q, Q_Q0, Q_RMS_X, Q_RMS_Z, Q_ADH_F, Q_ADH_R, Q_N_MISSION } mission_quantity;

static const char *const mission_names[Q_N_MISSION] = {
    "I", "I0", "Q", "Q0", "weighted_rms_x", "weighted_rms_z", "adhesion_index.front", "adhesion_index.rear",
};
static const char *const mission_units[Q_N_MISSION] = {
    "m/s^2", "m/s^2/sqrt(m^3)", "m/s^2 Hz^-1/4", "m/s^2 Hz^-1/4/sqrt(m^3)", "m/s^2", "m/s^2", "1", "1",
};

#define POINT_PREFIX "point_weighted_rms."
#define MODE_PREFIX "modes."
#define SAG_PREFIX "static_sag."

static double mission_quantity_value(const rc_mission_result *m, int q)
{
    switch (q) {
    case Q_I: return m->idx.index_I;
    case Q_I0: return m->idx.index_I0;
    case Q_Q: return m->idx.index_Q;
    case Q_Q0: return m->idx.index_Q0;
    case Q_RMS_X: return m->idx.rms_x;
    case Q_RMS_Z: return m->idx.rms_z;
    case Q_ADH_F: return m->adhesion[0];
    default: return m->adhesion[1];
    }
}

/* "front hop" as written in a result name: "front_hop". */
static void mode_key(const char *name, char *out, size_t n)
{
    size_t k = 0;
    for (const char *p = name; *p && k + 1 < n; p++) out[k++] = *p == ' ' ? '_' : *p;
    out[k] = 0;
}

/* The mode of a name "modes.<mode>.<field>": its index (or -1) and the field (0 Hz, 1 damping; -1 bad). */
static int mode_field(const char *name, const rc_modes *md, int *field)
{
    const char *rest = name + strlen(MODE_PREFIX), *dot = strrchr(rest, '.');
    *field = -1;
    if (!dot || dot == rest) return -1;
    if (!strcmp(dot + 1, "frequency_hz")) *field = 0;
    else if (!strcmp(dot + 1, "damping_ratio")) *field = 1;
    if (!md) return -1;
    for (int i = 0; i < md->n; i++) {
        char k[40];
        mode_key(md->mode[i].name, k, sizeof k);
        if (strlen(k) == (size_t)(dot - rest) && !strncmp(k, rest, (size_t)(dot - rest))) return i;
    }
    return -1;
}

int rc_result_scope(const char *name)
{
    for (int q = 0; q < Q_N_MISSION; q++)
        if (!strcmp(name, mission_names[q])) return 1;
    if (!strncmp(name, POINT_PREFIX, strlen(POINT_PREFIX)) && name[strlen(POINT_PREFIX)]) return 1;
    if (!strcmp(name, SAG_PREFIX "front") || !strcmp(name, SAG_PREFIX "rear")) return 0;
    if (!strncmp(name, MODE_PREFIX, strlen(MODE_PREFIX))) {
        int field;
        mode_field(name, NULL, &field);
        return field >= 0 ? 0 : -1;
    }
    return -1;
}

const char *rc_result_unit(const char *name)
{
    for (int q = 0; q < Q_N_MISSION; q++)
        if (!strcmp(name, mission_names[q])) return mission_units[q];
    if (!strncmp(name, POINT_PREFIX, strlen(POINT_PREFIX))) return "m/s^2";
    if (!strncmp(name, SAG_PREFIX, strlen(SAG_PREFIX))) return "m";
    size_t l = strlen(name);
    if (l > 13 && !strcmp(name + l - 13, ".frequency_hz")) return "Hz";
    if (l > 14 && !strcmp(name + l - 14, ".damping_ratio")) return "1";
    return "";
}

bool rc_result_value(const rc_result_set *s, const char *name, int k, double *out)
{
    const rc_results *r = s->r;
    for (int q = 0; q < Q_N_MISSION; q++)
        if (!strcmp(name, mission_names[q])) {
            if (k < 0 || k >= r->n_missions) return false;
            *out = mission_quantity_value(&r->missions[k], q);
            return true;
        }
    if (!strncmp(name, POINT_PREFIX, strlen(POINT_PREFIX))) {
        if (k < 0 || k >= r->n_missions) return false;
        for (int o = 0; o < r->n_acc; o++)
            if (!strcmp(r->out_name[o], name + strlen(POINT_PREFIX))) {
                *out = r->missions[k].point_rms[o];
                return true;
            }
        return false;
    }
    if (!strcmp(name, SAG_PREFIX "front")) { *out = s->static_sag[0]; return true; }
    if (!strcmp(name, SAG_PREFIX "rear")) { *out = s->static_sag[1]; return true; }
    if (!strncmp(name, MODE_PREFIX, strlen(MODE_PREFIX))) {
        int field, i = mode_field(name, &r->modes, &field);
        if (i < 0 || field < 0) return false;
        *out = field == 0 ? r->modes.mode[i].frequency_hz : r->modes.mode[i].damping_ratio;
        return true;
    }
    return false;
}

int rc_result_names(const rc_result_set *s, char (*names)[RC_RESULT_NAME], int max)
{
    const rc_results *r = s->r;
    int n = 0;
    for (int q = 0; q < Q_N_MISSION && n < max; q++) snprintf(names[n++], RC_RESULT_NAME, "%s", mission_names[q]);
    for (int o = 0; o < r->n_acc && n < max; o++) snprintf(names[n++], RC_RESULT_NAME, POINT_PREFIX "%s", r->out_name[o]);
    for (int i = 0; i < r->modes.n; i++) {
        const rc_mode *m = &r->modes.mode[i];
        if (m->overdamped) continue;
        bool dup = false;
        for (int j = 0; j < i; j++) dup |= !strcmp(r->modes.mode[j].name, m->name);
        if (dup) continue;
        char k[40];
        mode_key(m->name, k, sizeof k);
        if (n < max) snprintf(names[n++], RC_RESULT_NAME, MODE_PREFIX "%s.frequency_hz", k);
        if (n < max) snprintf(names[n++], RC_RESULT_NAME, MODE_PREFIX "%s.damping_ratio", k);
    }
    if (n < max) snprintf(names[n++], RC_RESULT_NAME, SAG_PREFIX "front");
    if (n < max) snprintf(names[n++], RC_RESULT_NAME, SAG_PREFIX "rear");
    return n;
}

/* ---- thresholds ---- */

const char *rc_limit_kind_name(rc_limit_kind k)
{
    static const char *const names[RC_LIMIT_COUNT] = {
        "min", "max", "max_increase", "max_decrease", "max_increase_percent", "max_decrease_percent",
    };
    return (k >= 0 && k < RC_LIMIT_COUNT) ? names[k] : "?";
}

static bool relative(rc_limit_kind k) { return k == RC_LIMIT_MAX_INCREASE_PERCENT || k == RC_LIMIT_MAX_DECREASE_PERCENT; }

static int mission_index(const rc_results *r, const char *name)
{
    for (int k = 0; k < r->n_missions; k++)
        if (!strcmp(r->missions[k].mission.name, name)) return k;
    return -1;
}

/* A threshold against one design: a message when it names what the design lacks. */
static bool validate_one(const rc_threshold *th, const rc_result_set *s, char *msg, size_t n, bool *at_mission)
{
    const rc_results *r = s->r;
    int scope = rc_result_scope(th->result), k0 = 0, k1 = 1;
    if (scope == 1) {
        if (th->mission[0]) {
            k0 = mission_index(r, th->mission);
            if (k0 < 0) {
                *at_mission = true;
                snprintf(msg, n, "missions.%s: expected a mission of this run, found none named '%s'", th->mission,
                         th->mission);
                return false;
            }
            k1 = k0 + 1;
        } else {
            k0 = 0;
            k1 = r->n_missions;
        }
    }
    for (int k = k0; k < k1; k++) {
        double v;
        if (rc_result_value(s, th->result, k, &v)) continue;
        char list[240] = "";
        bool mode = !strncmp(th->result, MODE_PREFIX, strlen(MODE_PREFIX));
        for (int i = 0; mode && i < r->modes.n; i++) {
            char key[40];
            mode_key(r->modes.mode[i].name, key, sizeof key);
            if (r->modes.mode[i].overdamped || strstr(list, key)) continue;
            snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", list[0] ? ", " : "", key);
        }
        for (int o = 0; !mode && o < r->n_acc; o++)
            snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", list[0] ? ", " : "", r->out_name[o]);
        snprintf(msg, n, "%s: expected a %s of the design (%s), found none by that name in %s", th->result,
                 mode ? "mode" : "comfort point output", list, r->missions ? "this run" : "the results");
        return false;
    }
    return true;
}

rc_status rc_thresholds_validate(const rc_thresholds *t, const rc_result_set *sets, int n_sets,
                                 rc_diag_list *diags)
{
    rc_status st = RC_OK;
    for (int i = 0; i < t->n; i++) {
        const rc_threshold *th = &t->item[i];
        char msg[400];
        bool at_mission = false;
        for (int d = 0; d < n_sets; d++)
            if (!validate_one(th, &sets[d], msg, sizeof msg, &at_mission)) {
                rc_diag_add(diags, t->file, at_mission ? th->mission_line : th->line,
                            at_mission ? th->mission_col : th->col, "%s", msg);
                st = RC_ERR_INPUT;
                break;
            }
        if (st != RC_OK || !relative(th->kind) || n_sets == 0) continue;
        /* a percentage of a zero base is not defined */
        int scope = rc_result_scope(th->result);
        for (int k = 0; k < (scope == 1 ? sets[0].r->n_missions : 1); k++) {
            double b;
            if (scope == 1 && th->mission[0] && strcmp(th->mission, sets[0].r->missions[k].mission.name)) continue;
            if (rc_result_value(&sets[0], th->result, k, &b) && b == 0) {
                rc_diag_add(diags, t->file, th->line, th->col,
                            "%s.%s: expected a result with a non-zero base value, found 0 in the base design",
                            th->result, rc_limit_kind_name(th->kind));
                st = RC_ERR_INPUT;
                break;
            }
        }
    }
    return st;
}

static rc_check evaluate(const rc_threshold *th, int index, int k, double b, double v)
{
    rc_check c = { .threshold = index, .mission = k, .base = b, .value = v };
    switch (th->kind) {
    case RC_LIMIT_MIN: c.measured = v; c.pass = v >= th->limit; break;
    case RC_LIMIT_MAX: c.measured = v; c.pass = v <= th->limit; break;
    case RC_LIMIT_MAX_INCREASE: c.measured = v - b; c.pass = c.measured <= th->limit; break;
    case RC_LIMIT_MAX_DECREASE: c.measured = b - v; c.pass = c.measured <= th->limit; break;
    case RC_LIMIT_MAX_INCREASE_PERCENT: c.measured = 100 * (v - b) / fabs(b); c.pass = c.measured <= th->limit; break;
    default: c.measured = 100 * (b - v) / fabs(b); c.pass = c.measured <= th->limit; break;
    }
    return c;
}

/* Whether a general threshold i is replaced for mission k by a mission's own. */
static bool overridden(const rc_thresholds *t, int i, const char *mission)
{
    for (int j = 0; j < t->n; j++)
        if (j != i && !strcmp(t->item[j].mission, mission) && !strcmp(t->item[j].result, t->item[i].result) &&
            t->item[j].kind == t->item[i].kind)
            return true;
    return false;
}

int rc_thresholds_check(const rc_thresholds *t, const rc_result_set *base, const rc_result_set *variant,
                        rc_check *out, int max)
{
    int n = 0;
    for (int i = 0; i < t->n; i++) {
        const rc_threshold *th = &t->item[i];
        int scope = rc_result_scope(th->result);
        int nk = scope == 1 ? variant->r->n_missions : 1;
        for (int k = 0; k < nk && n < max; k++) {
            int km = scope == 1 ? k : -1;
            if (km >= 0) {
                const char *mn = variant->r->missions[k].mission.name;
                if (th->mission[0] ? strcmp(th->mission, mn) != 0 : overridden(t, i, mn)) continue;
            }
            double b = 0, v = 0;
            if (!rc_result_value(base, th->result, k, &b) || !rc_result_value(variant, th->result, k, &v)) continue;
            out[n++] = evaluate(th, i, km, b, v);
        }
    }
    return n;
}
