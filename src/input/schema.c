/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The schema walk shared by every input file: scopes with their allowed keys
 * (did-you-mean for unknown ones), numbers with sign rules, points, strings,
 * lists. Each problem is an error at the offending node. */
#include "schema.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int edit_distance(const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b);
    if (la > 63 || lb > 63) return 99;
    int d[64][64];
    for (size_t i = 0; i <= la; i++) d[i][0] = (int)i;
    for (size_t j = 0; j <= lb; j++) d[0][j] = (int)j;
    for (size_t i = 1; i <= la; i++)
        for (size_t j = 1; j <= lb; j++) {
            int c = d[i - 1][j - 1] + (a[i - 1] != b[j - 1]);
            if (d[i - 1][j] + 1 < c) c = d[i - 1][j] + 1;
            if (d[i][j - 1] + 1 < c) c = d[i][j - 1] + 1;
            d[i][j] = c;
        }
    return d[la][lb];
}

void rc_check_keys(rc_scope *s)
{
    if (!s->map) return;
    for (int i = 0; i < s->map->n && s->L->errors <= RC_MAX_ERRORS; i++) {
        const char *k = s->map->keys[i]->text;
        int ok = 0, best = 99;
        const char *sugg = NULL;
        for (const char *const *a = s->allowed; *a && !ok; a++) ok = strcmp(*a, k) == 0;
        for (const char *const *a = s->allowed; *a && !ok; a++) {
            int dd = edit_distance(*a, k);
            if (dd < best) { best = dd; sugg = *a; }
        }
        if (ok) continue;
        char p[512];
        rc_join_path(p, sizeof p, s->path, k);
        int limit = (int)strlen(k) / 3 + 1;
        if (sugg && best <= limit)
            rc_err(s->L, s->map->keys[i], "%s: expected a known key (did you mean '%s'?), found unknown key '%s'",
                p, sugg, k);
        else {
            char list[400] = "";
            for (const char *const *a = s->allowed; *a; a++) {
                if (strlen(list) + strlen(*a) + 3 >= sizeof list) break;
                if (list[0]) strcat(list, ", ");
                strcat(list, *a);
            }
            rc_err(s->L, s->map->keys[i], "%s: expected one of %s, found unknown key '%s'", p, list, k);
        }
    }
}

const char *rc_describe(const rc_node *n, char *buf, size_t sz)
{
    if (n->type == RC_N_MAP) return "a mapping";
    if (n->type == RC_N_SEQ) return "a sequence";
    if (n->plain && (n->text[0] == 0 || !strcmp(n->text, "~") || !strcmp(n->text, "null")))
        return "null";
    snprintf(buf, sz, n->plain ? "'%s'" : "the string \"%s\"", n->text);
    return buf;
}

bool rc_open_scope(rc_scope *parent, rc_scope *child, const char *key, bool required,
                       const char *const *allowed)
{
    memset(child, 0, sizeof *child);
    child->L = parent->L;
    child->allowed = allowed;
    rc_join_path(child->path, sizeof child->path, parent->path, key);
    int i = parent->map ? rc_map_find(parent->map, key) : -1;
    if (i < 0) {
        if (required && parent->map)
            rc_err(parent->L, parent->map, "%s: expected a mapping, found nothing (missing key)", child->path);
        return false;
    }
    const rc_node *v = parent->map->vals[i];
    if (v->type != RC_N_MAP) {
        char b[300];
        rc_err(parent->L, v, "%s: expected a mapping, found %s", child->path, rc_describe(v, b, sizeof b));
        return false;
    }
    child->map = v;
    rc_check_keys(child);
    return true;
}


/* Parse a plain scalar as a finite number; 0 and a reason otherwise. */
static int parse_number(const rc_node *n, double *out, const char **why)
{
    *why = NULL;
    if (n->type != RC_N_SCALAR || !n->plain) return 0;
    const char *t = n->text;
    static const char *const nonfinite[] = { ".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF",
                                             "-.inf", "-.Inf", "-.INF", ".nan", ".NaN", ".NAN", NULL };
    for (const char *const *p = nonfinite; *p; p++)
        if (strcmp(t, *p) == 0) { *why = "non-finite"; return 0; }
    if (!*t) return 0;
    for (const char *p = t; *p; p++)
        if (!strchr("0123456789+-.eE_", *p)) return 0;
    char clean[128];
    size_t k = 0;
    for (const char *p = t; *p && k + 1 < sizeof clean; p++)
        if (*p != '_') clean[k++] = *p;
    clean[k] = 0;
    char *end;
    errno = 0;
    double v = strtod(clean, &end);
    if (end == clean || *end) return 0;
    if (errno == ERANGE || !isfinite(v)) { *why = "out of range"; return 0; }
    *out = v;
    return 1;
}

const rc_node *rc_find(rc_scope *s, const char *key, char *path, size_t n)
{
    rc_join_path(path, n, s->path, key);
    if (!s->map) return NULL;
    int i = rc_map_find(s->map, key);
    return i < 0 ? NULL : s->map->vals[i];
}

bool rc_number_node(rc_scope *s, const rc_node *v, const char *path, rc_sign_rule rule,
                        const char *what, double *out)
{
    char b[300];
    const char *why;
    double x;
    ((rc_node *)v)->as_number = true; /* bookkeeping for parameter paths (study.h) */
    ((rc_node *)v)->what = what;
    if (!parse_number(v, &x, &why)) {
        if (why)
            rc_err(s->L, v, "%s: expected a finite number (%s), found %s '%s'", path, what, why, v->text);
        else
            rc_err(s->L, v, "%s: expected a number (%s), found %s", path, what, rc_describe(v, b, sizeof b));
        return false;
    }
    if (rule == RC_POSITIVE && !(x > 0)) {
        rc_err(s->L, v, "%s: expected a positive number (%s), found %s", path, what, v->text);
        return false;
    }
    if (rule == RC_NONNEG && !(x >= 0)) {
        rc_err(s->L, v, "%s: expected a non-negative number (%s), found %s", path, what, v->text);
        return false;
    }
    *out = x;
    return true;
}

