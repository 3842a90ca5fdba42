/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The mission schema: speed density, road, weightings, factors. */
#include "ridecomfort/config.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "schema.h"
#include "speed_log.h"

/* speed: beta by exponents a, b or by mean and std on [min, max]; false when
 * reading stops at an error (the range is then not checked). */
static bool read_beta(rc_scope *s, const rc_node *dn, rc_speed_density *d)
{
    char path[512];
    bool ab = rc_has(s, "a") || rc_has(s, "b"), ms = rc_has(s, "mean") || rc_has(s, "std");
    if (ab && ms) {
        rc_err(s->L, dn, "speed: expected either a and b or mean and std, found both");
        return false;
    }
    if (!ms) {
        d->a = rc_number(s, "a", true, 1, RC_POSITIVE, "beta exponent a");
        d->b = rc_number(s, "b", true, 1, RC_POSITIVE, "beta exponent b");
    } else {
        double mu = rc_number(s, "mean", true, 20, RC_POSITIVE, "mean speed in m/s");
        double sd = rc_number(s, "std", true, 5, RC_POSITIVE, "speed standard deviation in m/s");
        double L = d->vmax - d->vmin, m1 = (mu - d->vmin) / L, v1 = sd * sd / (L * L);
        double nu = m1 * (1 - m1) / v1 - 1;
        if (s->L->errors) return false;
        if (!(m1 > 0 && m1 < 1)) {
            const rc_node *n = rc_find(s, "mean", path, sizeof path);
            rc_err(s->L, n, "%s: expected a mean inside (%g, %g) m/s, found %s", path, d->vmin, d->vmax, n->text);
        } else if (!(nu > 0)) {
            const rc_node *n = rc_find(s, "std", path, sizeof path);
            rc_err(s->L, n, "%s: expected a standard deviation below %.4g m/s for this mean and range, found %s",
                path, sqrt(m1 * (1 - m1)) * L, n->text);
        } else {
            d->a = m1 * nu;
            d->b = (1 - m1) * nu;
        }
    }
    return true;
}

/* speed: a histogram of relative times in bins between edges (m/s). */
static void read_histogram(rc_scope *s, rc_speed_density *d, bool have_min, bool have_max)
{
    char path[512], b[300];
    const rc_node *e = rc_find(s, "edges", path, sizeof path), *w = NULL;
    char wpath[512];
    w = rc_find(s, "weights", wpath, sizeof wpath);
    if (!e || !w) {
        rc_err(s->L, s->map, "%s: expected edges and weights for a histogram, found %s missing", s->path,
            !e ? "edges" : "weights");
        return;
    }
    if (e->type != RC_N_SEQ || e->n < 2 || e->n > RC_MAX_BINS + 1) {
        char cnt[48];
        snprintf(cnt, sizeof cnt, "%d speeds", e->n);
        rc_err(s->L, e, "%s: expected a sequence of 2 to %d speeds in m/s, found %s", path, RC_MAX_BINS + 1,
            e->type == RC_N_SEQ ? cnt : rc_describe(e, b, sizeof b));
        return;
    }
    if (w->type != RC_N_SEQ || w->n != e->n - 1) {
        char cnt[32];
        snprintf(cnt, sizeof cnt, "%d", w->n);
        rc_err(s->L, w, "%s: expected %d weights (one per bin), found %s", wpath, e->n - 1,
            w->type == RC_N_SEQ ? cnt : rc_describe(w, b, sizeof b));
        return;
    }
    d->kind = RC_SPEED_HISTOGRAM;
    d->n_bins = w->n;
    double total = 0;
    for (int i = 0; i < e->n; i++) {
        char ip[540];
        snprintf(ip, sizeof ip, "%s[%d]", path, i);
        if (!rc_number_node(s, e->vals[i], ip, RC_POSITIVE, "speed in m/s", &d->edges[i])) return;
        if (i > 0 && !(d->edges[i] > d->edges[i - 1])) {
            rc_err(s->L, e->vals[i], "%s: expected increasing edges, found %s after %g", ip, e->vals[i]->text,
                d->edges[i - 1]);
            return;
        }
    }
    for (int i = 0; i < w->n; i++) {
        char ip[540];
        snprintf(ip, sizeof ip, "%s[%d]", wpath, i);
        if (!rc_number_node(s, w->vals[i], ip, RC_NONNEG, "relative time in the bin", &d->density[i])) return;
        total += d->density[i];
    }
    if (!(total > 0)) {
        rc_err(s->L, w, "%s: expected some positive weight, found all zero", wpath);
        return;
    }
    for (int i = 0; i < d->n_bins; i++) d->density[i] /= total * (d->edges[i + 1] - d->edges[i]);
    if (have_min && d->vmin != d->edges[0]) {
        const rc_node *n = rc_find(s, "min", path, sizeof path);
        rc_err(s->L, n, "%s: expected the first histogram edge %g, found %s", path, d->edges[0], n->text);
    }
    if (have_max && d->vmax != d->edges[d->n_bins]) {
        const rc_node *n = rc_find(s, "max", path, sizeof path);
        rc_err(s->L, n, "%s: expected the last histogram edge %g, found %s", path, d->edges[d->n_bins], n->text);
    }
    d->vmin = d->edges[0];
    d->vmax = d->edges[d->n_bins];
    return;
}

