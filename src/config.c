/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Vehicle files: libyaml document -> node tree with marks -> `extends`
 * deep merge -> strict schema walk into rc_vehicle. Every problem is
 * collected as "file:line:col: error: key.path: expected ..., found ...". */
#include "ridecomfort/config.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#define MAX_EXTENDS 8

typedef enum { N_SCALAR, N_MAP, N_SEQ } node_type;

typedef struct node node;
struct node {
    node_type type;
    const char *file;    /* owned by the loader's file list */
    int line, col;       /* 1-based */
    char *text;          /* scalar value */
    bool plain;          /* unquoted scalar */
    int n;               /* map pairs or sequence items */
    node **keys;         /* map keys (scalars) */
    node **vals;         /* map values or sequence items */
};

typedef struct {
    rc_diag_list *diags;
    char **files;        /* every file name loaded, for node->file */
    int n_files;
    int errors;
    char extends[256];   /* the first file's `extends`, as written */
} loader;

static void err(loader *L, const node *at, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void err(loader *L, const node *at, const char *fmt, ...)
{
    char buf[900];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    rc_diag_add(L->diags, at ? at->file : NULL, at ? at->line : 0, at ? at->col : 0, "%s", buf);
    L->errors++;
}


static void node_free(node *n)
{
    if (!n) return;
    free(n->text);
    for (int i = 0; i < n->n; i++) {
        if (n->keys) node_free(n->keys[i]);
        node_free(n->vals[i]);
    }
    free(n->keys);
    free(n->vals);
    free(n);
}

static const char *intern_file(loader *L, const char *path)
{
    char **f = realloc(L->files, (size_t)(L->n_files + 1) * sizeof *f);
    if (!f) return path;
    L->files = f;
    f[L->n_files] = strdup(path);
    return f[L->n_files++];
}

/* ---- YAML document to node tree ---- */

static node *convert(loader *L, yaml_document_t *doc, yaml_node_t *yn, const char *file,
                     const char *path, int depth);

static void join_path(char *out, size_t n, const char *path, const char *key)
{
    if (path[0]) snprintf(out, n, "%s.%s", path, key);
    else snprintf(out, n, "%s", key);
}

static node *convert(loader *L, yaml_document_t *doc, yaml_node_t *yn, const char *file,
                     const char *path, int depth)
{
    node *n = calloc(1, sizeof *n);
    if (!n) return NULL;
    n->file = file;
    n->line = (int)yn->start_mark.line + 1;
    n->col = (int)yn->start_mark.column + 1;
    if (depth > 64) { err(L, n, "%s: expected at most 64 levels of nesting, found more", path); return n; }
    switch (yn->type) {
    case YAML_SCALAR_NODE:
        n->type = N_SCALAR;
        n->text = malloc(yn->data.scalar.length + 1);
        if (n->text) {
            memcpy(n->text, yn->data.scalar.value, yn->data.scalar.length);
            n->text[yn->data.scalar.length] = 0;
        }
        n->plain = yn->data.scalar.style == YAML_PLAIN_SCALAR_STYLE;
        break;
    case YAML_SEQUENCE_NODE: {
        n->type = N_SEQ;
        int cnt = (int)(yn->data.sequence.items.top - yn->data.sequence.items.start);
        n->vals = calloc((size_t)cnt + 1, sizeof *n->vals);
        for (int i = 0; i < cnt && n->vals; i++) {
            char p[512];
            snprintf(p, sizeof p, "%s[%d]", path, i);
            yaml_node_t *c = yaml_document_get_node(doc, yn->data.sequence.items.start[i]);
            n->vals[n->n++] = convert(L, doc, c, file, p, depth + 1);
        }
        break;
    }
    case YAML_MAPPING_NODE: {
        n->type = N_MAP;
        int cnt = (int)(yn->data.mapping.pairs.top - yn->data.mapping.pairs.start);
        n->keys = calloc((size_t)cnt + 1, sizeof *n->keys);
        n->vals = calloc((size_t)cnt + 1, sizeof *n->vals);
        if (!n->keys || !n->vals) break;
        for (int i = 0; i < cnt; i++) {
            yaml_node_pair_t *pr = &yn->data.mapping.pairs.start[i];
            yaml_node_t *k = yaml_document_get_node(doc, pr->key);
            yaml_node_t *v = yaml_document_get_node(doc, pr->value);
            if (k->type != YAML_SCALAR_NODE) {
                node tmp = { .file = file, .line = (int)k->start_mark.line + 1,
                             .col = (int)k->start_mark.column + 1 };
                err(L, &tmp, "%s: expected a plain key, found a %s as key", path[0] ? path : "(top level)",
                    k->type == YAML_MAPPING_NODE ? "mapping" : "sequence");
                continue;
            }
            const char *key = (const char *)k->data.scalar.value;
            char p[512];
            join_path(p, sizeof p, path, key);
            int dup = -1;
            for (int j = 0; j < n->n; j++)
                if (strcmp(n->keys[j]->text, key) == 0) dup = j;
            if (dup >= 0) {
                node tmp = { .file = file, .line = (int)k->start_mark.line + 1,
                             .col = (int)k->start_mark.column + 1 };
                err(L, &tmp, "%s: expected a unique key, found a duplicate (first defined at line %d, column %d)",
                    p, n->keys[dup]->line, n->keys[dup]->col);
                continue;
            }
            n->keys[n->n] = convert(L, doc, k, file, p, depth + 1);
            n->vals[n->n] = convert(L, doc, v, file, p, depth + 1);
            n->n++;
        }
        break;
    }
    default:
        n->type = N_SCALAR;
        n->text = strdup("");
        break;
    }
    return n;
}

static node *parse_file(loader *L, const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        rc_diag_add(L->diags, path, 0, 0, "cannot open: %s", strerror(errno));
        L->errors++;
        return NULL;
    }
    const char *file = intern_file(L, path);
    yaml_parser_t parser;
    yaml_document_t doc;
    yaml_parser_initialize(&parser);
    yaml_parser_set_input_file(&parser, f);
    node *root = NULL;
    if (!yaml_parser_load(&parser, &doc)) {
        node at = { .file = file, .line = (int)parser.problem_mark.line + 1,
                    .col = (int)parser.problem_mark.column + 1 };
        if (parser.context)
            err(L, &at, "YAML syntax: expected well-formed YAML, found '%s' %s started at line %d, column %d",
                parser.problem, parser.context, (int)parser.context_mark.line + 1,
                (int)parser.context_mark.column + 1);
        else
            err(L, &at, "YAML syntax: expected well-formed YAML, found '%s'",
                parser.problem ? parser.problem : "unreadable input");
    } else {
        yaml_node_t *yr = yaml_document_get_root_node(&doc);
        if (!yr) {
            node at = { .file = file, .line = 1, .col = 1 };
            err(L, &at, "(top level): expected a mapping of vehicle data, found an empty document");
        } else {
            root = convert(L, &doc, yr, file, "", 0);
            if (root && root->type != N_MAP) {
                err(L, root, "(top level): expected a mapping of vehicle data, found a %s",
                    root->type == N_SEQ ? "sequence" : "scalar");
                node_free(root);
                root = NULL;
            }
        }
        yaml_document_delete(&doc);
    }
    yaml_parser_delete(&parser);
    fclose(f);
    return root;
}

/* ---- extends: deep merge ---- */

