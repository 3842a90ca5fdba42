/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A vehicle file's merged tree (after `extends`) as path = value leaves,
 * and the leaves in which two files differ (compare.h). */
#include "ridecomfort/compare.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "yaml_tree.h"

/* One leaf; an allocation failure is recorded in L (the load fails: a list
 * with a leaf missing would show a difference that is not there). */
static void add(rc_loader *L, rc_flat_list *l, const char *path, const char *value)
{
    if (L->nomem) return;
    if (l->n == l->cap) {
        size_t cap = l->cap ? 2 * l->cap : 64;
        rc_flat_entry *items = realloc(l->items, cap * sizeof *items);
        if (!items) { rc_nomem(L); return; }
        l->items = items;
        l->cap = cap;
    }
    char *p = strdup(path), *v = strdup(value);
    if (!p || !v) { free(p); free(v); rc_nomem(L); return; }
    l->items[l->n++] = (rc_flat_entry){ p, v };
}

static void walk(rc_loader *L, const rc_node *n, const char *path, rc_flat_list *out)
{
    char p[600];
    if (n->type == RC_N_SCALAR) {
        add(L, out, path, n->text ? n->text : "");
    } else if (n->type == RC_N_MAP) {
        if (n->n == 0) add(L, out, path, "{}");
        for (int i = 0; i < n->n; i++) {
            rc_join_path(p, sizeof p, path, n->keys[i]->text);
            walk(L, n->vals[i], p, out);
        }
    } else {
        if (n->n == 0) add(L, out, path, "[]");
        for (int i = 0; i < n->n; i++) {
            snprintf(p, sizeof p, "%s[%d]", path, i);
            walk(L, n->vals[i], p, out);
        }
    }
}

rc_status rc_config_flatten(const char *path, rc_flat_list *out, rc_diag_list *diags)
{
    memset(out, 0, sizeof *out);
    rc_loader L = { .diags = diags };
    rc_node *root = rc_yaml_load_tree(&L, path, 0);
    rc_status st = root ? RC_OK : rc_parse_status(&L);
    if (root) walk(&L, root, "", out);
    st = rc_finish_loading(&L, root, path, st);
    if (st != RC_OK) rc_flat_list_clear(out);
    return st;
}

void rc_flat_list_clear(rc_flat_list *l)
{
    for (size_t i = 0; i < l->n; i++) {
        free(l->items[i].path);
        free(l->items[i].value);
    }
    free(l->items);
    memset(l, 0, sizeof *l);
}

static const char *lookup(const rc_flat_list *l, const char *path)
{
    for (size_t i = 0; i < l->n; i++)
        if (!strcmp(l->items[i].path, path)) return l->items[i].value;
    return NULL;
}

/* Equal as numbers when both are numbers, else as text. */
static bool same_value(const char *a, const char *b)
{
    char *ea, *eb;
    double x = strtod(a, &ea), y = strtod(b, &eb);
    if (ea != a && !*ea && eb != b && !*eb) return x == y;
    return !strcmp(a, b);
}

static bool is_name(const char *path) { return !strcmp(path, "name"); }

size_t rc_flat_differences(const rc_flat_list *base, const rc_flat_list *variant, rc_difference *out, size_t max)
{
    size_t n = 0;
    for (size_t i = 0; i < base->n; i++) {
        const rc_flat_entry *e = &base->items[i];
        const char *v = lookup(variant, e->path);
        if (is_name(e->path) || (v && same_value(e->value, v))) continue;
        if (n < max) out[n] = (rc_difference){ e->path, e->value, v };
        n++;
    }
    for (size_t i = 0; i < variant->n; i++) {
        const rc_flat_entry *e = &variant->items[i];
        if (is_name(e->path) || lookup(base, e->path)) continue;
        if (n < max) out[n] = (rc_difference){ e->path, NULL, e->value };
        n++;
    }
    return n;
}
