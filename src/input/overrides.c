/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Parameter paths: `path = value` overrides written into a copy of the
 * vehicle file's node tree before the schema walk, so every rule of the
 * schema and its did-you-mean apply to them as to the file. */
#include "ridecomfort/study.h"
#include "ridecomfort/config.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vehicle_schema.h"
#include "schema.h"

struct rc_vehicle_source {
    rc_node *root;       /* merged tree of the file and what it extends */
    char **files;        /* file names the nodes point at */
    int n_files;
    char extends[256];
    char path[4096];
};

void rc_vehicle_source_destroy(rc_vehicle_source *s)
{
    if (!s) return;
    rc_node_free(s->root);
    for (int i = 0; i < s->n_files; i++) free(s->files[i]);
    free(s->files);
    free(s);
}

int rc_vehicle_source_n_files(const rc_vehicle_source *s) { return s->n_files; }
const char *rc_vehicle_source_file(const rc_vehicle_source *s, int i) { return s->files[i]; }

const char *rc_vehicle_source_path(const rc_vehicle_source *s) { return s->path; }

rc_status rc_vehicle_source_load(const char *path, rc_vehicle_source **out, rc_diag_list *diags)
{
    *out = NULL;
    rc_vehicle_source *s = calloc(1, sizeof *s);
    if (!s) return RC_ERR_NOMEM;
    snprintf(s->path, sizeof s->path, "%s", path);
    rc_loader L = { .diags = diags };
    rc_node *root = rc_yaml_load_tree(&L, path, 0);
    rc_status st = RC_OK;
    if (!root) st = rc_parse_status(&L);
    else {
        rc_vehicle v;
        rc_vehicle_walk(&L, root, path, &v);
        if (L.nomem) st = RC_ERR_NOMEM;
        else if (L.errors) st = RC_ERR_INPUT;
    }
    if (st == RC_OK) {
        s->root = root;
        s->files = L.files;
        s->n_files = L.n_files;
        memcpy(s->extends, L.extends, sizeof s->extends);
        *out = s;
        return RC_OK;
    }
    rc_finish_loading(&L, root, path, st);
    free(s);
    return st;
}

/* ---- paths: key segments and [index] ---- */

typedef struct {
    char key[64];   /* empty for an index */
    int index;
} segment;

/* Split "a.b[2][1]" into segments; false when malformed. */
static bool split_path(const char *p, segment *seg, int max, int *n)
{
    *n = 0;
    bool need_key = true;
    while (*p) {
        if (*n >= max) return false;
        segment *s = &seg[(*n)++];
        s->key[0] = 0;
        s->index = -1;
        if (*p == '[') {
            if (need_key) return false;
            char *end;
            if (!isdigit((unsigned char)p[1])) return false;
            long i = strtol(p + 1, &end, 10);
            if (*end != ']' || i > 1000000) return false;
            s->index = (int)i;
            p = end + 1;
        } else {
            size_t k = 0;
            while (*p && (isalnum((unsigned char)*p) || *p == '_' || *p == '-')) {
                if (k + 1 >= sizeof s->key) return false;
                s->key[k++] = *p++;
            }
            if (!k) return false;
            s->key[k] = 0;
        }
        need_key = false;
        if (*p == '.') {
            p++;
            need_key = true;
            if (!*p || *p == '.' || *p == '[') return false;
        } else if (*p && *p != '[') {
            return false;
        }
    }
    return *n > 0 && !need_key;
}

static rc_node *new_node(rc_node_type t, const char *text, const rc_override *ov)
{
    rc_node *n = calloc(1, sizeof *n);
    if (!n) return NULL;
    n->type = t;
    n->plain = true;
    n->file = ov->origin ? ov->origin : "override";
    n->line = ov->line;
    n->col = ov->col;
    if (text && !(n->text = strdup(text))) { free(n); return NULL; }
    return n;
}

static bool map_append(rc_node *m, rc_node *k, rc_node *v)
{
    rc_node **keys = realloc(m->keys, (size_t)(m->n + 1) * sizeof *keys);
    if (keys) m->keys = keys;
    rc_node **vals = realloc(m->vals, (size_t)(m->n + 1) * sizeof *vals);
    if (vals) m->vals = vals;
    if (!keys || !vals) return false;
    m->keys[m->n] = k;
    m->vals[m->n] = v;
    m->n++;
    return true;
}

static const char *kind_of(const rc_node *n)
{
    return n->type == RC_N_MAP ? "a mapping" : n->type == RC_N_SEQ ? "a sequence" : "a scalar";
}

/* The shortest text that reads back as exactly x. */
static void format_exact(double x, char *out, size_t n)
{
    for (int prec = 15; prec <= 17; prec++) {
        snprintf(out, n, "%.*g", prec, x);
        if (strtod(out, NULL) == x) return;
    }
}

/* Whether a scalar reads as a number by the schema's rules. */
static bool numeric_text(const rc_node *n)
{
    if (n->type != RC_N_SCALAR || !n->plain || !n->text[0]) return false;
    for (const char *p = n->text; *p; p++)
        if (!strchr("0123456789+-.eE_", *p)) return false;
    return true;
}

