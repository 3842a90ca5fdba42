/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A CSV speed log (one column of speeds in m/s) read into a histogram density. */
#include "speed_log.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A CSV speed log (m/s) turned into a histogram density. */
void rc_read_speed_log(rc_loader *L, const rc_node *at, const char *csv, const char *column, int n_bins,
                       rc_speed_density *d, bool have_min, bool have_max)
{
    FILE *f = fopen(csv, "rb");
    if (!f) {
        rc_err(L, at, "speed.file: expected a readable CSV speed log, found '%s' (%s)", at->text, strerror(errno));
        return;
    }
    const char *file = rc_intern_file(L, csv);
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
                        rc_node tmp = { .file = file, .line = ln, .col = 1 };
                        rc_err(L, &tmp, "speed.column: expected a column named '%s' in the header, found none", column);
                        break;
                    }
                } else {
                    col = 0;
                }
                continue;
            }
            if (column) {
                rc_node tmp = { .file = file, .line = ln, .col = 1 };
                rc_err(L, &tmp, "speed.column: expected a header line naming '%s', found numbers", column);
                break;
            }
        }
        if (col >= nf) {
            rc_node tmp = { .file = file, .line = ln, .col = (int)strlen(line) + 1 };
            rc_err(L, &tmp, "speed log: expected at least %d columns, found %d", col + 1, nf);
            break;
        }
        char *end;
        errno = 0;
        double x = strtod(fields[col], &end);
        while (*end == ' ') end++;
        if (end == fields[col] || *end || !isfinite(x) || !(x > 0)) {
            /* a ride analysis is linearised about steady running: a standstill has no trim */
            rc_node tmp = { .file = file, .line = ln, .col = (int)(fields[col] - line) + 1 };
            rc_err(L, &tmp, "speed log: expected a positive speed in m/s (speed.min > 0; leave standstill out "
                "of the log), found '%s'", fields[col]);
            break;
        }
        if (n == RC_SPEED_LOG_MAX) {
            rc_node tmp = { .file = file, .line = ln, .col = 1 };
            rc_err(L, &tmp, "speed log: expected at most %d speeds, found more", RC_SPEED_LOG_MAX);
            break;
        }
        if (n == cap) {
            cap = cap ? 2 * cap : 256;
            double *nv = realloc(v, (size_t)cap * sizeof *nv);
            if (!nv) { rc_nomem(L); break; }
            v = nv;
        }
        v[n++] = x;
    }
    fclose(f);
    if (L->errors || L->nomem) { free(v); return; }
    if (n < 2) {
        rc_node tmp = { .file = file, .line = ln > 0 ? ln : 1, .col = 1 };
        rc_err(L, &tmp, "speed log: expected at least 2 speeds, found %d", n);
        free(v);
        return;
    }
    double lo = v[0], hi = v[0];
    for (int i = 1; i < n; i++) { lo = fmin(lo, v[i]); hi = fmax(hi, v[i]); }
    if (!have_min) d->vmin = lo;
    if (!have_max) d->vmax = hi;
    if (!(d->vmax > d->vmin)) {
        rc_err(L, at, "speed.file: expected speeds spanning a range, found all at %g m/s", lo);
        free(v);
        return;
    }
    int outside = 0;
    for (int i = 0; i < n; i++) outside += v[i] < d->vmin || v[i] > d->vmax;
    if (outside) {
        rc_err(L, at, "speed.file: expected speeds within [%g, %g] m/s, found %d outside", d->vmin, d->vmax, outside);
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
