/* SPDX-License-Identifier: GPL-3.0-or-later */
/* YAML files: libyaml document -> node tree with marks -> `extends` deep
 * merge. The schemas walk the tree (schema.c); every problem is collected as
 * "file:line:col: error: key.path: expected ..., found ...". */
#include "yaml_tree.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

void rc_err(rc_loader *L, const rc_node *at, const char *fmt, ...)
{
    if (at) ((rc_node *)at)->flagged = true; /* marks are bookkeeping, not content */
    L->errors++;
    if (L->errors > RC_MAX_ERRORS + 1) return;
    char buf[900];
    if (L->errors == RC_MAX_ERRORS + 1) {
        snprintf(buf, sizeof buf, "too many errors (more than %d): stopping here", RC_MAX_ERRORS);
    } else {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(buf, sizeof buf, fmt, ap);
        va_end(ap);
    }
    if (rc_diag_add(L->diags, at ? at->file : NULL, at ? at->line : 0, at ? at->col : 0, "%s", buf) != 0)
        L->nomem = true;
}

void *rc_nomem(rc_loader *L)
{
    L->nomem = true;
    return NULL;
}

void rc_node_free(rc_node *n)
{
    if (!n) return;
    free(n->text);
    for (int i = 0; i < n->n; i++) {
        if (n->keys) rc_node_free(n->keys[i]);
        rc_node_free(n->vals[i]);
    }
    free(n->keys);
    free(n->vals);
    free(n);
}

rc_node *rc_node_copy(const rc_node *n)
{
    rc_node *c = malloc(sizeof *c);
    if (!c) return NULL;
    *c = *n;
    c->text = NULL;
    c->keys = c->vals = NULL;
    c->n = 0;
    bool ok = !n->text || (c->text = strdup(n->text));
    if (ok && n->type != RC_N_SCALAR) {
        c->vals = calloc((size_t)n->n + 1, sizeof *c->vals);
        if (n->type == RC_N_MAP) c->keys = calloc((size_t)n->n + 1, sizeof *c->keys);
        ok = c->vals && (n->type != RC_N_MAP || c->keys);
    }
    for (int i = 0; ok && i < n->n; i++) {
        if (n->type == RC_N_MAP && !(c->keys[i] = rc_node_copy(n->keys[i]))) ok = false;
        if (ok && !(c->vals[i] = rc_node_copy(n->vals[i]))) {
            if (c->keys) rc_node_free(c->keys[i]);
            ok = false;
        }
        if (ok) c->n = i + 1;
    }
    if (!ok) { rc_node_free(c); return NULL; }
    return c;
}

const char *rc_intern_file(rc_loader *L, const char *path)
{
    char **f = realloc(L->files, (size_t)(L->n_files + 1) * sizeof *f);
    if (!f) return rc_nomem(L), "<input>";
    L->files = f;
    f[L->n_files] = strdup(path);
    if (!f[L->n_files]) return rc_nomem(L), "<input>";
    return f[L->n_files++];
}

void rc_join_path(char *out, size_t n, const char *path, const char *key)
{
    if (path[0]) snprintf(out, n, "%s.%s", path, key);
    else snprintf(out, n, "%s", key);
}

/* ---- YAML document to node tree ---- */

/* One document being converted. `stop` is set when the budget is exceeded or
 * an allocation fails: every level then frees what it built and returns NULL. */
typedef struct {
    rc_loader *L;
    yaml_document_t *doc;
    const char *file;
    bool stop;
} conv;

static rc_node *convert(conv *c, yaml_node_t *yn, const char *path, int depth);

static void mark_of(const conv *c, const yaml_node_t *yn, rc_node *at)
{
    memset(at, 0, sizeof *at);
    at->file = c->file;
    at->line = (int)yn->start_mark.line + 1;
    at->col = (int)yn->start_mark.column + 1;
}

/* Stop converting with an error at yn. */
static rc_node *over_budget(conv *c, const yaml_node_t *yn, const char *path, const char *what, long limit)
{
    rc_node at;
    mark_of(c, yn, &at);
    rc_err(c->L, &at, "%s: expected at most %ld %s, found more", path[0] ? path : "(top level)", limit, what);
    c->stop = true;
    return NULL;
}

