/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The thresholds schema: limits on named results (compare.h), for every
 * mission or, under `missions:`, for one. */
#include "ridecomfort/compare.h"

#include <stdio.h>
#include <string.h>

#include "schema.h"

/* Result names for the did-you-mean of an unknown one. */
static const char *const known_results[] = {
    "I", "I0", "Q", "Q0", "weighted_rms_x", "weighted_rms_z", "adhesion_index.front", "adhesion_index.rear",
    "static_sag.front", "static_sag.rear", "point_weighted_rms.<output>", "modes.<mode>.frequency_hz",
    "modes.<mode>.damping_ratio", NULL,
};

/* An unknown result name: an error with a did-you-mean from the shared walk. */
static void unknown_result(rc_scope *parent, rc_node *key, rc_node *val)
{
    rc_node *keys[1] = { key }, *vals[1] = { val };
    rc_node one = { .type = RC_N_MAP, .file = key->file, .line = key->line, .col = key->col, .n = 1,
                    .keys = keys, .vals = vals };
    rc_scope s = { .L = parent->L, .map = &one, .allowed = known_results };
    snprintf(s.path, sizeof s.path, "%s", parent->path);
    rc_check_keys(&s);
}

/* The limits of one result: a mapping of limit kinds to numbers. */
static void read_limits(rc_scope *parent, int i, const rc_node *mission, rc_thresholds *t)
{
    static const char *const kinds[] = { "min", "max", "max_increase", "max_decrease", "max_increase_percent",
                                         "max_decrease_percent", NULL };
    const rc_node *key = parent->map->keys[i];
    rc_scope s;
    if (!rc_open_scope(parent, &s, key->text, true, kinds)) return;
    if (s.map->n == 0) {
        rc_err(s.L, s.map, "%s: expected at least one of min, max, max_increase, max_decrease, "
               "max_increase_percent, max_decrease_percent, found an empty mapping", s.path);
        return;
    }
    double lo = 0, hi = 0;
    bool have_lo = false, have_hi = false;
    for (int k = 0; k < RC_LIMIT_COUNT; k++) {
        const char *name = rc_limit_kind_name((rc_limit_kind)k);
        if (!rc_has(&s, name)) continue;
        int before = s.L->errors;
        double v = rc_number(&s, name, false, 0, RC_ANY, k >= RC_LIMIT_MAX_INCREASE_PERCENT ? "percent" : "limit");
        if (s.L->errors != before) continue;
        if (t->n >= RC_MAX_THRESHOLDS) {
            rc_err(s.L, key, "%s: expected at most %d limits in one file, found more", s.path, RC_MAX_THRESHOLDS);
            return;
        }
        rc_threshold *th = &t->item[t->n++];
        snprintf(th->result, sizeof th->result, "%s", key->text);
        snprintf(th->mission, sizeof th->mission, "%s", mission ? mission->text : "");
        th->mission_line = mission ? mission->line : 0;
        th->mission_col = mission ? mission->col : 0;
        th->kind = (rc_limit_kind)k;
        th->limit = v;
        th->line = key->line;
        th->col = key->col;
        if (k == RC_LIMIT_MIN) { lo = v; have_lo = true; }
        if (k == RC_LIMIT_MAX) { hi = v; have_hi = true; }
    }
    if (have_lo && have_hi && lo > hi) {
        char p[512];
        const rc_node *n = rc_find(&s, "max", p, sizeof p);
        rc_err(s.L, n, "%s: expected max >= min (%g), found %s", p, lo, n->text);
    }
}

/* A mapping of result names to limits; per_mission: only mission results. */
static void read_results(rc_scope *s, const rc_node *mission, rc_thresholds *t)
{
    for (int i = 0; i < s->map->n; i++) {
        rc_node *key = s->map->keys[i];
        if (!mission && !strcmp(key->text, "missions")) continue;
        int scope = rc_result_scope(key->text);
        if (scope < 0) {
            unknown_result(s, key, s->map->vals[i]);
            continue;
        }
        if (mission && scope == 0) {
            rc_err(s->L, key, "%s.%s: expected a result that depends on the mission (I, I0, Q, Q0, weighted_rms_x, "
                   "weighted_rms_z, adhesion_index.front, adhesion_index.rear, point_weighted_rms.<output>), found "
                   "a result of the vehicle alone", s->path, key->text);
            continue;
        }
        read_limits(s, i, mission, t);
    }
}

static void read_missions(rc_scope *top, rc_thresholds *t)
{
    char p[512], b[300];
    const rc_node *ms = rc_find(top, "missions", p, sizeof p);
    if (!ms) return;
    if (ms->type != RC_N_MAP) {
        rc_err(top->L, ms, "missions: expected a mapping of mission names to limits, found %s", rc_describe(ms, b, sizeof b));
        return;
    }
    for (int i = 0; i < ms->n; i++) {
        const rc_node *v = ms->vals[i];
        rc_scope s = { .L = top->L, .map = v };
        snprintf(s.path, sizeof s.path, "missions.%s", ms->keys[i]->text);
        if (v->type != RC_N_MAP) {
            rc_err(top->L, v, "%s: expected a mapping of results to limits, found %s", s.path, rc_describe(v, b, sizeof b));
            continue;
        }
        if (strlen(ms->keys[i]->text) >= sizeof t->item[0].mission) {
            rc_err(top->L, ms->keys[i], "%s: expected a mission name under 64 characters, found a longer one", s.path);
            continue;
        }
        read_results(&s, ms->keys[i], t);
    }
}

rc_status rc_config_load_thresholds(const char *path, rc_thresholds *t, rc_diag_list *diags)
{
    memset(t, 0, sizeof *t);
    snprintf(t->file, sizeof t->file, "%s", path);
    rc_loader L = { .diags = diags };
    rc_node *root = rc_yaml_parse_file(&L, path);
    rc_status st = RC_OK;
    if (!root) {
        st = rc_parse_status(&L);
        goto done;
    }
    rc_scope top = { .L = &L, .map = root };
    read_results(&top, NULL, t);
    read_missions(&top, t);
    if (!L.errors && t->n == 0)
        rc_err(&L, root, "(top level): expected at least one limit, found none");
done:
    return rc_finish_loading(&L, root, path, st);
}