static int map_find(const node *m, const char *key)
{
    for (int i = 0; i < m->n; i++)
        if (strcmp(m->keys[i]->text, key) == 0) return i;
    return -1;
}

/* Remove pair j of a map, freeing it. */
static void map_remove(node *m, int j)
{
    node_free(m->keys[j]);
    node_free(m->vals[j]);
    for (int k = j + 1; k < m->n; k++) {
        m->keys[k - 1] = m->keys[k];
        m->vals[k - 1] = m->vals[k];
    }
    m->n--;
}

static bool is_null(const node *n)
{
    return n->type == N_SCALAR && n->plain && (!n->text[0] || !strcmp(n->text, "~") || !strcmp(n->text, "null"));
}

/* Merge `over` into `base` (both maps), as JSON merge patch: mappings merge,
 * null removes the key, anything else replaces. Takes over's children. */
static void merge(node *base, node *over)
{
    for (int i = 0; i < over->n; i++) {
        int j = map_find(base, over->keys[i]->text);
        if (j >= 0 && is_null(over->vals[i])) {
            map_remove(base, j);
            node_free(over->keys[i]);
            node_free(over->vals[i]);
        } else if (j >= 0 && base->vals[j]->type == N_MAP && over->vals[i]->type == N_MAP) {
            merge(base->vals[j], over->vals[i]);
            node_free(over->keys[i]);
        } else if (j >= 0) {
            node_free(base->vals[j]);
            node_free(base->keys[j]);
            base->keys[j] = over->keys[i];
            base->vals[j] = over->vals[i];
        } else {
            node **k = realloc(base->keys, (size_t)(base->n + 1) * sizeof *k);
            if (k) base->keys = k;
            node **v = realloc(base->vals, (size_t)(base->n + 1) * sizeof *v);
            if (v) base->vals = v;
            if (!k || !v) { node_free(over->keys[i]); node_free(over->vals[i]); continue; }
            base->keys[base->n] = over->keys[i];
            base->vals[base->n] = over->vals[i];
            base->n++;
        }
        over->keys[i] = over->vals[i] = NULL;
    }
    over->n = 0;
    node_free(over);
}

/* A path written in file `from`, resolved relative to that file's directory. */
static void relative_to(const char *from, const char *rel, char *out, size_t n)
{
    const char *slash = strrchr(from, '/');
    if (rel[0] == '/' || !slash) snprintf(out, n, "%s", rel);
    else snprintf(out, n, "%.*s/%s", (int)(slash - from), from, rel);
}

static node *load_tree(loader *L, const char *path, int depth)
{
    node *root = parse_file(L, path);
    if (!root) return NULL;
    int e = map_find(root, "extends");
    if (e < 0) return root;
    node *ext = root->vals[e];
    if (ext->type != N_SCALAR || !ext->text[0]) {
        err(L, ext, "extends: expected the path of a vehicle file, found a %s",
            ext->type == N_SCALAR ? "empty value" : ext->type == N_MAP ? "mapping" : "sequence");
        node_free(root);
        return NULL;
    }
    if (depth >= MAX_EXTENDS) {
        err(L, ext, "extends: expected at most %d nested extends, found more (a cycle?)", MAX_EXTENDS);
        node_free(root);
        return NULL;
    }
    char base_path[4096];
    relative_to(path, ext->text, base_path, sizeof base_path);
    if (depth == 0) snprintf(L->extends, sizeof L->extends, "%s", ext->text);
    int before = L->errors;
    node *base = load_tree(L, base_path, depth + 1);
    if (!base) {
        if (L->errors == before + 1 && L->diags->n > 0) {
            /* point the unreadable-file error at the extends key */
            rc_diag *d = &L->diags->items[L->diags->n - 1];
            if (d->line == 0) {
                char msg[900];
                snprintf(msg, sizeof msg, "extends: expected a readable vehicle file, found '%s' (%s)",
                         ext->text, d->message);
                L->diags->n--;
                free(d->file); free(d->message); free(d->source);
                err(L, ext, "%s", msg);
            }
        }
        node_free(root);
        return NULL;
    }
    map_remove(root, e); /* `extends` itself is not merged */
    merge(base, root);
    return base;
}

/* ---- schema walk ---- */

typedef struct {
    loader *L;
    const node *map;
    char path[256];
    const char *const *allowed; /* NULL-terminated */
} scope;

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

static void check_keys(scope *s)
{
    if (!s->map) return;
    for (int i = 0; i < s->map->n; i++) {
        const char *k = s->map->keys[i]->text;
        int ok = 0, best = 99;
        const char *sugg = NULL;
        for (const char *const *a = s->allowed; *a; a++) {
            if (strcmp(*a, k) == 0) { ok = 1; break; }
            int dd = edit_distance(*a, k);
            if (dd < best) { best = dd; sugg = *a; }
        }
        if (ok) continue;
        char p[512];
        join_path(p, sizeof p, s->path, k);
        int limit = (int)strlen(k) / 3 + 1;
        if (sugg && best <= limit)
            err(s->L, s->map->keys[i], "%s: expected a known key (did you mean '%s'?), found unknown key '%s'",
                p, sugg, k);
        else {
            char list[400] = "";
            for (const char *const *a = s->allowed; *a; a++) {
                if (strlen(list) + strlen(*a) + 3 >= sizeof list) break;
                if (list[0]) strcat(list, ", ");
                strcat(list, *a);
            }
            err(s->L, s->map->keys[i], "%s: expected one of %s, found unknown key '%s'", p, list, k);
        }
    }
}

static const char *describe(const node *n, char *buf, size_t sz)
{
    if (n->type == N_MAP) return "a mapping";
    if (n->type == N_SEQ) return "a sequence";
    if (n->plain && (n->text[0] == 0 || !strcmp(n->text, "~") || !strcmp(n->text, "null")))
        return "null";
    snprintf(buf, sz, n->plain ? "'%s'" : "the string \"%s\"", n->text);
    return buf;
}

static bool open_scope(scope *parent, scope *child, const char *key, bool required,
                       const char *const *allowed)
{
    memset(child, 0, sizeof *child);
    child->L = parent->L;
    child->allowed = allowed;
    join_path(child->path, sizeof child->path, parent->path, key);
    int i = parent->map ? map_find(parent->map, key) : -1;
    if (i < 0) {
        if (required && parent->map)
            err(parent->L, parent->map, "%s: expected a mapping, found nothing (missing key)", child->path);
        return false;
    }
    const node *v = parent->map->vals[i];
    if (v->type != N_MAP) {
        char b[300];
        err(parent->L, v, "%s: expected a mapping, found %s", child->path, describe(v, b, sizeof b));
        return false;
    }
    child->map = v;
    check_keys(child);
    return true;
}

typedef enum { ANY, POSITIVE, NONNEG } sign_rule;

