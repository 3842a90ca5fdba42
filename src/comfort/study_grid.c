/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Full factorial grids of overrides: validated once (each value alone, the
 * coupled keys in every combination), then each design written straight
 * into a copy of the base vehicle when every axis is one field of it (learnt
 * from the schema walk), else through the walk; run in blocks on threads
 * with rows delivered in design order. */
#include "ridecomfort/study.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define BLOCK 256
#define MAX_COUPLED_COMBINATIONS 100000L

struct rc_study_grid {
    const rc_study *s;
    const rc_vehicle_source *src;
    int n_axes;
    char path[RC_STUDY_MAX_AXES][RC_MAX_PATH_LEN];
    char origin[RC_STUDY_MAX_AXES][256];
    int line[RC_STUDY_MAX_AXES], col[RC_STUDY_MAX_AXES]; /* mark in origin (0: none) */
    int n[RC_STUDY_MAX_AXES];
    double *values[RC_STUDY_MAX_AXES];
    long size;
    bool direct;                         /* every axis is one double of rc_vehicle */
    bool nomem;                          /* an allocation failed while checking the axes */
    long offset[RC_STUDY_MAX_AXES];      /* its byte offset, -1: never differs from the base */
};

void rc_study_grid_destroy(rc_study_grid *g)
{
    if (!g) return;
    for (int a = 0; a < g->n_axes; a++) free(g->values[a]);
    free(g);
}

long rc_study_grid_size(const rc_study_grid *g) { return g->size; }

static int axis_index(const rc_study_grid *g, long i, int a)
{
    for (int b = g->n_axes - 1; b > a; b--) i /= g->n[b];
    return (int)(i % g->n[a]);
}

double rc_study_grid_value(const rc_study_grid *g, long i, int a) { return g->values[a][axis_index(g, i, a)]; }

static rc_override override_of(const rc_study_grid *g, int a, double value)
{
    rc_override o = { g->path[a], value, g->origin[a], g->line[a], g->col[a] };
    return o;
}

/* Which double of rc_vehicle the walk changed to `value`: 1 one field (its
 * offset in *off), 0 none, -1 anything else. */
static int changed_field(const rc_vehicle *base, const rc_vehicle *v, double value, long *off)
{
    const unsigned char *a = (const unsigned char *)base, *b = (const unsigned char *)v;
    long first = -1, last = -1;
    for (long k = 0; k < (long)sizeof *v; k++)
        if (a[k] != b[k]) { if (first < 0) first = k; last = k; }
    if (first < 0) return 0;
    long o = first - first % (long)sizeof(double);
    if (last >= o + (long)sizeof(double)) return -1;
    double x;
    memcpy(&x, b + o, sizeof x);
    if (x != value) return -1;
    *off = o;
    return 1;
}

/* Validate every value of axis a alone and learn its field. */
static void check_axis(rc_study_grid *g, int a, rc_diag_list *diags)
{
    const rc_vehicle *base = rc_study_base(g->s);
    g->offset[a] = -1;
    for (int k = 0; k < g->n[a]; k++) {
        rc_override o = override_of(g, a, g->values[a][k]);
        rc_vehicle v;
        rc_status st = rc_vehicle_source_apply(g->src, &o, 1, &v, diags);
        if (st == RC_ERR_NOMEM) { g->nomem = true; return; }
        if (st != RC_OK) {
            if (diags->n >= 20) return; /* enough said */
            continue;
        }
        long off = -1;
        int c = changed_field(base, &v, o.value, &off);
        if (c < 0 || (c == 1 && g->offset[a] >= 0 && g->offset[a] != off)) g->direct = false;
        if (c == 1) g->offset[a] = off;
    }
}