/* speed: a histogram made from a CSV speed log. */
static void read_log(rc_scope *s, const char *mission_path, rc_speed_density *d, bool have_min, bool have_max,
                     rc_speed_log *keep)
{
    const rc_node *fn = rc_string_node(s, "file", true, "the path of a CSV speed log");
    const rc_node *cn = rc_string_node(s, "column", false, "a column name");
    double nb = rc_number(s, "bins", false, 20, RC_POSITIVE, "number of histogram bins");
    /* timed logs can be replayed by `simulate`: a time column or a fixed rate */
    const rc_node *tn = rc_string_node(s, "time_column", false, "the name of a time column in s");
    rc_speed_log_timing timing = { tn ? tn->text : NULL,
                                   rc_number(s, "sample_rate", false, 0, RC_POSITIVE, "log sample rate in Hz") };
    if (tn && timing.sample_rate > 0) {
        char p2[512];
        const rc_node *n = rc_find(s, "sample_rate", p2, sizeof p2);
        rc_err(s->L, n, "%s: expected either speed.time_column or speed.sample_rate, found both", p2);
    }
    if (!fn || s->L->errors) return;
    if (nb != floor(nb) || nb > RC_MAX_BINS) {
        char p2[512];
        const rc_node *n = rc_find(s, "bins", p2, sizeof p2);
        rc_err(s->L, n, "%s: expected a whole number of bins up to %d, found %g", p2, RC_MAX_BINS, nb);
        return;
    }
    char csv[4096];
    rc_relative_to(mission_path, fn->text, csv, sizeof csv);
    rc_read_speed_log(s->L, fn, csv, cn ? cn->text : NULL, (int)nb, d, have_min, have_max, &timing, keep);
    return;
}

static void read_speed(rc_scope *top, const char *mission_path, rc_speed_density *d, rc_speed_log *keep)
{
    static const char *const keys[] = { "min", "max", "distribution", "a", "b", "mean", "std", "edges",
                                        "weights", "file", "column", "bins", "time_column", "sample_rate", NULL };
    rc_scope s;
    rc_open_scope(top, &s, "speed", true, keys);
    if (!s.map) return;
    bool have_min = rc_has(&s, "min"), have_max = rc_has(&s, "max");
    d->vmin = rc_number(&s, "min", false, 5, RC_POSITIVE, "lowest speed in m/s");
    d->vmax = rc_number(&s, "max", false, 35, RC_POSITIVE, "highest speed in m/s");
    const rc_node *dn = rc_string_node(&s, "distribution", true, "uniform, beta, histogram or log");
    if (!dn) return;
    const char *dist = dn->text;
    char path[512], b[300];
    d->kind = RC_SPEED_BETA;
    d->a = d->b = 1;
    if (!strcmp(dist, "uniform")) {
        /* a = b = 1 */
    } else if (!strcmp(dist, "beta")) {
        if (!read_beta(&s, dn, d)) return;
    } else if (!strcmp(dist, "histogram")) {
        read_histogram(&s, d, have_min, have_max);
        return;
    } else if (!strcmp(dist, "log")) {
        read_log(&s, mission_path, d, have_min, have_max, keep);
        return;
    } else {
        rc_err(s.L, dn, "speed.distribution: expected uniform, beta, histogram or log, found %s", rc_describe(dn, b, sizeof b));
        return;
    }
    if (!(d->vmax > d->vmin) && !s.L->errors) {
        const rc_node *n = rc_find(&s, "max", path, sizeof path);
        rc_err(s.L, n ? n : s.map, "speed.max: expected more than speed.min (%g m/s), found %g", d->vmin, d->vmax);
    }
}