/* Parse a plain scalar as a finite number; 0 and a reason otherwise. */
static int parse_number(const node *n, double *out, const char **why)
{
    *why = NULL;
    if (n->type != N_SCALAR || !n->plain) return 0;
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

static const node *find(scope *s, const char *key, char *path, size_t n)
{
    join_path(path, n, s->path, key);
    if (!s->map) return NULL;
    int i = map_find(s->map, key);
    return i < 0 ? NULL : s->map->vals[i];
}

static bool number_node(scope *s, const node *v, const char *path, sign_rule rule,
                        const char *what, double *out)
{
    char b[300];
    const char *why;
    double x;
    if (!parse_number(v, &x, &why)) {
        if (why)
            err(s->L, v, "%s: expected a finite number (%s), found %s '%s'", path, what, why, v->text);
        else
            err(s->L, v, "%s: expected a number (%s), found %s", path, what, describe(v, b, sizeof b));
        return false;
    }
    if (rule == POSITIVE && !(x > 0)) {
        err(s->L, v, "%s: expected a positive number (%s), found %s", path, what, v->text);
        return false;
    }
    if (rule == NONNEG && !(x >= 0)) {
        err(s->L, v, "%s: expected a non-negative number (%s), found %s", path, what, v->text);
        return false;
    }
    *out = x;
    return true;
}

/* A number at key; missing: error if required, else the default. */
static double number(scope *s, const char *key, bool required, double def, sign_rule rule,
                     const char *what)
{
    char path[512];
    const node *v = find(s, key, path, sizeof path);
    if (!v) {
        if (required && s->map)
            err(s->L, s->map, "%s: expected a number (%s), found nothing (missing key)", path, what);
        return def;
    }
    double x = def;
    number_node(s, v, path, rule, what, &x);
    return x;
}

static bool has(scope *s, const char *key) { return s->map && map_find(s->map, key) >= 0; }

static rc_vec2 point2(scope *s, const char *key, bool required, rc_vec2 def)
{
    char path[512], b[300];
    const node *v = find(s, key, path, sizeof path);
    if (!v) {
        if (required && s->map)
            err(s->L, s->map, "%s: expected a point [x, z] in m, found nothing (missing key)", path);
        return def;
    }
    if (v->type != N_SEQ || v->n != 2) {
        if (v->type == N_SEQ)
            err(s->L, v, "%s: expected a point [x, z] in m, found a sequence of %d items", path, v->n);
        else
            err(s->L, v, "%s: expected a point [x, z] in m, found %s", path, describe(v, b, sizeof b));
        return def;
    }
    rc_vec2 p = def;
    char ip[540];
    snprintf(ip, sizeof ip, "%s[0]", path);
    number_node(s, v->vals[0], ip, ANY, "x in m", &p.x);
    snprintf(ip, sizeof ip, "%s[1]", path);
    number_node(s, v->vals[1], ip, ANY, "z in m", &p.z);
    return p;
}

static const node *string_node(scope *s, const char *key, bool required, const char *what)
{
    char path[512], b[300];
    const node *v = find(s, key, path, sizeof path);
    if (!v) {
        if (required && s->map)
            err(s->L, s->map, "%s: expected %s, found nothing (missing key)", path, what);
        return NULL;
    }
    if (v->type != N_SCALAR) {
        err(s->L, v, "%s: expected %s, found %s", path, what, describe(v, b, sizeof b));
        return NULL;
    }
    return v;
}

static const char *const body_keys[] = { "mass", "center_of_mass", "pitch_inertia", NULL };

static void read_body(scope *parent, const char *key, rc_body *b, bool mass_positive)
{
    scope s;
    open_scope(parent, &s, key, true, body_keys);
    b->mass = number(&s, "mass", true, 1, mass_positive ? POSITIVE : NONNEG, "mass in kg");
    b->com = point2(&s, "center_of_mass", true, b->com);
    b->inertia = number(&s, "pitch_inertia", true, 0, NONNEG, "pitch inertia about the centre of mass in kg m^2");
}

static void read_wheel(scope *parent, const char *key, rc_wheel *w)
{
    static const char *const keys[] = { "radius", "mass", "spin_inertia", NULL };
    scope s;
    open_scope(parent, &s, key, true, keys);
    w->radius = number(&s, "radius", true, 0.3, POSITIVE, "unloaded radius in m");
    w->mass = number(&s, "mass", true, 1, POSITIVE, "mass in kg");
    w->spin_inertia = number(&s, "spin_inertia", true, 0.1, POSITIVE, "spin inertia in kg m^2");
}

static void read_tyre(scope *parent, const char *key, rc_tyre *t)
{
    static const char *const keys[] = { "radial_stiffness", "radial_damping", "slip_stiffness",
                                        "rolling_resistance", NULL };
    scope s;
    open_scope(parent, &s, key, true, keys);
    t->radial_stiffness = number(&s, "radial_stiffness", true, 1e5, POSITIVE, "radial stiffness in N/m");
    t->radial_damping = number(&s, "radial_damping", false, 0, NONNEG, "radial damping in N s/m");
    t->slip_stiffness = number(&s, "slip_stiffness", true, 0, NONNEG, "longitudinal slip stiffness in N per unit slip");
    t->rolling_resistance = number(&s, "rolling_resistance", false, 0, NONNEG, "rolling resistance coefficient");
}

/* Progressive spring: [[travel m, force N], ...] from travel 0, both increasing. */
static void read_curve(scope *s, rc_suspension *p)
{
    char path[512], b[300];
    const node *v = find(s, "curve", path, sizeof path);
    if (!v) return;
    if (v->type != N_SEQ || v->n < 2 || v->n > RC_MAX_CURVE) {
        err(s->L, v, "%s: expected a sequence of 2 to %d [travel m, force N] pairs, found %s", path,
            RC_MAX_CURVE, v->type == N_SEQ ? "a sequence of another length" : describe(v, b, sizeof b));
        return;
    }
    int ok = 1;
    for (int i = 0; i < v->n; i++) {
        const node *pr = v->vals[i];
        char ip[540];
        snprintf(ip, sizeof ip, "%s[%d]", path, i);
        if (pr->type != N_SEQ || pr->n != 2) {
            err(s->L, pr, "%s: expected a [travel m, force N] pair, found %s", ip,
                pr->type == N_SEQ ? "a sequence of another length" : describe(pr, b, sizeof b));
            ok = 0;
            continue;
        }
        char jp[560];
        snprintf(jp, sizeof jp, "%s[0]", ip);
        ok &= number_node(s, pr->vals[0], jp, NONNEG, "travel in m", &p->curve_travel[i]);
        snprintf(jp, sizeof jp, "%s[1]", ip);
        ok &= number_node(s, pr->vals[1], jp, NONNEG, "spring force in N", &p->curve_force[i]);
        if (ok && i == 0 && p->curve_travel[0] != 0) {
            err(s->L, pr, "%s: expected the first travel to be 0 (full extension), found %s", ip, pr->vals[0]->text);
            ok = 0;
        }
        if (ok && i > 0 && !(p->curve_travel[i] > p->curve_travel[i - 1] && p->curve_force[i] > p->curve_force[i - 1])) {
            err(s->L, pr, "%s: expected travel and force to increase, found [%s, %s] after [%g, %g]", ip,
                pr->vals[0]->text, pr->vals[1]->text, p->curve_travel[i - 1], p->curve_force[i - 1]);
            ok = 0;
        }
    }
    if (ok) p->n_curve = v->n;
}

static void read_suspension(scope *parent, const char *key, rc_suspension *p, bool rear)
{
    static const char *const front_keys[] = { "stiffness", "preload", "free_length", "installed_length",
                                              "curve", "damping", "stroke", "bumper_stiffness", NULL };
    static const char *const rear_keys[] = { "stiffness", "preload", "free_length", "curve", "damping",
                                             "stroke", "bumper_stiffness", "upper_mount", "lower_mount",
                                             "damper_upper_mount", "damper_lower_mount", NULL };
    scope s;
    open_scope(parent, &s, key, true, rear ? rear_keys : front_keys);
    if (rear) {
        p->upper_mount = point2(&s, "upper_mount", true, p->upper_mount);
        p->lower_mount = point2(&s, "lower_mount", true, p->lower_mount);
        bool du = has(&s, "damper_upper_mount"), dl = has(&s, "damper_lower_mount");
        if (du || dl) {
            p->separate_damper = true;
            p->damper_upper_mount = point2(&s, "damper_upper_mount", true, p->upper_mount);
            p->damper_lower_mount = point2(&s, "damper_lower_mount", true, p->lower_mount);
        }
    }
    read_curve(&s, p);
    bool curve = has(&s, "curve");
    if (curve) {
        static const char *const exclusive[] = { "stiffness", "preload", "free_length", NULL };
        for (const char *const *k = exclusive; *k; k++)
            if (has(&s, *k)) {
                char path[512];
                const node *v = find(&s, *k, path, sizeof path);
                err(s.L, v, "%s: expected either a curve or a linear spring, found both (%s.curve is given)",
                    path, s.path);
            }
    } else {
        p->stiffness = number(&s, "stiffness", true, 1e4, POSITIVE, "spring stiffness in N/m");
        if (has(&s, "preload") && has(&s, "free_length")) {
            char path[512];
            const node *v = find(&s, "free_length", path, sizeof path);
            err(s.L, v, "%s: expected either preload or free_length, found both", path);
        } else if (has(&s, "free_length")) {
            double fl = number(&s, "free_length", true, 0, POSITIVE, "spring free length in m");
            double inst;
            if (rear) inst = hypot(p->upper_mount.x - p->lower_mount.x, p->upper_mount.z - p->lower_mount.z);
            else inst = number(&s, "installed_length", true, fl, POSITIVE, "spring length at full extension in m");
            p->preload = p->stiffness * (fl - inst);
            if (p->preload < 0) {
                char path[512];
                const node *v = find(&s, "free_length", path, sizeof path);
                err(s.L, v, "%s: expected a free length of at least the installed length %.4g m, found %s",
                    path, inst, v->text);
            }
        } else {
            p->preload = number(&s, "preload", false, 0, NONNEG, "spring force at full extension in N");
        }
    }
    if (!rear && has(&s, "installed_length") && !has(&s, "free_length")) {
        char path[512];
        const node *v = find(&s, "installed_length", path, sizeof path);
        err(s.L, v, "%s: expected together with free_length, found it alone", path);
    }
    p->damping = number(&s, "damping", true, 0, NONNEG, "damping coefficient in N s/m");
    p->stroke = number(&s, "stroke", true, 0.1, POSITIVE, "travel to the bump stop in m");
    p->bumper_stiffness = number(&s, "bumper_stiffness", false, 1e6, POSITIVE, "stop stiffness in N/m");
}

static void read_points(scope *parent, rc_vehicle *v)
{
    scope s;
    static const char *const none[] = { NULL };
    memset(&s, 0, sizeof s);
    s.L = parent->L;
    s.allowed = none;
    char path[512], b[300];
    const node *m = find(parent, "comfort_points", path, sizeof path);
    snprintf(s.path, sizeof s.path, "%s", path);
    if (!m) {
        err(parent->L, parent->map, "comfort_points: expected a mapping with at least 'saddle', found nothing (missing key)");
        return;
    }
    if (m->type != N_MAP) {
        err(parent->L, m, "comfort_points: expected a mapping of named points, found %s", describe(m, b, sizeof b));
        return;
    }
    static const char *const keys[] = { "body", "position", NULL };
    static const char *const bodies[] = { "frame", "swingarm", "fork", "rear_wheel", "front_wheel", NULL };
    for (int i = 0; i < m->n; i++) {
        const char *name = m->keys[i]->text;
        scope ps;
        scope holder = { .L = parent->L, .map = m };
        snprintf(holder.path, sizeof holder.path, "comfort_points");
        if (!open_scope(&holder, &ps, name, true, keys)) continue;
        if (v->n_points >= RC_MAX_POINTS) {
            err(parent->L, m->keys[i], "%s: expected at most %d comfort points, found more", ps.path, RC_MAX_POINTS);
            break;
        }
        if (strlen(name) >= RC_NAME_LEN || !name[0]) {
            err(parent->L, m->keys[i], "%s: expected a name of 1 to %d characters, found %zu", ps.path,
                RC_NAME_LEN - 1, strlen(name));
            continue;
        }
        rc_comfort_point *cp = &v->points[v->n_points];
        snprintf(cp->name, sizeof cp->name, "%s", name);
        cp->body = RC_BODY_FRAME;
        const node *bn = string_node(&ps, "body", false, "a body name (frame, swingarm, fork, rear_wheel, front_wheel)");
        if (bn) {
            int found = -1;
            for (int k = 0; bodies[k]; k++)
                if (strcmp(bodies[k], bn->text) == 0) found = k;
            if (found < 0) {
                char bp[600];
                snprintf(bp, sizeof bp, "%s.body", ps.path);
                err(parent->L, bn, "%s: expected one of frame, swingarm, fork, rear_wheel, front_wheel, found %s",
                    bp, describe(bn, b, sizeof b));
            } else {
                cp->body = (rc_body_id)found;
            }
        }
        cp->position = point2(&ps, "position", true, cp->position);
        v->n_points++;
    }
    if (rc_vehicle_find_point(v, "saddle") < 0)
        err(parent->L, m, "comfort_points.saddle: expected a saddle point, found nothing (missing key)");
}

/* `name`, or the file's stem when absent. */
static void read_name(scope *top, const char *path, const char *what, char *out, size_t n)
{
    const node *nm = string_node(top, "name", false, what);
    if (nm) {
        snprintf(out, n, "%s", nm->text);
        return;
    }
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    snprintf(out, n, "%.*s", (int)strcspn(base, "."), base);
}

/* The end of every load: errors decide the status; everything is freed. */
static rc_status finish_loading(loader *L, node *root, const char *path, rc_status st)
{
    if (st == RC_OK && L->errors) st = RC_ERR_INPUT;
    node_free(root);
    for (int i = 0; i < L->n_files; i++) free(L->files[i]);
    free(L->files);
    if (st != RC_OK && L->diags->n == 0) rc_diag_add(L->diags, path, 0, 0, "could not be read");
    return st;
}

/* The status of a file that could not be parsed: unreadable (no mark) or invalid. */
static rc_status parse_status(const loader *L)
{
    return (L->diags->n && L->diags->items[L->diags->n - 1].line == 0) ? RC_ERR_IO : RC_ERR_INPUT;
}

/* Physical consistency of values that are each valid on their own. */
static void check_physics(loader *L, const node *root, rc_vehicle *v)
{
    if (L->errors) return;
    char path[512];
    scope top = { .L = L, .map = root };
    scope g = top;
    int gi = map_find(root, "geometry");
    g.map = root->vals[gi];
    snprintf(g.path, sizeof g.path, "geometry");
    if (v->front_wheel.radius + v->rear_wheel.radius >= v->wheelbase) {
        const node *n = find(&g, "wheelbase", path, sizeof path);
        err(L, n, "%s: expected more than the sum of the wheel radii (%.4g m), found %s", path,
            v->front_wheel.radius + v->rear_wheel.radius, n->text);
    }
    if (!(v->swingarm_pivot.x > 0 && v->swingarm_pivot.x < v->wheelbase)) {
        const node *n = find(&g, "swingarm_pivot", path, sizeof path);
        err(L, n, "%s: expected a pivot between the axles (0 < x < %.4g m), found x = %g", path,
            v->wheelbase, v->swingarm_pivot.x);
    }
    if (fabs(v->fork_offset) >= v->front_wheel.radius) {
        const node *n = find(&g, "fork_offset", path, sizeof path);
        err(L, n, "%s: expected less than the front wheel radius (%.4g m), found %s", path,
            v->front_wheel.radius, n->text);
    }
    double len = hypot(v->rear.upper_mount.x - v->rear.lower_mount.x, v->rear.upper_mount.z - v->rear.lower_mount.z);
    int si = map_find(root, "suspension");
    const node *sr = root->vals[si]->vals[map_find(root->vals[si], "rear")];
    scope rs = { .L = L, .map = sr };
    snprintf(rs.path, sizeof rs.path, "suspension.rear");
    if (len <= v->rear.stroke) {
        const node *n = find(&rs, "lower_mount", path, sizeof path);
        err(L, n, "%s: expected a shock longer than its stroke (%.4g m), found length %.4g m", path,
            v->rear.stroke, len);
    }
}

rc_status rc_config_load_vehicle(const char *path, rc_vehicle *v, rc_diag_list *diags)
{
    memset(v, 0, sizeof *v);
    loader L = { .diags = diags };
    node *root = load_tree(&L, path, 0);
    rc_status st = RC_OK;
    if (!root) {
        st = parse_status(&L);
        goto done;
    }
    static const char *const top_keys[] = { "name", "geometry", "bodies", "wheels", "suspension", "tyres",
                                            "aerodynamics", "drive", "comfort_points", NULL };
    scope top = { .L = &L, .map = root, .allowed = top_keys };
    check_keys(&top);

    read_name(&top, path, "a vehicle name", v->name, sizeof v->name);
    snprintf(v->based_on, sizeof v->based_on, "%s", L.extends);

    static const char *const geo_keys[] = { "wheelbase", "caster_angle", "fork_offset", "swingarm_pivot", NULL };
    scope s;
    open_scope(&top, &s, "geometry", true, geo_keys);
    v->wheelbase = number(&s, "wheelbase", true, 1.4, POSITIVE, "wheelbase in m");
    v->caster = number(&s, "caster_angle", true, 0.45, NONNEG, "steering axis angle from vertical in rad");
    if (v->caster >= 1.2) {
        char p[512];
        err(&L, find(&s, "caster_angle", p, sizeof p), "%s: expected an angle in rad below 1.2 (69 deg), found %g", p, v->caster);
    }
    v->fork_offset = number(&s, "fork_offset", true, 0.03, ANY, "fork offset in m");
    v->swingarm_pivot = point2(&s, "swingarm_pivot", true, v->swingarm_pivot);

    static const char *const body_names[] = { "frame", "rider", "swingarm", "fork", NULL };
    open_scope(&top, &s, "bodies", true, body_names);
    read_body(&s, "frame", &v->frame, true);
    read_body(&s, "rider", &v->rider, false);
    read_body(&s, "swingarm", &v->swingarm, true);
    read_body(&s, "fork", &v->fork, true);

    static const char *const ends[] = { "front", "rear", NULL };
    open_scope(&top, &s, "wheels", true, ends);
    read_wheel(&s, "front", &v->front_wheel);
    read_wheel(&s, "rear", &v->rear_wheel);
    open_scope(&top, &s, "suspension", true, ends);
    read_suspension(&s, "front", &v->front, false);
    read_suspension(&s, "rear", &v->rear, true);
    open_scope(&top, &s, "tyres", true, ends);
    read_tyre(&s, "front", &v->front_tyre);
    read_tyre(&s, "rear", &v->rear_tyre);

    static const char *const aero_keys[] = { "drag_area", "lift_area", "centre_of_pressure", "air_density", NULL };
    open_scope(&top, &s, "aerodynamics", false, aero_keys);
    v->aero.drag_area = number(&s, "drag_area", s.map != NULL, 0, NONNEG, "drag area Cd*A in m^2");
    v->aero.lift_area = number(&s, "lift_area", false, 0, ANY, "lift area Cl*A in m^2, positive upwards");
    rc_vec2 cp0 = { v->wheelbase / 2, 0.8 };
    v->aero.centre_of_pressure = point2(&s, "centre_of_pressure", s.map != NULL, cp0);
    v->aero.air_density = number(&s, "air_density", false, 1.2, POSITIVE, "air density in kg/m^3");

    static const char *const drive_keys[] = { "reaction", NULL };
    open_scope(&top, &s, "drive", false, drive_keys);
    const node *rn = string_node(&s, "reaction", false, "swingarm or frame");
    if (rn) {
        if (strcmp(rn->text, "frame") == 0) v->drive_reaction_on_frame = true;
        else if (strcmp(rn->text, "swingarm") != 0) {
            char b[300];
            err(&L, rn, "drive.reaction: expected swingarm or frame, found %s", describe(rn, b, sizeof b));
        }
    }
    read_points(&top, v);
    check_physics(&L, root, v);
done:
    return finish_loading(&L, root, path, st);
}

/* ---- missions ---- */

/* A CSV speed log (m/s) turned into a histogram density. */
static void read_speed_log(loader *L, const node *at, const char *csv, const char *column, int n_bins,
                           rc_speed_density *d, bool have_min, bool have_max)
{
    FILE *f = fopen(csv, "rb");
    if (!f) {
        err(L, at, "speed.file: expected a readable CSV speed log, found '%s' (%s)", at->text, strerror(errno));
        return;
    }
    const char *file = intern_file(L, csv);
    char line[4096];
    int ln = 0, col = column ? -1 : 0, n = 0, cap = 0;
    double *v = NULL;
    bool header_done = false;
    while (fgets(line, sizeof line, f)) {
        ln++;
        line[strcspn(line, "\r\n")] = 0;
        if (!line[0] || line[0] == '#') continue;
        /* split on commas */
        char *fields[64];
        int nf = 0;
        char *p = line;
        while (nf < 64) {
            fields[nf++] = p;
            char *c = strchr(p, ',');
            if (!c) break;
            *c = 0;
            p = c + 1;
        }
        if (!header_done) {
            header_done = true;
            char *end;
            strtod(fields[0], &end);
            bool numeric = end != fields[0];
            if (!numeric) {
                if (column) {
                    for (int i = 0; i < nf; i++) {
                        char *s = fields[i];
                        while (*s == ' ' || *s == '"') s++;
                        size_t l = strcspn(s, "\" ");
                        if (strlen(column) == l && !strncmp(s, column, l)) col = i;
                    }
                    if (col < 0) {
                        node tmp = { .file = file, .line = ln, .col = 1 };
                        err(L, &tmp, "speed.column: expected a column named '%s' in the header, found none", column);
                        break;
                    }
                } else {
                    col = 0;
                }
                continue;
            }
            if (column) {
                node tmp = { .file = file, .line = ln, .col = 1 };
                err(L, &tmp, "speed.column: expected a header line naming '%s', found numbers", column);
                break;
            }
        }
        if (col >= nf) {
            node tmp = { .file = file, .line = ln, .col = (int)strlen(line) + 1 };
            err(L, &tmp, "speed log: expected at least %d columns, found %d", col + 1, nf);
            break;
        }
        char *end;
        errno = 0;
        double x = strtod(fields[col], &end);
        while (*end == ' ') end++;
        if (end == fields[col] || *end || !isfinite(x) || x < 0) {
            node tmp = { .file = file, .line = ln, .col = (int)(fields[col] - line) + 1 };
            err(L, &tmp, "speed log: expected a non-negative speed in m/s, found '%s'", fields[col]);
            break;
        }
        if (n == cap) {
            cap = cap ? 2 * cap : 256;
            double *nv = realloc(v, (size_t)cap * sizeof *nv);
            if (!nv) break;
            v = nv;
        }
        v[n++] = x;
    }
    fclose(f);
    if (L->errors) { free(v); return; }
    if (n < 2) {
        node tmp = { .file = file, .line = ln > 0 ? ln : 1, .col = 1 };
        err(L, &tmp, "speed log: expected at least 2 speeds, found %d", n);
        free(v);
        return;
    }
    double lo = v[0], hi = v[0];
    for (int i = 1; i < n; i++) { lo = fmin(lo, v[i]); hi = fmax(hi, v[i]); }
    if (!have_min) d->vmin = lo;
    if (!have_max) d->vmax = hi;
    if (!(d->vmax > d->vmin)) {
        err(L, at, "speed.file: expected speeds spanning a range, found all at %g m/s", lo);
        free(v);
        return;
    }
    int outside = 0;
    for (int i = 0; i < n; i++) outside += v[i] < d->vmin || v[i] > d->vmax;
    if (outside) {
        err(L, at, "speed.file: expected speeds within [%g, %g] m/s, found %d outside", d->vmin, d->vmax, outside);
        free(v);
        return;
    }
    d->kind = RC_SPEED_HISTOGRAM;
    d->n_bins = n_bins;
    double h = (d->vmax - d->vmin) / n_bins;
    for (int i = 0; i <= n_bins; i++) d->edges[i] = d->vmin + i * h;
    d->edges[n_bins] = d->vmax;
    for (int i = 0; i < n; i++) {
        int b = (int)((v[i] - d->vmin) / h);
        if (b >= n_bins) b = n_bins - 1;
        d->density[b] += 1.0 / (n * h);
    }
    free(v);
}

static void read_speed(scope *top, const char *mission_path, rc_speed_density *d)
{
    static const char *const keys[] = { "min", "max", "distribution", "a", "b", "mean", "std", "edges",
                                        "weights", "file", "column", "bins", NULL };
    scope s;
    open_scope(top, &s, "speed", true, keys);
    if (!s.map) return;
    bool have_min = has(&s, "min"), have_max = has(&s, "max");
    d->vmin = number(&s, "min", false, 5, POSITIVE, "lowest speed in m/s");
    d->vmax = number(&s, "max", false, 35, POSITIVE, "highest speed in m/s");
    const node *dn = string_node(&s, "distribution", true, "uniform, beta, histogram or log");
    if (!dn) return;
    const char *dist = dn->text;
    char path[512], b[300];
    d->kind = RC_SPEED_BETA;
    d->a = d->b = 1;
    if (!strcmp(dist, "uniform")) {
        /* a = b = 1 */
    } else if (!strcmp(dist, "beta")) {
        bool ab = has(&s, "a") || has(&s, "b"), ms = has(&s, "mean") || has(&s, "std");
        if (ab && ms) {
            err(s.L, dn, "speed: expected either a and b or mean and std, found both");
            return;
        }
        if (!ms) {
            d->a = number(&s, "a", true, 1, POSITIVE, "beta exponent a");
            d->b = number(&s, "b", true, 1, POSITIVE, "beta exponent b");
        } else {
            double mu = number(&s, "mean", true, 20, POSITIVE, "mean speed in m/s");
            double sd = number(&s, "std", true, 5, POSITIVE, "speed standard deviation in m/s");
            double L = d->vmax - d->vmin, m1 = (mu - d->vmin) / L, v1 = sd * sd / (L * L);
            double nu = m1 * (1 - m1) / v1 - 1;
            if (s.L->errors) return;
            if (!(m1 > 0 && m1 < 1)) {
                const node *n = find(&s, "mean", path, sizeof path);
                err(s.L, n, "%s: expected a mean inside (%g, %g) m/s, found %s", path, d->vmin, d->vmax, n->text);
            } else if (!(nu > 0)) {
                const node *n = find(&s, "std", path, sizeof path);
                err(s.L, n, "%s: expected a standard deviation below %.4g m/s for this mean and range, found %s",
                    path, sqrt(m1 * (1 - m1)) * L, n->text);
            } else {
                d->a = m1 * nu;
                d->b = (1 - m1) * nu;
            }
        }
    } else if (!strcmp(dist, "histogram")) {
        const node *e = find(&s, "edges", path, sizeof path), *w = NULL;
        char wpath[512];
        w = find(&s, "weights", wpath, sizeof wpath);
        if (!e || !w) {
            err(s.L, s.map, "%s: expected edges and weights for a histogram, found %s missing", s.path,
                !e ? "edges" : "weights");
            return;
        }
        if (e->type != N_SEQ || e->n < 2 || e->n > RC_MAX_BINS + 1) {
            char cnt[48];
            snprintf(cnt, sizeof cnt, "%d speeds", e->n);
            err(s.L, e, "%s: expected a sequence of 2 to %d speeds in m/s, found %s", path, RC_MAX_BINS + 1,
                e->type == N_SEQ ? cnt : describe(e, b, sizeof b));
            return;
        }
        if (w->type != N_SEQ || w->n != e->n - 1) {
            char cnt[32];
            snprintf(cnt, sizeof cnt, "%d", w->n);
            err(s.L, w, "%s: expected %d weights (one per bin), found %s", wpath, e->n - 1,
                w->type == N_SEQ ? cnt : describe(w, b, sizeof b));
            return;
        }
        d->kind = RC_SPEED_HISTOGRAM;
        d->n_bins = w->n;
        double total = 0;
        for (int i = 0; i < e->n; i++) {
            char ip[540];
            snprintf(ip, sizeof ip, "%s[%d]", path, i);
            if (!number_node(&s, e->vals[i], ip, POSITIVE, "speed in m/s", &d->edges[i])) return;
            if (i > 0 && !(d->edges[i] > d->edges[i - 1])) {
                err(s.L, e->vals[i], "%s: expected increasing edges, found %s after %g", ip, e->vals[i]->text,
                    d->edges[i - 1]);
                return;
            }
        }
        for (int i = 0; i < w->n; i++) {
            char ip[540];
            snprintf(ip, sizeof ip, "%s[%d]", wpath, i);
            if (!number_node(&s, w->vals[i], ip, NONNEG, "relative time in the bin", &d->density[i])) return;
            total += d->density[i];
        }
        if (!(total > 0)) {
            err(s.L, w, "%s: expected some positive weight, found all zero", wpath);
            return;
        }
        for (int i = 0; i < d->n_bins; i++) d->density[i] /= total * (d->edges[i + 1] - d->edges[i]);
        if (have_min && d->vmin != d->edges[0]) {
            const node *n = find(&s, "min", path, sizeof path);
            err(s.L, n, "%s: expected the first histogram edge %g, found %s", path, d->edges[0], n->text);
        }
        if (have_max && d->vmax != d->edges[d->n_bins]) {
            const node *n = find(&s, "max", path, sizeof path);
            err(s.L, n, "%s: expected the last histogram edge %g, found %s", path, d->edges[d->n_bins], n->text);
        }
        d->vmin = d->edges[0];
        d->vmax = d->edges[d->n_bins];
        return;
    } else if (!strcmp(dist, "log")) {
        const node *fn = string_node(&s, "file", true, "the path of a CSV speed log");
        const node *cn = string_node(&s, "column", false, "a column name");
        double nb = number(&s, "bins", false, 20, POSITIVE, "number of histogram bins");
        if (!fn || s.L->errors) return;
        if (nb != floor(nb) || nb > RC_MAX_BINS) {
            char p2[512];
            const node *n = find(&s, "bins", p2, sizeof p2);
            err(s.L, n, "%s: expected a whole number of bins up to %d, found %g", p2, RC_MAX_BINS, nb);
            return;
        }
        char csv[4096];
        relative_to(mission_path, fn->text, csv, sizeof csv);
        read_speed_log(s.L, fn, csv, cn ? cn->text : NULL, (int)nb, d, have_min, have_max);
        return;
    } else {
        err(s.L, dn, "speed.distribution: expected uniform, beta, histogram or log, found %s", describe(dn, b, sizeof b));
        return;
    }
    if (!(d->vmax > d->vmin) && !s.L->errors) {
        const node *n = find(&s, "max", path, sizeof path);
        err(s.L, n ? n : s.map, "speed.max: expected more than speed.min (%g m/s), found %g", d->vmin, d->vmax);
    }
}

static void read_weighting(scope *s, const char *key, rc_weighting *w)
{
    char b[300];
    const node *n = string_node(s, key, false, "a weighting (Wk, Wd, Wc, We, Wh or none)");
    if (n && !rc_weighting_parse(n->text, w)) {
        char path[512];
        join_path(path, sizeof path, s->path, key);
        err(s->L, n, "%s: expected Wk, Wd, Wc, We, Wh or none, found %s", path, describe(n, b, sizeof b));
    }
}

rc_status rc_config_load_mission(const char *path, rc_mission *ms, rc_diag_list *diags)
{
    *ms = rc_mission_defaults();
    loader L = { .diags = diags };
    node *root = parse_file(&L, path);
    rc_status st = RC_OK;
    if (!root) {
        st = parse_status(&L);
        goto done;
    }
    static const char *const top_keys[] = { "name", "speed", "road", "weighting", "factors", "frequency_max",
                                            "duration", "quadrature_panels", NULL };
    scope top = { .L = &L, .map = root, .allowed = top_keys };
    check_keys(&top);
    read_name(&top, path, "a mission name", ms->name, sizeof ms->name);
    read_speed(&top, path, &ms->speed);

    static const char *const road_keys[] = { "class", "S0", "n1", "n2", "k0", NULL };
    scope s;
    if (open_scope(&top, &s, "road", true, road_keys)) {
        const node *cn = string_node(&s, "class", false, "a road class");
        bool explicit_ = has(&s, "S0") || has(&s, "n1") || has(&s, "n2") || has(&s, "k0");
        char b[300];
        if (cn && explicit_) {
            err(&L, cn, "road: expected either class or S0, n1, n2, k0, found both");
        } else if (cn) {
            if (rc_road_from_class(cn->text, &ms->road) != RC_OK)
                err(&L, cn, "road.class: expected very_good, good, average, poor, very_poor or ISO 8608 A-H, found %s",
                    describe(cn, b, sizeof b));
        } else {
            snprintf(ms->road.name, sizeof ms->road.name, "explicit");
            ms->road.S0 = number(&s, "S0", true, 64e-6, POSITIVE, "road PSD at k0 in m^2/(rad/m)");
            ms->road.n1 = number(&s, "n1", true, 2, POSITIVE, "exponent below k0");
            ms->road.n2 = number(&s, "n2", true, 1.5, POSITIVE, "exponent above k0");
            ms->road.k0 = number(&s, "k0", true, 1, POSITIVE, "corner wavenumber in rad/m");
        }
    }
    static const char *const w_keys[] = { "x", "z", "hand", NULL };
    if (open_scope(&top, &s, "weighting", false, w_keys)) {
        read_weighting(&s, "x", &ms->weight_x);
        read_weighting(&s, "z", &ms->weight_z);
        read_weighting(&s, "hand", &ms->weight_hand);
    }
    static const char *const f_keys[] = { "kx", "kz", NULL };
    if (open_scope(&top, &s, "factors", false, f_keys)) {
        ms->kx = number(&s, "kx", false, 1.4, NONNEG, "x-axis multiplying factor");
        ms->kz = number(&s, "kz", false, 1.0, NONNEG, "z-axis multiplying factor");
    }
    ms->freq_max = number(&top, "frequency_max", false, 20, POSITIVE, "upper frequency of the ride range in Hz");
    ms->duration = number(&top, "duration", false, 0, POSITIVE, "journey duration in s");
    double qp = number(&top, "quadrature_panels", false, 8, POSITIVE, "Gauss-Legendre panels per speed piece");
    if (qp != floor(qp) || qp > 256) {
        char p2[512];
        const node *n = find(&top, "quadrature_panels", p2, sizeof p2);
        err(&L, n, "%s: expected a whole number up to 256, found %g", p2, qp);
    }
    ms->quad_panels = (int)qp;
done:
    return finish_loading(&L, root, path, st);
}

/* ---- report templates ---- */

const char *rc_figure_kind_name(rc_figure_kind k)
{
    static const char *const names[RC_FIG_COUNT] = {
        "frf", "nyquist", "correlated_frf", "road_psd", "acceleration_psd", "mission_psd",
        "speed_density", "mission_comparison", "weighted_psd", "sensitivity",
    };
    return (k >= 0 && k < RC_FIG_COUNT) ? names[k] : "?";
}

static void text_field(scope *s, const char *key, char *out, size_t n)
{
    const node *v = string_node(s, key, false, "text");
    if (!v) return;
    if (strlen(v->text) >= n) {
        char path[512];
        join_path(path, sizeof path, s->path, key);
        err(s->L, v, "%s: expected at most %zu characters, found %zu", path, n - 1, strlen(v->text));
        return;
    }
    snprintf(out, n, "%s", v->text);
}

static int number_list(scope *s, const char *key, double *out, int max, sign_rule rule, const char *what)
{
    char path[512], b[300];
    const node *v = find(s, key, path, sizeof path);
    if (!v) return 0;
    if (v->type != N_SEQ || v->n < 1 || v->n > max) {
        err(s->L, v, "%s: expected a sequence of 1 to %d numbers (%s), found %s", path, max, what,
            v->type == N_SEQ ? "another length" : describe(v, b, sizeof b));
        return 0;
    }
    for (int i = 0; i < v->n; i++) {
        char ip[540];
        snprintf(ip, sizeof ip, "%s[%d]", path, i);
        if (!number_node(s, v->vals[i], ip, rule, what, &out[i])) return 0;
    }
    return v->n;
}

static int string_list(scope *s, const char *key, char (*out)[64], int max)
{
    char path[512], b[300];
    const node *v = find(s, key, path, sizeof path);
    if (!v) return 0;
    if (v->type != N_SEQ || v->n > max) {
        err(s->L, v, "%s: expected a sequence of up to %d names, found %s", path, max,
            v->type == N_SEQ ? "more" : describe(v, b, sizeof b));
        return 0;
    }
    for (int i = 0; i < v->n; i++) {
        const node *e = v->vals[i];
        if (e->type != N_SCALAR || strlen(e->text) >= 64) {
            err(s->L, e, "%s[%d]: expected a name, found %s", path, i, describe(e, b, sizeof b));
            return 0;
        }
        snprintf(out[i], 64, "%s", e->text);
    }
    return v->n;
}

static bool bool_field(scope *s, const char *key, bool def)
{
    char path[512], b[300];
    const node *v = find(s, key, path, sizeof path);
    if (!v) return def;
    if (v->type == N_SCALAR && v->plain && (!strcmp(v->text, "true") || !strcmp(v->text, "false")))
        return !strcmp(v->text, "true");
    err(s->L, v, "%s: expected true or false, found %s", path, describe(v, b, sizeof b));
    return def;
}

rc_status rc_config_load_template(const char *path, rc_template *t, rc_diag_list *diags)
{
    memset(t, 0, sizeof *t);
    t->frf_speed = 20;
    loader L = { .diags = diags };
    node *root = parse_file(&L, path);
    rc_status st = RC_OK;
    if (!root) {
        st = parse_status(&L);
        goto done;
    }
    static const char *const top_keys[] = { "title", "paper", "date", "missions", "frf_speed", "sections", NULL };
    scope top = { .L = &L, .map = root, .allowed = top_keys };
    check_keys(&top);
    snprintf(t->title, sizeof t->title, "Ride comfort report");
    text_field(&top, "title", t->title, sizeof t->title);
    char b[300], p[512];
    const node *pn = string_node(&top, "paper", false, "A4 or letter");
    if (pn) {
        if (!strcmp(pn->text, "letter")) t->letter = true;
        else if (strcmp(pn->text, "A4")) err(&L, pn, "paper: expected A4 or letter, found %s", describe(pn, b, sizeof b));
    }
    const node *dn = string_node(&top, "date", false, "a date YYYY-MM-DD");
    if (dn) {
        int y, mo, d;
        char extra;
        if (sscanf(dn->text, "%4d-%2d-%2d%c", &y, &mo, &d, &extra) != 3 || mo < 1 || mo > 12 || d < 1 || d > 31)
            err(&L, dn, "date: expected a date YYYY-MM-DD, found %s", describe(dn, b, sizeof b));
        else snprintf(t->date, sizeof t->date, "%04d-%02d-%02d", y, mo, d);
    }
    t->frf_speed = number(&top, "frf_speed", false, 20, POSITIVE, "linearisation speed of the FRF figures in m/s");
    char names[RC_TPL_MAX_LIST][64];
    t->n_missions = string_list(&top, "missions", names, RC_TPL_MAX_LIST);
    for (int i = 0; i < t->n_missions; i++) relative_to(path, names[i], t->missions[i], sizeof t->missions[i]);

    const node *secs = find(&top, "sections", p, sizeof p);
    if (!secs) {
        err(&L, root, "sections: expected a sequence of sections, found nothing (missing key)");
    } else if (secs->type != N_SEQ || secs->n < 1 || secs->n > RC_TPL_MAX_SECTIONS) {
        err(&L, secs, "sections: expected a sequence of 1 to %d sections, found %s", RC_TPL_MAX_SECTIONS,
            secs->type == N_SEQ ? "another length" : describe(secs, b, sizeof b));
    } else {
        static const char *const sec_keys[] = { "type", "figure", "title", "text", "caption", "speeds", "missions",
                                                "frequency", "nyquist_frequency", "speed", "grid", "new_page", NULL };
        static const char *const types[] = { "title", "contents", "vehicle", "modes", "figure", "indices",
                                             "adhesion", "method", "text", "animations", NULL };
        for (int i = 0; i < secs->n; i++) {
            rc_section *sc = &t->sections[t->n_sections];
            scope s = { .L = &L, .map = secs->vals[i], .allowed = sec_keys };
            snprintf(s.path, sizeof s.path, "sections[%d]", i);
            if (secs->vals[i]->type != N_MAP) {
                err(&L, secs->vals[i], "%s: expected a mapping, found %s", s.path, describe(secs->vals[i], b, sizeof b));
                continue;
            }
            check_keys(&s);
            const node *tn = string_node(&s, "type", true, "a section type");
            if (!tn) continue;
            int ty = -1;
            for (int k = 0; types[k]; k++)
                if (!strcmp(types[k], tn->text)) ty = k;
            if (ty < 0) {
                err(&L, tn, "%s.type: expected title, contents, vehicle, modes, figure, indices, adhesion, method, "
                    "text or animations, found %s", s.path, describe(tn, b, sizeof b));
                continue;
            }
            sc->type = (rc_section_type)ty;
            if (sc->type == RC_SEC_FIGURE) {
                const node *fn = string_node(&s, "figure", true, "a figure kind");
                int fk = -1;
                for (int k = 0; fn && k < RC_FIG_COUNT; k++)
                    if (!strcmp(rc_figure_kind_name((rc_figure_kind)k), fn->text)) fk = k;
                if (fn && fk < 0) {
                    char list[400] = "";
                    for (int k = 0; k < RC_FIG_COUNT; k++) {
                        if (k) strcat(list, ", ");
                        strcat(list, rc_figure_kind_name((rc_figure_kind)k));
                    }
                    err(&L, fn, "%s.figure: expected one of %s, found %s", s.path, list, describe(fn, b, sizeof b));
                }
                sc->figure = fk < 0 ? RC_FIG_FRF : (rc_figure_kind)fk;
            }
            text_field(&s, "title", sc->title, sizeof sc->title);
            text_field(&s, "text", sc->text, sizeof sc->text);
            text_field(&s, "caption", sc->caption, sizeof sc->caption);
            sc->n_speeds = number_list(&s, "speeds", sc->speeds, RC_TPL_MAX_LIST, POSITIVE, "speed in m/s");
            sc->n_missions = string_list(&s, "missions", sc->missions, RC_TPL_MAX_LIST);
            double fr[2] = { 0, 20 };
            int nfr = number_list(&s, "frequency", fr, 2, NONNEG, "frequency in Hz");
            if (nfr == 1 || (nfr == 2 && !(fr[1] > fr[0]))) {
                const node *n = find(&s, "frequency", p, sizeof p);
                err(&L, n, "%s: expected [low, high] in Hz with low < high, found %s", p, nfr == 1 ? "one value" : "a reversed range");
            }
            sc->freq_lo = fr[0];
            sc->freq_hi = fr[1];
            sc->nyquist_freq = number(&s, "nyquist_frequency", false, 13.2, POSITIVE, "marked frequency in Hz");
            sc->speed = number(&s, "speed", false, t->frf_speed, POSITIVE, "speed in m/s");
            double g = number(&s, "grid", false, 11, POSITIVE, "map points per axis");
            if (g != floor(g) || g < 3 || g > 41) {
                const node *n = find(&s, "grid", p, sizeof p);
                err(&L, n ? n : s.map, "%s.grid: expected a whole number from 3 to 41, found %g", s.path, g);
            }
            sc->grid = (int)g;
            sc->new_page = bool_field(&s, "new_page", false);
            t->n_sections++;
        }
    }
done:
    return finish_loading(&L, root, path, st);
}