/* A number at key; missing: error if required, else the default. */
double rc_number(rc_scope *s, const char *key, bool required, double def, rc_sign_rule rule,
                     const char *what)
{
    char path[512];
    const rc_node *v = rc_find(s, key, path, sizeof path);
    if (!v) {
        if (required && s->map)
            rc_err(s->L, s->map, "%s: expected a number (%s), found nothing (missing key)", path, what);
        return def;
    }
    double x = def;
    rc_number_node(s, v, path, rule, what, &x);
    return x;
}

bool rc_has(rc_scope *s, const char *key) { return s->map && rc_map_find(s->map, key) >= 0; }

rc_vec2 rc_point2(rc_scope *s, const char *key, bool required, rc_vec2 def)
{
    char path[512], b[300];
    const rc_node *v = rc_find(s, key, path, sizeof path);
    if (!v) {
        if (required && s->map)
            rc_err(s->L, s->map, "%s: expected a point [x, z] in m, found nothing (missing key)", path);
        return def;
    }
    if (v->type != RC_N_SEQ || v->n != 2) {
        if (v->type == RC_N_SEQ)
            rc_err(s->L, v, "%s: expected a point [x, z] in m, found a sequence of %d items", path, v->n);
        else
            rc_err(s->L, v, "%s: expected a point [x, z] in m, found %s", path, rc_describe(v, b, sizeof b));
        return def;
    }
    rc_vec2 p = def;
    char ip[540];
    snprintf(ip, sizeof ip, "%s[0]", path);
    rc_number_node(s, v->vals[0], ip, RC_ANY, "x in m", &p.x);
    snprintf(ip, sizeof ip, "%s[1]", path);
    rc_number_node(s, v->vals[1], ip, RC_ANY, "z in m", &p.z);
    return p;
}

const rc_node *rc_string_node(rc_scope *s, const char *key, bool required, const char *what)
{
    char path[512], b[300];
    const rc_node *v = rc_find(s, key, path, sizeof path);
    if (!v) {
        if (required && s->map)
            rc_err(s->L, s->map, "%s: expected %s, found nothing (missing key)", path, what);
        return NULL;
    }
    if (v->type != RC_N_SCALAR) {
        rc_err(s->L, v, "%s: expected %s, found %s", path, what, rc_describe(v, b, sizeof b));
        return NULL;
    }
    return v;
}

/* `name`, or the file's stem when absent. */
void rc_read_name(rc_scope *top, const char *path, const char *what, char *out, size_t n)
{
    const rc_node *nm = rc_string_node(top, "name", false, what);
    if (nm) {
        snprintf(out, n, "%s", nm->text);
        return;
    }
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    snprintf(out, n, "%.*s", (int)strcspn(base, "."), base);
}
void rc_text_field(rc_scope *s, const char *key, char *out, size_t n)
{
    const rc_node *v = rc_string_node(s, key, false, "text");
    if (!v) return;
    if (strlen(v->text) >= n) {
        char path[512];
        rc_join_path(path, sizeof path, s->path, key);
        rc_err(s->L, v, "%s: expected at most %zu characters, found %zu", path, n - 1, strlen(v->text));
        return;
    }
    snprintf(out, n, "%s", v->text);
}

int rc_number_list(rc_scope *s, const char *key, double *out, int max, rc_sign_rule rule, const char *what)
{
    char path[512], b[300];
    const rc_node *v = rc_find(s, key, path, sizeof path);
    if (!v) return 0;
    if (v->type != RC_N_SEQ || v->n < 1 || v->n > max) {
        rc_err(s->L, v, "%s: expected a sequence of 1 to %d numbers (%s), found %s", path, max, what,
            v->type == RC_N_SEQ ? "another length" : rc_describe(v, b, sizeof b));
        return 0;
    }
    for (int i = 0; i < v->n; i++) {
        char ip[540];
        snprintf(ip, sizeof ip, "%s[%d]", path, i);
        if (!rc_number_node(s, v->vals[i], ip, rule, what, &out[i])) return 0;
    }
    return v->n;
}

int rc_string_list(rc_scope *s, const char *key, char (*out)[64], int max)
{
    char path[512], b[300];
    const rc_node *v = rc_find(s, key, path, sizeof path);
    if (!v) return 0;
    if (v->type != RC_N_SEQ || v->n > max) {
        rc_err(s->L, v, "%s: expected a sequence of up to %d names, found %s", path, max,
            v->type == RC_N_SEQ ? "more" : rc_describe(v, b, sizeof b));
        return 0;
    }
    for (int i = 0; i < v->n; i++) {
        const rc_node *e = v->vals[i];
        if (e->type != RC_N_SCALAR || strlen(e->text) >= 64) {
            rc_err(s->L, e, "%s[%d]: expected a name, found %s", path, i, rc_describe(e, b, sizeof b));
            return 0;
        }
        snprintf(out[i], 64, "%s", e->text);
    }
    return v->n;
}

bool rc_bool_field(rc_scope *s, const char *key, bool def)
{
    char path[512], b[300];
    const rc_node *v = rc_find(s, key, path, sizeof path);
    if (!v) return def;
    if (v->type == RC_N_SCALAR && v->plain && (!strcmp(v->text, "true") || !strcmp(v->text, "false")))
        return !strcmp(v->text, "true");
    rc_err(s->L, v, "%s: expected true or false, found %s", path, rc_describe(v, b, sizeof b));
    return def;
}