/* Charge one node (and its scalar text) to the budget; false when exceeded. */
static bool charge(conv *c, const yaml_node_t *yn, const char *path, int depth)
{
    rc_loader *L = c->L;
    if (depth > RC_YAML_MAX_DEPTH)
        return over_budget(c, yn, path, "levels of nesting", RC_YAML_MAX_DEPTH), false;
    if (++L->nodes > RC_YAML_MAX_NODES)
        return over_budget(c, yn, path, "nodes (counting every alias expanded)", RC_YAML_MAX_NODES), false;
    if (yn->type == YAML_SCALAR_NODE) {
        long len = (long)yn->data.scalar.length;
        if (len > RC_YAML_MAX_SCALAR)
            return over_budget(c, yn, path, "bytes in one scalar", RC_YAML_MAX_SCALAR), false;
        L->text_bytes += len;
        if (L->text_bytes > RC_YAML_MAX_TEXT)
            return over_budget(c, yn, path, "bytes of scalars (counting every alias expanded)", RC_YAML_MAX_TEXT), false;
    }
    if (yn->type == YAML_MAPPING_NODE &&
        yn->data.mapping.pairs.top - yn->data.mapping.pairs.start > RC_YAML_MAX_PAIRS)
        return over_budget(c, yn, path, "keys in one mapping", RC_YAML_MAX_PAIRS), false;
    return true;
}

static bool convert_scalar(conv *c, yaml_node_t *yn, rc_node *n)
{
    n->type = RC_N_SCALAR;
    n->text = malloc(yn->data.scalar.length + 1);
    if (!n->text) return false;
    memcpy(n->text, yn->data.scalar.value, yn->data.scalar.length);
    n->text[yn->data.scalar.length] = 0;
    n->plain = yn->data.scalar.style == YAML_PLAIN_SCALAR_STYLE;
    return true;
}

static bool convert_seq(conv *c, yaml_node_t *yn, rc_node *n, const char *path, int depth)
{
    n->type = RC_N_SEQ;
    int cnt = (int)(yn->data.sequence.items.top - yn->data.sequence.items.start);
    n->vals = calloc((size_t)cnt + 1, sizeof *n->vals);
    if (!n->vals) return false;
    for (int i = 0; i < cnt; i++) {
        char p[512];
        snprintf(p, sizeof p, "%s[%d]", path, i);
        yaml_node_t *item = yaml_document_get_node(c->doc, yn->data.sequence.items.start[i]);
        if (!(n->vals[n->n] = convert(c, item, p, depth + 1))) return false;
        n->n++;
    }
    return true;
}

/* Key k of a mapping under construction: false (with an error) when it is not
 * a scalar or repeats an earlier key. */
static bool key_ok(conv *c, const rc_node *n, const yaml_node_t *k, const char *path, const char *p)
{
    rc_node at;
    mark_of(c, k, &at);
    if (k->type != YAML_SCALAR_NODE) {
        rc_err(c->L, &at, "%s: expected a plain key, found a %s as key", path[0] ? path : "(top level)",
            k->type == YAML_MAPPING_NODE ? "mapping" : "sequence");
        return false;
    }
    const char *key = (const char *)k->data.scalar.value;
    for (int j = 0; j < n->n; j++)
        if (strcmp(n->keys[j]->text, key) == 0) {
            rc_err(c->L, &at, "%s: expected a unique key, found a duplicate (first defined at line %d, column %d)",
                p, n->keys[j]->line, n->keys[j]->col);
            return false;
        }
    return true;
}

