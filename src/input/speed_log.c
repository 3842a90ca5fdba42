/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A CSV speed log (one column of speeds in m/s) read into a histogram density. */
#include "speed_log.h"

#include <errno.h>
#include <stdbool.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Index of the header field named `name` (quotes and spaces around it
 * ignored), or -1. */
static int header_index(char **fields, int nf, const char *name)
{
    for (int i = 0; i < nf; i++) {
        char *s = fields[i];
        while (*s == ' ' || *s == '"') s++;
        size_t l = strcspn(s, "\" ");
        if (strlen(name) == l && !strncmp(s, name, l)) return i;
    }
    return -1;
}

/* Append x to *a (size *n, capacity *cap); false on allocation failure. */
static bool append(double **a, int n, int *cap, double x)
{
    if (n == *cap) {
        int c = *cap ? 2 * *cap : 256;
        double *na = realloc(*a, (size_t)c * sizeof *na);
        if (!na) return false;
        *a = na;
        *cap = c;
    }
    (*a)[n] = x;
    return true;
}

/* A CSV speed log (m/s) turned into a histogram density; with a time column
 * or a sample rate, the timed samples too (into keep, when not NULL). */
#define RC_LOG_MAX_COLUMNS 64

void rc_read_speed_log(rc_loader *L, const rc_node *at, const char *csv, const char *column, int n_bins,
                       rc_speed_density *d, bool have_min, bool have_max, const rc_speed_log_timing *timing,
                       rc_speed_log *keep)
{
    FILE *f = fopen(csv, "rb");
    if (!f) {
        rc_err(L, at, "speed.file: expected a readable CSV speed log, found '%s' (%s)", at->text, strerror(errno));
        return;
    }
    const char *file = rc_intern_file(L, csv);
    char line[4096];
    int ln = 0, col = column ? -1 : 0, tcol = -1, n = 0, cap = 0, tcap = 0;
    double *v = NULL, *tv = NULL;
    const char *tname = timing ? timing->time_column : NULL;
    bool header_done = false;
    while (fgets(line, sizeof line, f)) {
        ln++;
        size_t len = strlen(line);
        if (len == sizeof line - 1 && line[len - 1] != '\n' && !feof(f)) {
            rc_node tmp = { .file = file, .line = ln, .col = (int)sizeof line };
            rc_err(L, &tmp, "speed log: expected lines of at most %d characters, found a longer one", (int)sizeof line - 2);
            break;
        }
        line[strcspn(line, "\r\n")] = 0;
        if (!line[0] || line[0] == '#') continue;
        /* split on commas */
        char *fields[RC_LOG_MAX_COLUMNS];
        int nf = 0;
        char *p = line;
        for (;;) {
            char *c = strchr(p, ',');
            if (nf == RC_LOG_MAX_COLUMNS) break;
            fields[nf++] = p;
            if (!c) { p = NULL; break; }
            *c = 0;
            p = c + 1;
        }
        if (p) {
            rc_node tmp = { .file = file, .line = ln, .col = (int)(p - line) + 1 };
            rc_err(L, &tmp, "speed log: expected at most %d columns, found more", RC_LOG_MAX_COLUMNS);
            break;
        }
        if (!header_done) {
            header_done = true;
            char *end;
            strtod(fields[0], &end);
            bool numeric = end != fields[0];
            if (!numeric) {
                if (tname && (tcol = header_index(fields, nf, tname)) < 0) {
                    rc_node tmp = { .file = file, .line = ln, .col = 1 };
                    rc_err(L, &tmp, "speed.time_column: expected a column named '%s' in the header, found none", tname);
                    break;
                }
                if (column) {
                    col = header_index(fields, nf, column);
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
            if (column || tname) {
                rc_node tmp = { .file = file, .line = ln, .col = 1 };
                rc_err(L, &tmp, "speed.%s: expected a header line naming '%s', found numbers",
                       column ? "column" : "time_column", column ? column : tname);
                break;
            }
        }
        if (tcol >= nf) {
            rc_node tmp = { .file = file, .line = ln, .col = (int)strlen(line) + 1 };
            rc_err(L, &tmp, "speed log: expected at least %d columns, found %d", tcol + 1, nf);
            break;
        }
        if (tcol >= 0) {
            char *end;
            double x = strtod(fields[tcol], &end);
            while (*end == ' ') end++;
            if (end == fields[tcol] || *end || !isfinite(x) || (n > 0 && !(x > tv[n - 1]))) {
                rc_node tmp = { .file = file, .line = ln, .col = (int)(fields[tcol] - line) + 1 };
                rc_err(L, &tmp, "speed log: expected a time in s later than the previous row's, found '%s'",
                       fields[tcol]);
                break;
            }
            if (!append(&tv, n, &tcap, x)) { rc_nomem(L); break; }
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
        if (!append(&v, n, &cap, x)) { rc_nomem(L); break; }
        n++;
    }
    fclose(f);
    if (L->errors || L->nomem) { free(v); free(tv); return; }
    if (n < 2) {
        rc_node tmp = { .file = file, .line = ln > 0 ? ln : 1, .col = 1 };
        rc_err(L, &tmp, "speed log: expected at least 2 speeds, found %d", n);
        free(v);
        free(tv);
        return;
    }
    double lo = v[0], hi = v[0];
    for (int i = 1; i < n; i++) { lo = fmin(lo, v[i]); hi = fmax(hi, v[i]); }
    if (!have_min) d->vmin = lo;
    if (!have_max) d->vmax = hi;
    if (!(d->vmax > d->vmin)) {
        rc_err(L, at, "speed.file: expected speeds spanning a range, found all at %g m/s", lo);
        free(v);
        free(tv);
        return;
    }
    int outside = 0;
    for (int i = 0; i < n; i++) outside += v[i] < d->vmin || v[i] > d->vmax;
    if (outside) {
        rc_err(L, at, "speed.file: expected speeds within [%g, %g] m/s, found %d outside", d->vmin, d->vmax, outside);
        free(v);
        free(tv);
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
    if (keep && timing && (tv || timing->sample_rate > 0)) {
        keep->n = n;
        keep->v = v;
        keep->t = tv ? tv : malloc(sizeof(double) * (size_t)n);
        if (!keep->t) { rc_nomem(L); free(v); *keep = (rc_speed_log){ 0 }; return; }
        double t0 = tv ? tv[0] : 0;
        for (int i = 0; i < n; i++) keep->t[i] = tv ? tv[i] - t0 : i / timing->sample_rate;
        return;
    }
    free(v);
    free(tv);
}
