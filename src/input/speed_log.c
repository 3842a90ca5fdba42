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

#define RC_LOG_MAX_COLUMNS 64

/* The state of one log being read: the current line, the column indices
 * (-1 until the header names them), the speeds and times read so far. */
typedef struct {
    rc_loader *L;
    const char *file;   /* interned */
    const char *column; /* speed column named in the mission, or NULL */
    const char *tname;  /* time column, or NULL */
    int ln, col, tcol, n, cap, tcap;
    double *v, *tv;
    bool header_done;
} log_reader;

/* The position (line r->ln, column c) of the log being read, for rc_err. */
#define LOG_AT(r, c) (&(rc_node){ .file = (r)->file, .line = (r)->ln, .col = (c) })

/* Split `line` on commas into fields (at most RC_LOG_MAX_COLUMNS); -1 (and
 * the error) when there are more. */
static int split_fields(log_reader *r, char *line, char **fields)
{
    int nf = 0;
    char *p = line;
    for (;;) {
        char *c = strchr(p, ',');
        if (nf == RC_LOG_MAX_COLUMNS) break;
        fields[nf++] = p;
        if (!c) return nf;
        *c = 0;
        p = c + 1;
    }
    rc_err(r->L, LOG_AT(r, (int)(p - line) + 1), "speed log: expected at most %d columns, found more", RC_LOG_MAX_COLUMNS);
    return -1;
}

/* The first line: a header naming the columns (1), the first row of numbers
 * (0), or an error (-1: a named column missing, or numbers where the mission
 * names a column). */
static int read_header(log_reader *r, char **fields, int nf)
{
    r->header_done = true;
    char *end;
    strtod(fields[0], &end);
    if (end != fields[0]) {
        if (!r->column && !r->tname) return 0;
        rc_err(r->L, LOG_AT(r, 1), "speed.%s: expected a header line naming '%s', found numbers",
               r->column ? "column" : "time_column", r->column ? r->column : r->tname);
        return -1;
    }
    if (r->tname && (r->tcol = header_index(fields, nf, r->tname)) < 0) {
        rc_err(r->L, LOG_AT(r, 1), "speed.time_column: expected a column named '%s' in the header, found none", r->tname);
        return -1;
    }
    if (r->column) {
        r->col = header_index(fields, nf, r->column);
        if (r->col < 0) {
            rc_err(r->L, LOG_AT(r, 1), "speed.column: expected a column named '%s' in the header, found none", r->column);
            return -1;
        }
    } else {
        r->col = 0;
    }
    return 1;
}

/* Field `c` of the row exists; otherwise the error, at the end of the line. */
static bool has_column(log_reader *r, const char *line, int c, int nf)
{
    if (c < nf) return true;
    rc_err(r->L, LOG_AT(r, (int)strlen(line) + 1), "speed log: expected at least %d columns, found %d", c + 1, nf);
    return false;
}

/* The row's time (s), later than the previous row's, appended to r->tv. */
static bool read_time(log_reader *r, const char *line, char **fields)
{
    char *end;
    double x = strtod(fields[r->tcol], &end);
    while (*end == ' ') end++;
    if (end == fields[r->tcol] || *end || !isfinite(x) || (r->n > 0 && !(x > r->tv[r->n - 1]))) {
        rc_err(r->L, LOG_AT(r, (int)(fields[r->tcol] - line) + 1),
               "speed log: expected a time in s later than the previous row's, found '%s'", fields[r->tcol]);
        return false;
    }
    if (!append(&r->tv, r->n, &r->tcap, x)) { rc_nomem(r->L); return false; }
    return true;
}

/* The row's speed (m/s, positive), appended to r->v. */
static bool read_speed(log_reader *r, const char *line, char **fields)
{
    char *end;
    errno = 0;
    double x = strtod(fields[r->col], &end);
    while (*end == ' ') end++;
    if (end == fields[r->col] || *end || !isfinite(x) || !(x > 0)) {
        /* a ride analysis is linearised about steady running: a standstill has no trim */
        rc_err(r->L, LOG_AT(r, (int)(fields[r->col] - line) + 1),
               "speed log: expected a positive speed in m/s (speed.min > 0; leave standstill out "
               "of the log), found '%s'", fields[r->col]);
        return false;
    }
    if (r->n == RC_SPEED_LOG_MAX) {
        rc_err(r->L, LOG_AT(r, 1), "speed log: expected at most %d speeds, found more", RC_SPEED_LOG_MAX);
        return false;
    }
    if (!append(&r->v, r->n, &r->cap, x)) { rc_nomem(r->L); return false; }
    r->n++;
    return true;
}