/* Child `key` of map m, created (a mapping, or a scalar when last) when absent. */
static rc_node *child_key(rc_loader *L, rc_node *m, const segment *s, bool last, const rc_override *ov,
                          const char *done)
{
    int i = rc_map_find(m, s->key);
    if (i >= 0) return m->vals[i];
    rc_node *k = new_node(RC_N_SCALAR, s->key, ov);
    rc_node *v = new_node(last ? RC_N_SCALAR : RC_N_MAP, last ? "0" : NULL, ov);
    if (!k || !v || !map_append(m, k, v)) {
        rc_node_free(k);
        rc_node_free(v);
        (void)done;
        return rc_nomem(L);
    }
    return v;
}

/* An absent key `path` (the last segment s, in map m) that the override
 * indexes with [index]: the schema's verdict when it does not know the key
 * (its did-you-mean), else that the vehicle leaves the key out. */
static void absent_indexed(rc_loader *L, rc_node *root, const char *vpath, rc_node *m, const segment *s, int index,
                           const rc_override *ov, const rc_node *at, const char *path)
{
    rc_node *k = new_node(RC_N_SCALAR, s->key, ov), *v = new_node(RC_N_SCALAR, "0", ov);
    if (!k || !v || !map_append(m, k, v)) {
        rc_node_free(k);
        rc_node_free(v);
        rc_nomem(L);
        return;
    }
    rc_diag_list d = { 0 };
    rc_loader W = { .diags = &d };
    memcpy(W.extends, L->extends, sizeof W.extends);
    rc_vehicle veh;
    rc_vehicle_walk(&W, root, vpath, &veh);
    char unknown[100];
    snprintf(unknown, sizeof unknown, "found unknown key '%s'", s->key);
    const char *verdict = NULL;
    for (size_t i = 0; i < d.n && !verdict; i++)
        if (strstr(d.items[i].message, unknown)) verdict = d.items[i].message;
    if (W.nomem) rc_nomem(L);
    else if (verdict) rc_err(L, at, "%s", verdict);
    else
        rc_err(L, at, "%s: expected a sequence to index with [%d], found no '%s' in the vehicle (its files leave it "
               "out: write it there to vary one of its entries)", path, index, s->key);
    rc_diag_list_clear(&d);
}

/* Write one override into the tree; the node it set, or NULL after an error. */
static rc_node *apply_one(rc_loader *L, rc_node *root, const char *vpath, const rc_override *ov)
{
    rc_node at = { .file = ov->origin ? ov->origin : "override", .line = ov->line, .col = ov->col };
    segment seg[16];
    int ns;
    if (!ov->path || !split_path(ov->path, seg, 16, &ns)) {
        rc_err(L, &at, "expected a key path like suspension.front.damping or geometry.swingarm_pivot[1], found '%s'",
               ov->path ? ov->path : "");
        return NULL;
    }
    rc_node *n = root;
    char done[512] = "";
    for (int i = 0; i < ns; i++) {
        const segment *s = &seg[i];
        bool last = i == ns - 1;
        if (s->key[0]) {
            if (n->type != RC_N_MAP) {
                rc_err(L, &at, "%s: expected a mapping with key '%s', found %s", done[0] ? done : "(top level)",
                       s->key, kind_of(n));
                return NULL;
            }
            size_t l = strlen(done);
            snprintf(done + l, sizeof done - l, "%s%s", l ? "." : "", s->key);
            if (!last && !seg[i + 1].key[0] && rc_map_find(n, s->key) < 0) {
                absent_indexed(L, root, vpath, n, s, seg[i + 1].index, ov, &at, done);
                return NULL;
            }
            n = child_key(L, n, s, last, ov, done);
            if (!n) return NULL;
        } else {
            size_t l = strlen(done);
            if (n->type != RC_N_SEQ) {
                rc_err(L, &at, "%s: expected a sequence to index with [%d], found %s", done, s->index, kind_of(n));
                return NULL;
            }
            if (s->index >= n->n) {
                rc_err(L, &at, "%s: expected an index from 0 to %d, found [%d]", done, n->n - 1, s->index);
                return NULL;
            }
            snprintf(done + l, sizeof done - l, "[%d]", s->index);
            n = n->vals[s->index];
        }
    }
    if (n->type != RC_N_SCALAR || !numeric_text(n)) {
        char b[300];
        rc_err(L, &at, "%s: expected a numeric key of the vehicle schema, found %s", ov->path,
               n->type == RC_N_SCALAR ? rc_describe(n, b, sizeof b) : kind_of(n));
        return NULL;
    }
    char text[40];
    format_exact(ov->value, text, sizeof text);
    char *t = strdup(text);
    if (!t) return rc_nomem(L);
    free(n->text);
    n->text = t;
    n->plain = true;
    n->as_number = n->flagged = false;
    n->file = at.file;
    n->line = at.line;
    n->col = at.col;
    return n;
}