static bool convert_map(conv *c, yaml_node_t *yn, rc_node *n, const char *path, int depth)
{
    n->type = RC_N_MAP;
    int cnt = (int)(yn->data.mapping.pairs.top - yn->data.mapping.pairs.start);
    n->keys = calloc((size_t)cnt + 1, sizeof *n->keys);
    n->vals = calloc((size_t)cnt + 1, sizeof *n->vals);
    if (!n->keys || !n->vals) return false;
    for (int i = 0; i < cnt; i++) {
        yaml_node_pair_t *pr = &yn->data.mapping.pairs.start[i];
        yaml_node_t *k = yaml_document_get_node(c->doc, pr->key);
        yaml_node_t *v = yaml_document_get_node(c->doc, pr->value);
        char p[512];
        rc_join_path(p, sizeof p, path, k->type == YAML_SCALAR_NODE ? (const char *)k->data.scalar.value : "?");
        if (!key_ok(c, n, k, path, p)) continue;
        rc_node *kn = convert(c, k, p, depth + 1);
        rc_node *vn = kn ? convert(c, v, p, depth + 1) : NULL;
        if (!vn) { rc_node_free(kn); return false; }
        n->keys[n->n] = kn;
        n->vals[n->n] = vn;
        n->n++;
    }
    return true;
}

/* A libyaml node as an rc_node tree (aliases expanded, within the budget);
 * NULL when the conversion stopped (budget or memory). */
static rc_node *convert(conv *c, yaml_node_t *yn, const char *path, int depth)
{
    if (c->stop || !charge(c, yn, path, depth)) return NULL;
    rc_node *n = calloc(1, sizeof *n);
    if (!n) { c->stop = true; return rc_nomem(c->L); }
    n->file = c->file;
    n->line = (int)yn->start_mark.line + 1;
    n->col = (int)yn->start_mark.column + 1;
    bool ok;
    switch (yn->type) {
    case YAML_SCALAR_NODE: ok = convert_scalar(c, yn, n); break;
    case YAML_SEQUENCE_NODE: ok = convert_seq(c, yn, n, path, depth); break;
    case YAML_MAPPING_NODE: ok = convert_map(c, yn, n, path, depth); break;
    default: n->type = RC_N_SCALAR; ok = (n->text = strdup("")) != NULL; break;
    }
    if (!ok) {
        if (!c->stop) rc_nomem(c->L); /* a child stopped already, or this level's allocation failed */
        c->stop = true;
        rc_node_free(n);
        return NULL;
    }
    return n;
}

/* The reader: counts bytes against RC_YAML_MAX_FILE_BYTES and tracks the
 * line and column of the last byte read, to mark the error. */
typedef struct {
    FILE *f;
    long bytes;
    int line, col;   /* 1-based position of the next byte */
    bool too_big;
    bool io_error;
} reader;

static int read_handler(void *data, unsigned char *buf, size_t size, size_t *size_read)
{
    reader *r = data;
    long room = RC_YAML_MAX_FILE_BYTES + 1 - r->bytes;
    if (room <= 0) { r->too_big = true; return 0; }
    size_t want = size < (size_t)room ? size : (size_t)room;
    size_t got = fread(buf, 1, want, r->f);
    if (got == 0 && ferror(r->f)) { r->io_error = true; return 0; }
    for (size_t i = 0; i < got; i++) {
        if (r->bytes + (long)i >= RC_YAML_MAX_FILE_BYTES) { r->too_big = true; return 0; }
        if (buf[i] == '\n') { r->line++; r->col = 1; }
        else if ((buf[i] & 0xC0) != 0x80) r->col++;
    }
    r->bytes += (long)got;
    *size_read = got;
    return 1;
}

/* Line and column of byte `offset` of f (libyaml marks reader errors by offset). */
static void offset_mark(FILE *f, size_t offset, rc_node *at)
{
    at->line = at->col = 1;
    rewind(f);
    for (size_t i = 0; i < offset; i++) {
        int ch = getc(f);
        if (ch == EOF) break;
        if (ch == '\n') { at->line++; at->col = 1; }
        else if ((ch & 0xC0) != 0x80) at->col++;
    }
}

/* The parser's error: at the start of the broken construct (libyaml's
 * context mark) with the place where the parser gave up (its problem mark). */