/* The speed range within RC_MIN_SPEED_MPS and RC_MAX_SPEED_MPS (mission.h). */
static void check_speed_range(rc_scope *top, const rc_speed_density *d)
{
    if (top->L->errors) return;
    rc_scope s = { .L = top->L };
    snprintf(s.path, sizeof s.path, "speed");
    int i = rc_map_find(top->map, "speed");
    if (i < 0) return;
    s.map = top->map->vals[i];
    char path[512];
    if (!(d->vmin > RC_MIN_SPEED_MPS)) {
        const rc_node *n = rc_find(&s, "min", path, sizeof path);
        rc_err(s.L, n ? n : s.map, "%s: expected a lowest speed above %g m/s (a ride analysis is about steady "
            "running), found %g m/s%s", path, RC_MIN_SPEED_MPS, d->vmin, n ? "" : " (the log's lowest)");
    }
    if (d->vmax > RC_MAX_SPEED_MPS) {
        const rc_node *n = rc_find(&s, "max", path, sizeof path);
        rc_err(s.L, n ? n : s.map, "%s: expected a highest speed of at most %g m/s, found %g m/s%s", path,
            RC_MAX_SPEED_MPS, d->vmax, n ? "" : " (the log's highest)");
    }
}

static void read_weighting(rc_scope *s, const char *key, rc_weighting *w)
{
    char b[300];
    const rc_node *n = rc_string_node(s, key, false, "a weighting (Wk, Wd, Wc, We, Wh or none)");
    if (n && !rc_weighting_parse(n->text, w)) {
        char path[512];
        rc_join_path(path, sizeof path, s->path, key);
        rc_err(s->L, n, "%s: expected Wk, Wd, Wc, We, Wh or none, found %s", path, rc_describe(n, b, sizeof b));
    }
}

/* road: a class, or explicit S0, n0, n1, n2 of G(n) = S0 (n/n0)^-w. The unit
 * of S0 is fixed: m^3 = m^2/(cycle/m), the PSD per unit spatial frequency in
 * cycles/m (paper Table 2, ISO 8608). A PSD per rad/m, S(k), converts as
 * S0 = 2 pi S(k0) with n0 = k0 / (2 pi). k0 (rad/m) is no longer a key:
 * an old file that gives it also gave S0 per rad/m, so it is refused. */
static void read_road(rc_scope *top, rc_road *road)
{
    static const char *const road_keys[] = { "class", "S0", "n0", "n1", "n2", "k0", NULL };
    rc_scope s;
    if (!rc_open_scope(top, &s, "road", true, road_keys)) return;
    const rc_node *cn = rc_string_node(&s, "class", false, "a road class");
    bool explicit_ = rc_has(&s, "S0") || rc_has(&s, "n0") || rc_has(&s, "n1") || rc_has(&s, "n2");
    char b[300], path[512];
    const rc_node *k0 = rc_find(&s, "k0", path, sizeof path);
    if (k0) {
        rc_err(s.L, k0, "%s: expected n0 in cycle/m (n0 = k0 / 2 pi) with S0 in m^3 = m^2/(cycle/m) "
               "(2 pi times a PSD per rad/m), found k0", path);
    } else if (cn && explicit_) {
        rc_err(s.L, cn, "road: expected either class or S0, n0, n1, n2, found both");
    } else if (cn) {
        if (rc_road_from_class(cn->text, road) != RC_OK)
            rc_err(s.L, cn, "road.class: expected very_good, good, average, poor, very_poor or ISO 8608 A-H, found %s",
                rc_describe(cn, b, sizeof b));
    } else {
        snprintf(road->name, sizeof road->name, "explicit");
        road->S0 = rc_number(&s, "S0", true, 64e-6, RC_POSITIVE,
                             "road PSD at n0 in m^3 = m^2/(cycle/m) (2 pi times a value per rad/m)");
        road->n0 = rc_number(&s, "n0", false, RC_ROAD_OMEGA0, RC_POSITIVE,
                             "spatial frequency of S0 and of the slope change in cycle/m");
        road->n1 = rc_number(&s, "n1", true, 2, RC_POSITIVE, "exponent below n0");
        road->n2 = rc_number(&s, "n2", true, 1.5, RC_POSITIVE, "exponent above n0");
    }
}

void rc_speed_log_free(rc_speed_log *log)
{
    if (!log) return;
    free(log->t);
    free(log->v);
    log->t = log->v = NULL;
    log->n = 0;
}

static rc_status load_mission(const char *path, rc_mission *ms, rc_speed_log *keep, rc_diag_list *diags);