rc_status rc_vehicle_source_apply(const rc_vehicle_source *s, const rc_override *ov, int n,
                                  rc_vehicle *v, rc_diag_list *diags)
{
    rc_loader L = { .diags = diags };
    memcpy(L.extends, s->extends, sizeof L.extends);
    rc_node *root = rc_node_copy(s->root);
    if (!root) return RC_ERR_NOMEM;
    rc_node *set[64];
    int n_set = 0;
    for (int i = 0; i < n; i++) {
        rc_node *leaf = apply_one(&L, root, s->path, &ov[i]);
        if (leaf && n_set < 64) set[n_set++] = leaf;
    }
    if (!L.errors) rc_vehicle_walk(&L, root, s->path, v);
    /* a key the schema accepted but did not read as a number (a name, a text) */
    for (int i = 0; i < n_set && !L.errors; i++)
        if (!set[i]->as_number)
            rc_err(&L, set[i], "%s: expected a numeric key of the vehicle schema, found a key that is not a number",
                   ov[i].path);
    rc_node_free(root);
    return L.nomem ? RC_ERR_NOMEM : L.errors ? RC_ERR_INPUT : RC_OK;
}

/* The node at a key path of the merged tree, or NULL. */
static const rc_node *node_at(const rc_vehicle_source *s, const char *path)
{
    segment seg[16];
    int ns;
    if (!split_path(path, seg, 16, &ns)) return NULL;
    const rc_node *n = s->root;
    for (int i = 0; i < ns && n; i++) {
        if (seg[i].key[0]) {
            int j = n->type == RC_N_MAP ? rc_map_find(n, seg[i].key) : -1;
            n = j < 0 ? NULL : n->vals[j];
        } else {
            n = n->type == RC_N_SEQ && seg[i].index < n->n ? n->vals[seg[i].index] : NULL;
        }
    }
    return n;
}

bool rc_vehicle_source_mark(const rc_vehicle_source *s, const char *path, const char **file, int *line, int *col)
{
    const rc_node *n = node_at(s, path);
    if (!n) return false;
    *file = n->file;
    *line = n->line;
    *col = n->col;
    return true;
}

bool rc_vehicle_source_value(const rc_vehicle_source *s, const char *path, double *value)
{
    const rc_node *n = node_at(s, path);
    if (!n || !numeric_text(n)) return false;
    char clean[128];
    size_t k = 0;
    for (const char *p = n->text; *p && k + 1 < sizeof clean; p++)
        if (*p != '_') clean[k++] = *p;
    clean[k] = 0;
    char *end;
    double x = strtod(clean, &end);
    if (*end) return false;
    *value = x;
    return true;
}

/* The unit in a schema description: what follows its last " in " up to a
 * comma ("lift area Cl*A in m^2, positive upwards": m^2; "slip stiffness in
 * N per unit slip": N); "1" for a dimensionless number (no " in "). */
static void unit_of(const char *what, char *out, size_t n)
{
    const char *p = NULL;
    for (const char *q = strstr(what, " in "); q; q = strstr(q + 1, " in ")) p = q + 4;
    if (!p) { snprintf(out, n, "1"); return; }
    size_t len = strcspn(p, ",");
    const char *per = strstr(p, " per unit ");
    if (per && (size_t)(per - p) < len) len = (size_t)(per - p);
    snprintf(out, n, "%.*s", (int)len, p);
}

bool rc_vehicle_source_unit(const rc_vehicle_source *s, const char *path, char *unit, size_t n)
{
    segment seg[16];
    int ns;
    if (!split_path(path, seg, 16, &ns)) return false;
    const rc_node *leaf = node_at(s, path);
    if (leaf && leaf->as_number && leaf->what) { unit_of(leaf->what, unit, n); return true; }
    if (leaf) return false;
    /* an optional key the file leaves out: added with a value, the walk tells what it is */
    rc_diag_list d = { 0 };
    rc_loader L = { .diags = &d };
    memcpy(L.extends, s->extends, sizeof L.extends);
    rc_node *root = rc_node_copy(s->root);
    rc_override ov = { path, 1, NULL, 0, 0 };
    rc_node *added = root ? apply_one(&L, root, s->path, &ov) : NULL;
    bool ok = false;
    if (added) {
        rc_vehicle v;
        rc_vehicle_walk(&L, root, s->path, &v);
        ok = added->as_number && added->what;
        if (ok) unit_of(added->what, unit, n);
    }
    rc_node_free(root);
    rc_diag_list_clear(&d);
    return ok;
}

rc_status rc_config_load_vehicle_with(const char *path, const rc_override *ov, int n, rc_vehicle *v,
                                      rc_diag_list *diags)
{
    rc_vehicle_source *s;
    rc_status st = rc_vehicle_source_load(path, &s, diags);
    if (st != RC_OK) return st;
    st = rc_vehicle_source_apply(s, ov, n, v, diags);
    rc_vehicle_source_destroy(s);
    return st;
}