/* Every combination of the coupled axes, each through the schema walk. */
static void check_coupled(rc_study_grid *g, rc_diag_list *diags)
{
    int ax[RC_STUDY_MAX_AXES], nc = 0;
    long combos = 1;
    for (int a = 0; a < g->n_axes; a++)
        if (rc_vehicle_path_is_coupled(g->path[a]) && g->n[a] > 1) {
            ax[nc++] = a;
            combos *= g->n[a];
            if (combos > MAX_COUPLED_COMBINATIONS) break;
        }
    if (nc < 2) return;
    if (combos > MAX_COUPLED_COMBINATIONS) {
        rc_diag_add(diags, g->origin[ax[0]], 0, 0,
                    "expected at most %ld combinations of keys checked against each other (geometry, mounts, springs), found more",
                    MAX_COUPLED_COMBINATIONS);
        return;
    }
    for (long c = 0; c < combos && diags->n < 20; c++) {
        rc_override o[RC_STUDY_MAX_AXES];
        long r = c;
        for (int j = nc - 1; j >= 0; j--) {
            o[j] = override_of(g, ax[j], g->values[ax[j]][r % g->n[ax[j]]]);
            r /= g->n[ax[j]];
        }
        rc_vehicle v;
        if (rc_vehicle_source_apply(g->src, o, nc, &v, diags) == RC_ERR_NOMEM) { g->nomem = true; return; }
    }
}

rc_status rc_study_grid_create(const rc_study *s, const rc_vehicle_source *src, const rc_study_axis *axes,
                               int n_axes, bool allow_large, rc_study_grid **out, rc_diag_list *diags)
{
    *out = NULL;
    if (n_axes < 1 || n_axes > RC_STUDY_MAX_AXES) {
        rc_diag_add(diags, "--set", 0, 0, "expected 1 to %d swept parameters, found %d", RC_STUDY_MAX_AXES, n_axes);
        return RC_ERR_INPUT;
    }
    rc_study_grid *g = calloc(1, sizeof *g);
    if (!g) return RC_ERR_NOMEM;
    g->s = s;
    g->src = src;
    g->n_axes = n_axes;
    g->size = 1;
    g->direct = true;
    size_t errors = diags->n;
    for (int a = 0; a < n_axes; a++) {
        const rc_study_axis *x = &axes[a];
        snprintf(g->origin[a], sizeof g->origin[a], "%s", x->origin ? x->origin : "--set");
        g->line[a] = x->line;
        g->col[a] = x->col;
        if (!x->path || strlen(x->path) >= RC_MAX_PATH_LEN) {
            rc_diag_add(diags, g->origin[a], g->line[a], g->col[a], "expected a key path of fewer than %d characters", RC_MAX_PATH_LEN);
            continue;
        }
        snprintf(g->path[a], sizeof g->path[a], "%s", x->path);
        for (int b = 0; b < a; b++)
            if (!strcmp(g->path[b], g->path[a]))
                rc_diag_add(diags, g->origin[a], g->line[a], g->col[a], "%s: expected each parameter once, found it again (first in %s)",
                            x->path, g->origin[b]);
        if (x->n < 1 || x->n > RC_STUDY_MAX_VALUES) {
            rc_diag_add(diags, g->origin[a], g->line[a], g->col[a], "%s: expected 1 to %d values, found %d (an empty grid)", x->path,
                        RC_STUDY_MAX_VALUES, x->n);
            continue;
        }
        g->n[a] = x->n;
        if (!(g->values[a] = malloc((size_t)x->n * sizeof *g->values[a]))) { rc_study_grid_destroy(g); return RC_ERR_NOMEM; }
        memcpy(g->values[a], x->values, (size_t)x->n * sizeof *g->values[a]);
        if (g->size > 0 && g->size <= 4 * RC_STUDY_MAX_DESIGNS * (long)RC_STUDY_MAX_VALUES / x->n) g->size *= x->n;
        else g->size = -1; /* beyond any limit */
    }
    if (diags->n == errors && !allow_large && (g->size < 0 || g->size > RC_STUDY_MAX_DESIGNS))
        rc_diag_add(diags, g->origin[n_axes - 1], g->line[n_axes - 1], g->col[n_axes - 1],
                    "expected a grid of at most %ld designs (--allow-large for more), found %s", RC_STUDY_MAX_DESIGNS,
                    g->size < 0 ? "more than can be counted" : "more");
    if (diags->n == errors && g->size < 0)
        rc_diag_add(diags, g->origin[n_axes - 1], 0, 0, "expected a grid whose size fits a long, found more designs");
    for (int a = 0; a < n_axes && diags->n == errors && !g->nomem; a++) check_axis(g, a, diags);
    if (diags->n == errors && !g->nomem) check_coupled(g, diags);
    if (g->nomem || diags->n != errors) {
        bool nomem = g->nomem;
        rc_study_grid_destroy(g);
        return nomem ? RC_ERR_NOMEM : RC_ERR_INPUT;
    }
    *out = g;
    return RC_OK;
}

