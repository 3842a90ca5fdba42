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
    char buf[900];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    rc_diag_add(L->diags, at ? at->file : NULL, at ? at->line : 0, at ? at->col : 0, "%s", buf);
    L->errors++;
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

const char *rc_intern_file(rc_loader *L, const char *path)
{
    char **f = realloc(L->files, (size_t)(L->n_files + 1) * sizeof *f);
    if (!f) return path;
    L->files = f;
    f[L->n_files] = strdup(path);
    return f[L->n_files++];
}

/* ---- YAML document to node tree ---- */

static rc_node *convert(rc_loader *L, yaml_document_t *doc, yaml_node_t *yn, const char *file,
                     const char *path, int depth);

void rc_join_path(char *out, size_t n, const char *path, const char *key)
{
    if (path[0]) snprintf(out, n, "%s.%s", path, key);
    else snprintf(out, n, "%s", key);
}

static rc_node *convert(rc_loader *L, yaml_document_t *doc, yaml_node_t *yn, const char *file,
                     const char *path, int depth)
{
    rc_node *n = calloc(1, sizeof *n);
    if (!n) return NULL;
    n->file = file;
    n->line = (int)yn->start_mark.line + 1;
    n->col = (int)yn->start_mark.column + 1;
    if (depth > 64) { rc_err(L, n, "%s: expected at most 64 levels of nesting, found more", path); return n; }
    switch (yn->type) {
    case YAML_SCALAR_NODE:
        n->type = RC_N_SCALAR;
        n->text = malloc(yn->data.scalar.length + 1);
        if (n->text) {
            memcpy(n->text, yn->data.scalar.value, yn->data.scalar.length);
            n->text[yn->data.scalar.length] = 0;
        }
        n->plain = yn->data.scalar.style == YAML_PLAIN_SCALAR_STYLE;
        break;
    case YAML_SEQUENCE_NODE: {
        n->type = RC_N_SEQ;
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
        n->type = RC_N_MAP;
        int cnt = (int)(yn->data.mapping.pairs.top - yn->data.mapping.pairs.start);
        n->keys = calloc((size_t)cnt + 1, sizeof *n->keys);
        n->vals = calloc((size_t)cnt + 1, sizeof *n->vals);
        if (!n->keys || !n->vals) break;
        for (int i = 0; i < cnt; i++) {
            yaml_node_pair_t *pr = &yn->data.mapping.pairs.start[i];
            yaml_node_t *k = yaml_document_get_node(doc, pr->key);
            yaml_node_t *v = yaml_document_get_node(doc, pr->value);
            if (k->type != YAML_SCALAR_NODE) {
                rc_node tmp = { .file = file, .line = (int)k->start_mark.line + 1,
                             .col = (int)k->start_mark.column + 1 };
                rc_err(L, &tmp, "%s: expected a plain key, found a %s as key", path[0] ? path : "(top level)",
                    k->type == YAML_MAPPING_NODE ? "mapping" : "sequence");
                continue;
            }
            const char *key = (const char *)k->data.scalar.value;
            char p[512];
            rc_join_path(p, sizeof p, path, key);
            int dup = -1;
            for (int j = 0; j < n->n; j++)
                if (strcmp(n->keys[j]->text, key) == 0) dup = j;
            if (dup >= 0) {
                rc_node tmp = { .file = file, .line = (int)k->start_mark.line + 1,
                             .col = (int)k->start_mark.column + 1 };
                rc_err(L, &tmp, "%s: expected a unique key, found a duplicate (first defined at line %d, column %d)",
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
        n->type = RC_N_SCALAR;
        n->text = strdup("");
        break;
    }
    return n;
}

rc_node *rc_yaml_parse_file(rc_loader *L, const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        rc_diag_add(L->diags, path, 0, 0, "cannot open: %s", strerror(errno));
        L->errors++;
        return NULL;
    }
    const char *file = rc_intern_file(L, path);
    yaml_parser_t parser;
    yaml_document_t doc;
    yaml_parser_initialize(&parser);
    yaml_parser_set_input_file(&parser, f);
    rc_node *root = NULL;
    if (!yaml_parser_load(&parser, &doc)) {
        rc_node at = { .file = file, .line = (int)parser.problem_mark.line + 1,
                    .col = (int)parser.problem_mark.column + 1 };
        if (parser.context)
            rc_err(L, &at, "YAML syntax: expected well-formed YAML, found '%s' %s started at line %d, column %d",
                parser.problem, parser.context, (int)parser.context_mark.line + 1,
                (int)parser.context_mark.column + 1);
        else
            rc_err(L, &at, "YAML syntax: expected well-formed YAML, found '%s'",
                parser.problem ? parser.problem : "unreadable input");
    } else {
        yaml_node_t *yr = yaml_document_get_root_node(&doc);
        if (!yr) {
            rc_node at = { .file = file, .line = 1, .col = 1 };
            rc_err(L, &at, "(top level): expected a mapping of vehicle data, found an empty document");
        } else {
            root = convert(L, &doc, yr, file, "", 0);
            if (root && root->type != RC_N_MAP) {
                rc_err(L, root, "(top level): expected a mapping of vehicle data, found a %s",
                    root->type == RC_N_SEQ ? "sequence" : "scalar");
                rc_node_free(root);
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
static void merge(rc_node *base, rc_node *over)
{
    for (int i = 0; i < over->n; i++) {
        int j = rc_map_find(base, over->keys[i]->text);
        if (j >= 0 && rc_is_null(over->vals[i])) {
            rc_map_remove(base, j);
            rc_node_free(over->keys[i]);
            rc_node_free(over->vals[i]);
        } else if (j >= 0 && base->vals[j]->type == RC_N_MAP && over->vals[i]->type == RC_N_MAP) {
            merge(base->vals[j], over->vals[i]);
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
            if (!k || !v) { rc_node_free(over->keys[i]); rc_node_free(over->vals[i]); continue; }
            base->keys[base->n] = over->keys[i];
            base->vals[base->n] = over->vals[i];
            base->n++;
        }
        over->keys[i] = over->vals[i] = NULL;
    }
    over->n = 0;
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
    merge(base, root);
    return base;
}
/* The end of every load: errors decide the status; everything is freed. */
rc_status rc_finish_loading(rc_loader *L, rc_node *root, const char *path, rc_status st)
{
    if (st == RC_OK && L->errors) st = RC_ERR_INPUT;
    rc_node_free(root);
    for (int i = 0; i < L->n_files; i++) free(L->files[i]);
    free(L->files);
    if (st != RC_OK && L->diags->n == 0) rc_diag_add(L->diags, path, 0, 0, "could not be read");
    return st;
}

/* The status of a file that could not be parsed: unreadable (no mark) or invalid. */
rc_status rc_parse_status(const rc_loader *L)
{
    return (L->diags->n && L->diags->items[L->diags->n - 1].line == 0) ? RC_ERR_IO : RC_ERR_INPUT;
}