rc_status rc_config_load_mission(const char *path, rc_mission *ms, rc_diag_list *diags)
{
    return load_mission(path, ms, NULL, diags);
}

rc_status rc_config_load_mission_log(const char *path, rc_mission *ms, rc_speed_log *log, rc_diag_list *diags)
{
    *log = (rc_speed_log){ 0 };
    rc_status st = load_mission(path, ms, log, diags);
    if (st != RC_OK) rc_speed_log_free(log);
    return st;
}

static rc_status load_mission(const char *path, rc_mission *ms, rc_speed_log *keep, rc_diag_list *diags)
{
    *ms = rc_mission_defaults();
    rc_loader L = { .diags = diags };
    rc_node *root = rc_yaml_parse_file(&L, path);
    rc_status st = RC_OK;
    if (!root) {
        st = rc_parse_status(&L);
        goto done;
    }
    static const char *const top_keys[] = { "name", "speed", "road", "weighting", "factors", "frequency_max",
                                            "duration", "quadrature_panels", NULL };
    rc_scope top = { .L = &L, .map = root, .allowed = top_keys };
    rc_check_keys(&top);
    rc_read_name(&top, path, "a mission name", ms->name, sizeof ms->name);
    read_speed(&top, path, &ms->speed, keep);
    check_speed_range(&top, &ms->speed);

    read_road(&top, &ms->road);
    rc_scope s;
    static const char *const w_keys[] = { "x", "z", "hand", NULL };
    if (rc_open_scope(&top, &s, "weighting", false, w_keys)) {
        read_weighting(&s, "x", &ms->weight_x);
        read_weighting(&s, "z", &ms->weight_z);
        read_weighting(&s, "hand", &ms->weight_hand);
    }
    static const char *const f_keys[] = { "kx", "kz", NULL };
    if (rc_open_scope(&top, &s, "factors", false, f_keys)) {
        ms->kx = rc_number(&s, "kx", false, 1.4, RC_NONNEG, "x-axis multiplying factor");
        ms->kz = rc_number(&s, "kz", false, 1.0, RC_NONNEG, "z-axis multiplying factor");
    }
    ms->freq_max = rc_number(&top, "frequency_max", false, 20, RC_POSITIVE, "upper frequency of the ride range in Hz");
    if (ms->freq_max > RC_MAX_FREQ_HZ) {
        char p2[512];
        const rc_node *n = rc_find(&top, "frequency_max", p2, sizeof p2);
        rc_err(&L, n, "%s: expected at most %g Hz (beyond what a ride analysis can mean), found %s", p2,
            RC_MAX_FREQ_HZ, n->text);
    }
    ms->duration = rc_number(&top, "duration", false, 0, RC_POSITIVE, "journey duration in s");
    double qp = rc_number(&top, "quadrature_panels", false, 8, RC_POSITIVE, "Gauss-Legendre panels per speed piece");
    if (qp != floor(qp) || qp > 256) {
        char p2[512];
        const rc_node *n = rc_find(&top, "quadrature_panels", p2, sizeof p2);
        rc_err(&L, n, "%s: expected a whole number up to 256, found %g", p2, qp);
    }
    ms->quad_panels = (int)qp;
done:
    return rc_finish_loading(&L, root, path, st);
}

/* The node at key of mapping m, or NULL. */
static const rc_node *map_get(const rc_node *m, const char *key)
{
    int i = m && m->type == RC_N_MAP ? rc_map_find(m, key) : -1;
    return i < 0 ? NULL : m->vals[i];
}

int rc_config_mission_files(const char *path, char (*files)[RC_MISSION_FILE_LEN], int max)
{
    if (max < 1 || snprintf(files[0], RC_MISSION_FILE_LEN, "%s", path) >= RC_MISSION_FILE_LEN) return -1;
    rc_diag_list d = { 0 };
    rc_loader L = { .diags = &d };
    rc_node *root = rc_yaml_parse_file(&L, path);
    int n = root ? 1 : -1;
    const rc_node *sp = map_get(root, "speed"), *dist = map_get(sp, "distribution"), *fn = map_get(sp, "file");
    if (n > 0 && dist && dist->type == RC_N_SCALAR && !strcmp(dist->text, "log") && fn && fn->type == RC_N_SCALAR) {
        if (max < 2) n = -1;
        else {
            rc_relative_to(path, fn->text, files[1], RC_MISSION_FILE_LEN);
            n = 2;
        }
    }
    if (L.nomem) n = -2;
    rc_finish_loading(&L, root, path, RC_OK);
    rc_diag_list_clear(&d);
    return n;
}