static void syntax_error(rc_loader *L, const char *file, const yaml_parser_t *p, const reader *r)
{
    rc_node at = { .file = file, .line = (int)p->problem_mark.line + 1, .col = (int)p->problem_mark.column + 1 };
    if (p->error == YAML_MEMORY_ERROR) { rc_nomem(L); return; }
    if (r->too_big) {
        at.line = r->line;
        at.col = r->col;
        rc_err(L, &at, "(file): expected at most %ld bytes, found more", RC_YAML_MAX_FILE_BYTES);
        return;
    }
    if (r->io_error || p->error == YAML_READER_ERROR) {
        if (!r->io_error) offset_mark(r->f, p->problem_offset, &at);
        else { at.line = r->line; at.col = r->col; }
        rc_err(L, &at, "(file): expected readable UTF-8 text, found %s (byte %zu)",
            r->io_error ? "a read error" : p->problem ? p->problem : "unreadable input", p->problem_offset + 1);
        return;
    }
    const char *problem = p->problem ? p->problem : "unreadable input";
    if (p->context) {
        rc_node ctx = { .file = file, .line = (int)p->context_mark.line + 1, .col = (int)p->context_mark.column + 1 };
        rc_err(L, &ctx, "YAML syntax: expected well-formed YAML, found '%s' %s that starts here "
            "(the parser gave up at line %d, column %d)", problem, p->context, at.line, at.col);
    } else {
        rc_err(L, &at, "YAML syntax: expected well-formed YAML, found '%s'", problem);
    }
}

static rc_node *convert_document(rc_loader *L, yaml_document_t *doc, const char *file)
{
    yaml_node_t *yr = yaml_document_get_root_node(doc);
    if (!yr) {
        rc_node at = { .file = file, .line = 1, .col = 1 };
        rc_err(L, &at, "(top level): expected a mapping of vehicle data, found an empty document");
        return NULL;
    }
    conv c = { .L = L, .doc = doc, .file = file };
    rc_node *root = convert(&c, yr, "", 0);
    if (root && root->type != RC_N_MAP) {
        rc_err(L, root, "(top level): expected a mapping of vehicle data, found a %s",
            root->type == RC_N_SEQ ? "sequence" : "scalar");
        rc_node_free(root);
        root = NULL;
    }
    return root;
}

rc_node *rc_yaml_parse_file(rc_loader *L, const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        if (rc_diag_add(L->diags, path, 0, 0, "cannot open: %s", strerror(errno)) != 0) L->nomem = true;
        L->errors++;
        return NULL;
    }
    const char *file = rc_intern_file(L, path);
    yaml_parser_t parser;
    yaml_document_t doc;
    reader r = { .f = f, .line = 1, .col = 1 };
    rc_node *root = NULL;
    if (!yaml_parser_initialize(&parser)) {
        rc_nomem(L);
        fclose(f);
        return NULL;
    }
    yaml_parser_set_input(&parser, read_handler, &r);
    if (!yaml_parser_load(&parser, &doc)) {
        syntax_error(L, file, &parser, &r);
    } else {
        root = convert_document(L, &doc, file);
        yaml_document_delete(&doc);
    }
    yaml_parser_delete(&parser);
    fclose(f);
    if (L->nomem) { rc_node_free(root); root = NULL; }
    return root;
}
/* ---- extends: deep merge ---- */

int rc_map_find(const rc_node *m, const char *key)
{
    for (int i = 0; i < m->n; i++)
        if (strcmp(m->keys[i]->text, key) == 0) return i;
    return -1;
}

/* Remove pair j of a map, freeing it. */
void rc_map_remove(rc_node *m, int j)
{
    rc_node_free(m->keys[j]);
    rc_node_free(m->vals[j]);
    for (int k = j + 1; k < m->n; k++) {
        m->keys[k - 1] = m->keys[k];
        m->vals[k - 1] = m->vals[k];
    }
    m->n--;
}

bool rc_is_null(const rc_node *n)
{
    return n->type == RC_N_SCALAR && n->plain && (!n->text[0] || !strcmp(n->text, "~") || !strcmp(n->text, "null"));
}

/* Merge `over` into `base` (both maps), as JSON merge patch: mappings merge,
 * null removes the key, anything else replaces. Takes over's children. */
