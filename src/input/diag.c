/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "ridecomfort/diag.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int rc_diag_add(rc_diag_list *l, const char *file, int line, int column, const char *fmt, ...)
{
    if (l->n == l->cap) {
        size_t cap = l->cap ? 2 * l->cap : 8;
        rc_diag *items = realloc(l->items, cap * sizeof *items);
        if (!items) return -1;
        l->items = items;
        l->cap = cap;
    }
    va_list ap;
    va_start(ap, fmt);
    char buf[1024];
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    rc_diag d = { .file = strdup(file ? file : "<input>"), .line = line, .column = column, .message = strdup(buf) };
    if (!d.file || !d.message) {
        free(d.file);
        free(d.message);
        return -1;
    }
    l->items[l->n++] = d;
    return 0;
}

char *rc_diag_format(const rc_diag_list *l, size_t i)
{
    const rc_diag *d = &l->items[i];
    size_t n = strlen(d->file) + strlen(d->message) + 64;
    char *s = malloc(n);
    if (!s) return NULL;
    if (d->line > 0)
        snprintf(s, n, "%s:%d:%d: error: %s", d->file, d->line, d->column, d->message);
    else
        snprintf(s, n, "%s: error: %s", d->file, d->message);
    return s;
}

void rc_diag_list_clear(rc_diag_list *l)
{
    if (!l) return;
    for (size_t i = 0; i < l->n; i++) {
        free(l->items[i].file);
        free(l->items[i].message);
        free(l->items[i].source);
    }
    free(l->items);
    l->items = NULL;
    l->n = l->cap = 0;
}