rc_status rc_study_grid_eval(const rc_study_grid *g, rc_study_workspace *ws, long i, rc_study_result *res)
{
    rc_vehicle v;
    if (g->direct) {
        v = *rc_study_base(g->s);
        for (int a = 0; a < g->n_axes; a++) {
            double x = rc_study_grid_value(g, i, a);
            if (g->offset[a] >= 0) memcpy((char *)&v + g->offset[a], &x, sizeof x);
        }
    } else {
        rc_override o[RC_STUDY_MAX_AXES];
        for (int a = 0; a < g->n_axes; a++) o[a] = override_of(g, a, rc_study_grid_value(g, i, a));
        rc_diag_list d = { 0 };
        rc_status st = rc_vehicle_source_apply(g->src, o, g->n_axes, &v, &d);
        if (st != RC_OK) {
            memset(res, 0, sizeof *res);
            res->status = st;
            snprintf(res->message, sizeof res->message, "%s", d.n ? d.items[0].message : rc_status_str(st));
            rc_diag_list_clear(&d);
            return st == RC_ERR_NOMEM ? st : RC_OK;
        }
        rc_diag_list_clear(&d);
    }
    return rc_study_eval_vehicle(g->s, ws, &v, res);
}

void rc_study_shard_range(long n_designs, int k, int n, long *first, long *count)
{
    long a = n_designs / n * (k - 1) + (n_designs % n < k - 1 ? n_designs % n : k - 1);
    long b = n_designs / n * k + (n_designs % n < k ? n_designs % n : k);
    *first = a;
    *count = b - a;
}

/* ---- threads: blocks of designs, rows in order ---- */

typedef struct {
    const rc_study_grid *g;
    rc_study_workspace *ws;
    long first;                 /* of the block */
    long count;
    rc_study_result *res;       /* count */
    atomic_long *next;
    atomic_int *status;
} worker;

static void *work(void *arg)
{
    worker *w = arg;
    for (;;) {
        long k = atomic_fetch_add(w->next, 1);
        if (k >= w->count) break;
        rc_status st = rc_study_grid_eval(w->g, w->ws, w->first + k, &w->res[k]);
        if (st != RC_OK) atomic_store(w->status, (int)st);
    }
    return NULL;
}

/* Evaluate one block on `jobs` threads (the calling one included). */
static rc_status run_block(worker *wk, int jobs, long first, long count)
{
    atomic_long next = 0;
    atomic_int status = RC_OK;
    pthread_t tid[256];
    int started = 0;
    for (int t = 0; t < jobs; t++) {
        wk[t].first = first;
        wk[t].count = count;
        wk[t].next = &next;
        wk[t].status = &status;
    }
    for (int t = 1; t < jobs; t++)
        if (pthread_create(&tid[t], NULL, work, &wk[t]) == 0) started = t;
        else break;
    work(&wk[0]);
    for (int t = 1; t <= started; t++) pthread_join(tid[t], NULL);
    return (rc_status)atomic_load(&status);
}

rc_status rc_study_grid_run(const rc_study_grid *g, long first, long count, int jobs,
                            int (*row)(void *user, long i, const rc_study_result *res),
                            void (*progress)(void *user, long done, long total), void *user)
{
    if (jobs < 1) jobs = 1;
    if (jobs > 256) jobs = 256;
    long block = BLOCK * (long)jobs;
    rc_study_result *res = malloc((size_t)block * sizeof *res);
    worker *wk = calloc((size_t)jobs, sizeof *wk);
    rc_status st = res && wk ? RC_OK : RC_ERR_NOMEM;
    for (int t = 0; t < jobs && st == RC_OK; t++) {
        wk[t].g = g;
        wk[t].res = res;
        st = rc_study_workspace_create(g->s, &wk[t].ws);
    }
    for (long b = 0; b < count && st == RC_OK; b += block) {
        long n = count - b < block ? count - b : block;
        st = run_block(wk, jobs, first + b, n);
        for (long k = 0; k < n && st == RC_OK; k++)
            if (row(user, first + b + k, &res[k]) != 0) st = RC_ERR_IO;
        if (progress && st == RC_OK) progress(user, b + n, count);
    }
    for (int t = 0; wk && t < jobs; t++) rc_study_workspace_destroy(wk[t].ws);
    free(wk);
    free(res);
    return st;
}