/* One line of the log (its newline removed); false ends the reading (an error). */
static bool read_line(log_reader *r, char *line)
{
    if (!line[0] || line[0] == '#') return true;
    char *fields[RC_LOG_MAX_COLUMNS];
    int nf = split_fields(r, line, fields);
    if (nf < 0) return false;
    if (!r->header_done) {
        int h = read_header(r, fields, nf);
        if (h) return h > 0;
    }
    if (!has_column(r, line, r->tcol, nf)) return false;
    if (r->tcol >= 0 && !read_time(r, line, fields)) return false;
    return has_column(r, line, r->col, nf) && read_speed(r, line, fields);
}

/* Every line of f, up to the first error. */
static void read_rows(log_reader *r, FILE *f)
{
    char line[4096];
    while (fgets(line, sizeof line, f)) {
        r->ln++;
        size_t len = strlen(line);
        if (len == sizeof line - 1 && line[len - 1] != '\n' && !feof(f)) {
            rc_err(r->L, LOG_AT(r, (int)sizeof line), "speed log: expected lines of at most %d characters, found a longer one",
                   (int)sizeof line - 2);
            return;
        }
        line[strcspn(line, "\r\n")] = 0;
        if (!read_line(r, line)) return;
    }
}

/* The speeds' range sets the density's unless the mission gives it; every
 * speed within it. */
static bool check_range(rc_loader *L, const rc_node *at, const double *v, int n, rc_speed_density *d,
                        bool have_min, bool have_max)
{
    double lo = v[0], hi = v[0];
    for (int i = 1; i < n; i++) { lo = fmin(lo, v[i]); hi = fmax(hi, v[i]); }
    if (!have_min) d->vmin = lo;
    if (!have_max) d->vmax = hi;
    if (!(d->vmax > d->vmin)) {
        rc_err(L, at, "speed.file: expected speeds spanning a range, found all at %g m/s", lo);
        return false;
    }
    int outside = 0;
    for (int i = 0; i < n; i++) outside += v[i] < d->vmin || v[i] > d->vmax;
    if (outside) {
        rc_err(L, at, "speed.file: expected speeds within [%g, %g] m/s, found %d outside", d->vmin, d->vmax, outside);
        return false;
    }
    return true;
}

/* The n speeds as an n_bins histogram density over [vmin, vmax]. */
static void histogram(rc_speed_density *d, const double *v, int n, int n_bins)
{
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
}

/* The timed samples into *keep (t from 0; from the sample rate without a time
 * column), which takes over r's arrays. */
static void keep_timed(log_reader *r, const rc_speed_log_timing *timing, rc_speed_log *keep)
{
    int n = r->n;
    double *tv = r->tv;
    keep->n = n;
    keep->v = r->v;
    keep->t = tv ? tv : malloc(sizeof(double) * (size_t)n);
    r->v = r->tv = NULL;
    if (!keep->t) { rc_nomem(r->L); free(keep->v); *keep = (rc_speed_log){ 0 }; return; }
    double t0 = tv ? tv[0] : 0;
    for (int i = 0; i < n; i++) keep->t[i] = tv ? tv[i] - t0 : i / timing->sample_rate;
}

/* A CSV speed log (m/s) turned into a histogram density; with a time column
 * or a sample rate, the timed samples too (into keep, when not NULL). */
void rc_read_speed_log(rc_loader *L, const rc_node *at, const char *csv, const char *column, int n_bins,
                       rc_speed_density *d, bool have_min, bool have_max, const rc_speed_log_timing *timing,
                       rc_speed_log *keep)
{
    FILE *f = fopen(csv, "rb");
    if (!f) {
        rc_err(L, at, "speed.file: expected a readable CSV speed log, found '%s' (%s)", at->text, strerror(errno));
        return;
    }
    log_reader r = { .L = L, .file = rc_intern_file(L, csv), .column = column,
                     .tname = timing ? timing->time_column : NULL, .col = column ? -1 : 0, .tcol = -1 };
    read_rows(&r, f);
    fclose(f);
    if (L->errors || L->nomem) { free(r.v); free(r.tv); return; }
    if (r.n < 2) {
        if (r.ln < 1) r.ln = 1;
        rc_err(L, LOG_AT(&r, 1), "speed log: expected at least 2 speeds, found %d", r.n);
    } else if (check_range(L, at, r.v, r.n, d, have_min, have_max)) {
        histogram(d, r.v, r.n, n_bins);
        if (keep && timing && (r.tv || timing->sample_rate > 0)) keep_timed(&r, timing, keep);
    }
    free(r.v);
    free(r.tv);
}