static void merge(rc_loader *L, rc_node *base, rc_node *over)
{
    for (int i = 0; i < over->n; i++) {
        int j = rc_map_find(base, over->keys[i]->text);
        if (j >= 0 && rc_is_null(over->vals[i])) {
            rc_map_remove(base, j);
            rc_node_free(over->keys[i]);
            rc_node_free(over->vals[i]);
        } else if (j >= 0 && base->vals[j]->type == RC_N_MAP && over->vals[i]->type == RC_N_MAP) {
            merge(L, base->vals[j], over->vals[i]);
            rc_node_free(over->keys[i]);
        } else if (j >= 0) {
            rc_node_free(base->vals[j]);
            rc_node_free(base->keys[j]);
            base->keys[j] = over->keys[i];
            base->vals[j] = over->vals[i];
        } else {
            rc_node **k = realloc(base->keys, (size_t)(base->n + 1) * sizeof *k);
            if (k) base->keys = k;
            rc_node **v = realloc(base->vals, (size_t)(base->n + 1) * sizeof *v);
            if (v) base->vals = v;
            if (!k || !v) {
                /* out of memory: the load fails; over's remaining children are freed with it */
                L->nomem = true;
                break;
            }
            base->keys[base->n] = over->keys[i];
            base->vals[base->n] = over->vals[i];
            base->n++;
        }
        over->keys[i] = over->vals[i] = NULL;
    }
    /* the pairs taken over are NULL; any left after a failure are freed here */
    rc_node_free(over);
}

/* A path written in file `from`, resolved relative to that file's directory. */
void rc_relative_to(const char *from, const char *rel, char *out, size_t n)
{
    const char *slash = strrchr(from, '/');
    if (rel[0] == '/' || !slash) snprintf(out, n, "%s", rel);
    else snprintf(out, n, "%.*s/%s", (int)(slash - from), from, rel);
}

rc_node *rc_yaml_load_tree(rc_loader *L, const char *path, int depth)
{
    rc_node *root = rc_yaml_parse_file(L, path);
    if (!root) return NULL;
    int e = rc_map_find(root, "extends");
    if (e < 0) return root;
    rc_node *ext = root->vals[e];
    if (ext->type != RC_N_SCALAR || !ext->text[0]) {
        rc_err(L, ext, "extends: expected the path of a vehicle file, found a %s",
            ext->type == RC_N_SCALAR ? "empty value" : ext->type == RC_N_MAP ? "mapping" : "sequence");
        rc_node_free(root);
        return NULL;
    }
    if (depth >= RC_MAX_EXTENDS) {
        rc_err(L, ext, "extends: expected at most %d nested extends, found more (a cycle?)", RC_MAX_EXTENDS);
        rc_node_free(root);
        return NULL;
    }
    char base_path[4096];
    rc_relative_to(path, ext->text, base_path, sizeof base_path);
    if (depth == 0) snprintf(L->extends, sizeof L->extends, "%s", ext->text);
    int before = L->errors;
    rc_node *base = rc_yaml_load_tree(L, base_path, depth + 1);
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
                rc_err(L, ext, "%s", msg);
            }
        }
        rc_node_free(root);
        return NULL;
    }
    rc_map_remove(root, e); /* `extends` itself is not merged */
    merge(L, base, root);
    if (L->nomem) { rc_node_free(base); return NULL; }
    return base;
}
/* The end of every load: errors decide the status; everything is freed. */
rc_status rc_finish_loading(rc_loader *L, rc_node *root, const char *path, rc_status st)
{
    if (L->nomem) st = RC_ERR_NOMEM;
    if (st == RC_OK && L->errors) st = RC_ERR_INPUT;
    rc_node_free(root);
    for (int i = 0; i < L->n_files; i++) free(L->files[i]);
    free(L->files);
    if (st != RC_OK && st != RC_ERR_NOMEM && L->diags->n == 0) rc_diag_add(L->diags, path, 0, 0, "could not be read");
    return st;
}

/* The status of a file that could not be parsed: unreadable (no mark) or invalid. */
rc_status rc_parse_status(const rc_loader *L)
{
    if (L->nomem) return RC_ERR_NOMEM;
    return (L->diags->n && L->diags->items[L->diags->n - 1].line == 0) ? RC_ERR_IO : RC_ERR_INPUT;
}
