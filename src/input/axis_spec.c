/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A swept parameter as written by a user (`sweep --set`, a template's
 * `set:`): PATH=LO:HI:N or PATH=v1,v2,... */
#include "ridecomfort/study.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A finite number of t[0..len) in the vehicle files' decimal notation (no
 * hexadecimal, no spaces, no inf or nan); false with why. */
static bool spec_number(const char *t, size_t len, double *x, char *why, size_t nwhy)
{
    char buf[64], *end;
    if (len > 0 && len < sizeof buf && strspn(t, "0123456789+-.eE") >= len) {
        memcpy(buf, t, len);
        buf[len] = 0;
        errno = 0;
        *x = strtod(buf, &end);
        if (!*end && !errno && isfinite(*x)) return true;
    }
    snprintf(why, nwhy, "expected a finite decimal number, found '%.*s'", (int)len, t);
    return false;
}

/* LO:HI:N: N evenly spaced values with both ends. */
static rc_status parse_range(const char *spec, double **values, int *n, char *why, size_t nwhy)
{
    const char *c1 = strchr(spec, ':'), *c2 = strchr(c1 + 1, ':');
    double lo, hi, cnt;
    if (!c2 || strchr(c2 + 1, ':')) {
        snprintf(why, nwhy, "expected a range LO:HI:N, found '%s'", spec);
        return RC_ERR_INPUT;
    }
    if (!spec_number(spec, (size_t)(c1 - spec), &lo, why, nwhy) ||
        !spec_number(c1 + 1, (size_t)(c2 - c1 - 1), &hi, why, nwhy) ||
        !spec_number(c2 + 1, strlen(c2 + 1), &cnt, why, nwhy))
        return RC_ERR_INPUT;
    if (cnt != floor(cnt) || cnt < 1 || cnt > RC_STUDY_MAX_VALUES || (cnt == 1 && lo != hi) || (cnt > 1 && !(hi > lo))) {
        snprintf(why, nwhy, "expected LO < HI and a whole N from 2 to %d (or LO = HI with N = 1), found '%s'%s",
                 RC_STUDY_MAX_VALUES, spec, cnt == 0 ? " (an empty grid)" : "");
        return RC_ERR_INPUT;
    }
    *n = (int)cnt;
    if (!(*values = malloc((size_t)*n * sizeof **values))) return RC_ERR_NOMEM;
    for (int k = 0; k < *n; k++) (*values)[k] = k == *n - 1 ? hi : lo + (hi - lo) * k / (*n - 1.0);
    return RC_OK;
}

/* v1,v2,...: distinct values in the order given. */
static rc_status parse_list(const char *spec, double **values, int *n, char *why, size_t nwhy)
{
    int cap = 1;
    for (const char *c = spec; *c; c++) cap += *c == ',';
    if (cap > RC_STUDY_MAX_VALUES) {
        snprintf(why, nwhy, "expected at most %d values, found %d", RC_STUDY_MAX_VALUES, cap);
        return RC_ERR_INPUT;
    }
    if (!(*values = malloc((size_t)cap * sizeof **values))) return RC_ERR_NOMEM;
    *n = 0;
    for (const char *t = spec;; t++) {
        size_t len = strcspn(t, ",");
        bool ok = spec_number(t, len, &(*values)[*n], why, nwhy);
        for (int k = 0; ok && k < *n; k++)
            if ((*values)[k] == (*values)[*n]) {
                snprintf(why, nwhy, "expected distinct values, found %.*s twice", (int)len, t);
                ok = false;
            }
        if (!ok) { free(*values); *values = NULL; return RC_ERR_INPUT; }
        (*n)++;
        t += len;
        if (!*t) break;
    }
    return RC_OK;
}

rc_status rc_study_axis_parse(const char *text, char *path, size_t np, double **values, int *n, char *why, size_t nwhy)
{
    *values = NULL;
    *n = 0;
    why[0] = 0;
    const char *eq = strchr(text, '=');
    if (!eq || eq == text || (size_t)(eq - text) >= np || !eq[1]) {
        snprintf(why, nwhy, "expected PATH=LO:HI:N or PATH=v1,v2,..., found '%s'", text);
        return RC_ERR_INPUT;
    }
    snprintf(path, np, "%.*s", (int)(eq - text), text);
    const char *spec = eq + 1;
    return strchr(spec, ':') ? parse_range(spec, values, n, why, nwhy) : parse_list(spec, values, n, why, nwhy);
}
