/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The rig test description: which measurement file, which of its channels
 * are which comfort output and wheel pad, the rig's wheelbase and speed.
 * The FRFs are converted to response per pad displacement in SI units. */
#include "ridecomfort/rig.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rig_read.h"
#include "schema.h"

typedef struct {
    char name[RC_RIG_NAME];
    int node, dir;            /* dir: 1 X, 2 Y, 3 Z */
    const rc_node *at;        /* YAML node of the mapping (for messages) */
} channel;

typedef struct {
    channel out[RC_FRF_MAX_OUT];
    int n_out;
    channel pad[2];
} channel_map;

void rc_rig_test_free(rc_rig_test *t)
{
    free(t->freq);
    free(t->H);
    free(t->coh);
    free(t->measured);
    free(t->ch_freq);
    free(t->ch_H);
    free(t->ch_coh);
    t->freq = NULL;
    t->H = NULL;
    t->coh = NULL;
    t->measured = NULL;
    t->ch_freq = NULL;
    t->ch_H = NULL;
    t->ch_coh = NULL;
}

static bool is_load(const char *name)
{
    return !strcmp(name, "front_tyre_load") || !strcmp(name, "rear_tyre_load");
}

/* An output name we know how to analyse: <point>_x, <point>_z or a tyre load. */
static bool valid_output(const char *name)
{
    size_t l = strlen(name);
    if (is_load(name)) return true;
    if (l < 3 || name[l - 2] != '_' || (name[l - 1] != 'x' && name[l - 1] != 'z')) return false;
    for (size_t i = 0; i + 2 < l; i++)
        if (!((name[i] >= 'a' && name[i] <= 'z') || (name[i] >= '0' && name[i] <= '9') || name[i] == '_')) return false;
    return true;
}

static int default_dir(const char *name)
{
    size_t l = strlen(name);
    return !is_load(name) && name[l - 1] == 'x' ? 1 : 3;
}

/* {node: N, direction: X|Y|Z} at s. */
static void read_dof(rc_scope *parent, const char *key, channel *c, int def_dir)
{
    static const char *const keys[] = { "node", "direction", NULL };
    rc_scope s;
    c->dir = def_dir;
    if (!rc_open_scope(parent, &s, key, true, keys)) return;
    c->at = s.map;
    double node = rc_number(&s, "node", true, 1, RC_NONNEG, "a node number");
    if (node != floor(node) || node > 2147483647.0) {
        char p[300];
        const rc_node *n = rc_find(&s, "node", p, sizeof p);
        rc_err(s.L, n, "%s: expected a whole node number, found %s", p, n ? n->text : "?");
    }
    c->node = (int)node;
    const rc_node *d = rc_string_node(&s, "direction", false, "X, Y or Z");
    if (d) {
        const char *t = d->text;
        if (*t == '+') t++;
        if (!strcmp(t, "X") || !strcmp(t, "x")) c->dir = 1;
        else if (!strcmp(t, "Y") || !strcmp(t, "y")) c->dir = 2;
        else if (!strcmp(t, "Z") || !strcmp(t, "z")) c->dir = 3;
        else {
            char p[300];
            rc_join_path(p, sizeof p, s.path, "direction");
            rc_err(s.L, d, "%s: expected X, Y or Z (the sign is taken from the file), found %s", p, d->text);
        }
    }
}

static void read_uff_map(rc_scope *top, channel_map *map)
{
    static const char *const pad_keys[] = { "front", "rear", NULL };
    rc_scope s;
    if (rc_open_scope(top, &s, "inputs", true, pad_keys)) {
        read_dof(&s, "front", &map->pad[0], 3);
        read_dof(&s, "rear", &map->pad[1], 3);
    }
    const rc_node *o = rc_find(top, "outputs", s.path, sizeof s.path);
    char b[300];
    if (!o || o->type != RC_N_MAP) {
        rc_err(top->L, o ? o : top->map, "outputs: expected a mapping of output names to {node, direction}, found %s",
               o ? rc_describe(o, b, sizeof b) : "none");
        return;
    }
    rc_scope os = { .L = top->L, .map = o, .allowed = NULL };
    snprintf(os.path, sizeof os.path, "outputs");
    for (int i = 0; i < o->n && map->n_out < RC_FRF_MAX_OUT; i++) {
        const char *name = o->keys[i]->text;
        if (!valid_output(name) || strlen(name) >= RC_RIG_NAME) {
            rc_err(top->L, o->keys[i], "outputs.%s: expected <point>_x, <point>_z, front_tyre_load or rear_tyre_load", name);
            continue;
        }
        channel *c = &map->out[map->n_out++];
        snprintf(c->name, sizeof c->name, "%s", name);
        read_dof(&os, name, c, default_dir(name));
        if (!c->at) c->at = o->keys[i];
    }
}

static void read_csv_map(rc_scope *top, channel_map *map)
{
    char names[RC_FRF_MAX_OUT][64];
    map->n_out = rc_string_list(top, "outputs", names, RC_FRF_MAX_OUT);
    char p[300];
    const rc_node *o = rc_find(top, "outputs", p, sizeof p);
    for (int i = 0; i < map->n_out; i++) {
        snprintf(map->out[i].name, sizeof map->out[i].name, "%s", names[i]);
        map->out[i].at = o && o->type == RC_N_SEQ && i < o->n ? o->vals[i] : o;
        if (!valid_output(names[i]))
            rc_err(top->L, map->out[i].at, "outputs[%d]: expected <point>_x, <point>_z, front_tyre_load or rear_tyre_load, found %s",
                   i, names[i]);
    }
}

/* The FRF record of output channel c and pad k (UFF by node and direction,
 * CSV by name); -2 when there are several FRFs, *dup then the second. */
static int find_record(const rc_fn_list *l, const channel_map *map, const channel *c, int k, bool csv, bool coherence,
                       int *dup)
{
    int found = -1;
    for (int i = 0; i < l->n; i++) {
        const rc_fn_record *r = &l->rec[i];
        if (r->coherence != coherence) continue;
        bool match;
        if (csv) match = r->pad == k && !strcmp(r->name, c->name);
        else {
            bool ref = r->ref_node == map->pad[k].node && abs(r->ref_dir) == map->pad[k].dir;
            /* a multiple coherence (or one without a reference) belongs to both pads */
            if (coherence && !ref)
                ref = r->ref_node != map->pad[1 - k].node || abs(r->ref_dir) != map->pad[1 - k].dir;
            match = r->resp_node == c->node && abs(r->resp_dir) == c->dir && ref;
        }
        if (match && (found < 0 || !coherence)) {
            if (found >= 0 && !coherence) { *dup = i; return -2; }
            found = i;
        }
    }
    return found;
}

/* H per pad displacement in SI from a record's quantities; false with an error otherwise. */
static bool convert(rc_loader *L, const rc_fn_record *r, const char *name, double complex *y)
{
    rc_node m = rc_file_mark(r->file, r->units_line ? r->units_line : r->line, 1);
    if (r->den.kind == RC_QTY_FORCE) {
        if (r->units_line) m.line++;  /* record 10 */
        rc_err(L, &m, "%s: expected a response per pad displacement, velocity or acceleration, found one per force (a "
               "response per pad force cannot be turned into one per pad displacement without the pad and tyre dynamics)", name);
        return false;
    }
    bool load = is_load(name);
    if (load != (r->num.kind == RC_QTY_FORCE)) {
        rc_err(L, &m, "%s: expected %s numerator, found %s", name, load ? "a force" : "a motion (acceleration, velocity or displacement)",
               r->num.kind == RC_QTY_FORCE ? "a force" : "a motion");
        return false;
    }
    int power = (load ? 0 : 2 - r->num.order) + r->den.order;
    double scale = r->num.scale / r->den.scale;
    for (int i = 0; i < r->n; i++) {
        double complex s = I * 2 * M_PI * r->x[i];
        double complex p = 1;
        for (int k = 0; k < power; k++) p *= s;
        y[i] = r->y[i] * scale * p;
    }
    return true;
}

static bool same_axis(const rc_fn_record *a, const rc_fn_record *b)
{
    if (a->n != b->n) return false;
    for (int i = 0; i < a->n; i++)
        if (fabs(a->x[i] - b->x[i]) > 1e-9 * fmax(1, fabs(b->x[i]))) return false;
    return true;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* The common axis: every channel's frequencies inside the band all of them cover, sorted, once each. */
static bool common_axis(rc_loader *L, const rc_fn_record *const *rec, int nch, const char *const *what, rc_rig_test *t)
{
    int wlo = 0, whi = 0, total = 0;
    for (int q = 0; q < nch; q++) {
        if (rec[q]->x[0] > rec[wlo]->x[0]) wlo = q;
        if (rec[q]->x[rec[q]->n - 1] < rec[whi]->x[rec[whi]->n - 1]) whi = q;
        total += rec[q]->n;
    }
    double lo = rec[wlo]->x[0], hi = rec[whi]->x[rec[whi]->n - 1];
    if (!(lo < hi)) {
        rc_node m = rc_file_mark(rec[wlo]->file, rec[wlo]->line, 1);
        rc_err(L, &m, "%s: expected frequencies overlapping those of every other FRF, found %g-%g Hz against %g-%g Hz (%s)",
               what[wlo], lo, rec[wlo]->x[rec[wlo]->n - 1], rec[whi]->x[0], hi, what[whi]);
        return false;
    }
    t->freq = malloc((size_t)total * sizeof *t->freq);
    if (!t->freq) return false;
    int n = 0;
    for (int q = 0; q < nch; q++)
        for (int i = 0; i < rec[q]->n; i++)
            if (rec[q]->x[i] >= lo && rec[q]->x[i] <= hi) t->freq[n++] = rec[q]->x[i];
    qsort(t->freq, (size_t)n, sizeof *t->freq, cmp_double);
    int k = 0;
    for (int i = 0; i < n; i++)
        if (k == 0 || t->freq[i] - t->freq[k - 1] > 1e-9 * fmax(1, t->freq[i])) t->freq[k++] = t->freq[i];
    t->n_f = k;
    return true;
}

/* Whether channel (o, k) was measured at f. */
static bool measured_at(const rc_rig_test *t, int q, double f)
{
    const double *x = t->ch_freq + t->ch_off[q];
    int lo = 0, hi = t->ch_off[q + 1] - t->ch_off[q] - 1;
    while (lo <= hi) {
        int mid = (lo + hi) / 2;
        if (fabs(x[mid] - f) <= 1e-9 * fmax(1, f)) return true;
        if (x[mid] < f) lo = mid + 1;
        else hi = mid - 1;
    }
    return false;
}

/* Each channel on its own axis (converted, signed), then every channel on the common axis. */
static void fill_channels(rc_loader *L, const rc_fn_list *l, const channel_map *map, const int *order, int (*rec)[2],
                          int (*crec)[2], bool csv, rc_rig_test *t)
{
    int n = t->n_out;
    t->ch_off[0] = 0;
    for (int q = 0; q < 2 * n; q++) t->ch_off[q + 1] = t->ch_off[q] + l->rec[rec[q / 2][q % 2]].n;
    size_t total = (size_t)t->ch_off[2 * n], cells = (size_t)t->n_f * n * 2;
    t->ch_freq = malloc(total * sizeof *t->ch_freq);
    t->ch_H = malloc(total * sizeof *t->ch_H);
    t->ch_coh = malloc(total * sizeof *t->ch_coh);
    t->H = malloc(cells * sizeof *t->H);
    t->coh = malloc(cells * sizeof *t->coh);
    t->measured = malloc(cells);
    if (!t->ch_freq || !t->ch_H || !t->ch_coh || !t->H || !t->coh || !t->measured) { rc_nomem(L); return; }
    for (int j = 0; j < n; j++) {
        const channel *c = &map->out[order[j]];
        snprintf(t->out_name[j], RC_RIG_NAME, "%s", c->name);
        for (int k = 0; k < 2; k++) {
            const rc_fn_record *r = &l->rec[rec[j][k]];
            int a = t->ch_off[j * 2 + k];
            memcpy(t->ch_freq + a, r->x, (size_t)r->n * sizeof *r->x);
            if (!convert(L, r, c->name, t->ch_H + a)) continue;
            double sign = csv ? 1 : (r->resp_dir < 0 ? -1 : 1) * (r->ref_dir < 0 ? -1 : 1);
            const rc_fn_record *cr = crec[j][k] >= 0 ? &l->rec[crec[j][k]] : NULL;
            t->has_coherence |= cr != NULL;
            for (int i = 0; i < r->n; i++) {
                t->ch_H[a + i] *= sign;
                t->ch_coh[a + i] = cr ? fmin(1, creal(cr->y[i])) : 1;
            }
        }
    }
    if (L->errors || L->nomem) return;
    bool everywhere = true;
    for (int i = 0; i < t->n_f; i++)
        for (int q = 0; q < 2 * n; q++) {
            size_t at = (size_t)i * n * 2 + q;
            rc_rig_interp(t, q / 2, q % 2, t->freq[i], &t->H[at], &t->coh[at]);
            t->measured[at] = measured_at(t, q, t->freq[i]);
            everywhere &= t->measured[at];
        }
    if (everywhere) { free(t->measured); t->measured = NULL; }
}

/* Fill t's arrays from the records, in map order (accelerations, then tyre loads). */
static void assemble(rc_loader *L, const rc_fn_list *l, const channel_map *map, bool csv, const rc_node *at,
                     rc_rig_test *t)
{
    int order[RC_FRF_MAX_OUT], n = 0, loads = 0;
    for (int pass = 0; pass < 2; pass++)
        for (int i = 0; i < map->n_out; i++)
            if (is_load(map->out[i].name) == (pass == 1)) { order[n++] = i; loads += pass; }
    bool sx = false, sz = false;
    for (int i = 0; i < map->n_out; i++) {
        sx |= !strcmp(map->out[i].name, "saddle_x");
        sz |= !strcmp(map->out[i].name, "saddle_z");
        for (int j = 0; j < i; j++)
            if (!strcmp(map->out[i].name, map->out[j].name))
                rc_err(L, map->out[i].at, "outputs: expected each output once, found %s twice", map->out[i].name);
    }
    if (!sx || !sz) rc_err(L, at, "outputs: expected saddle_x and saddle_z (the comfort indices need both), found %s missing",
                           !sx && !sz ? "both" : !sx ? "saddle_x" : "saddle_z");
    if (loads == 1) rc_err(L, at, "outputs: expected both front_tyre_load and rear_tyre_load or neither, found one");
    if (L->errors || L->nomem) return;
    int rec[RC_FRF_MAX_OUT][2], crec[RC_FRF_MAX_OUT][2];
    const rc_fn_record *chan[RC_FRF_MAX_OUT * 2] = { 0 };
    char names[RC_FRF_MAX_OUT * 2][RC_RIG_NAME + 8];
    const char *what[RC_FRF_MAX_OUT * 2];
    static const char *const pads[2] = { "front", "rear" };
    for (int j = 0; j < n; j++) {
        const channel *c = &map->out[order[j]];
        for (int k = 0; k < 2; k++) {
            int dup = 0;
            rec[j][k] = find_record(l, map, c, k, csv, false, &dup);
            crec[j][k] = find_record(l, map, c, k, csv, true, &dup);
            if (rec[j][k] == -2) {
                const rc_fn_record *r = &l->rec[dup];
                rc_node m = rc_file_mark(r->file, r->line, 1);
                rc_err(L, &m, "outputs.%s: expected one FRF to the %s pad in the data, found another here", c->name,
                       pads[k]);
            }
            else if (rec[j][k] < 0) {
                if (csv) rc_err(L, c->at, "outputs.%s: expected columns %s_%s_re and _im (or _mag and _phase_deg) in the CSV, found none",
                                c->name, c->name, pads[k]);
                else rc_err(L, c->at, "outputs.%s: expected an FRF with response node %d direction %c and reference node %d "
                            "direction %c (the %s pad) in the UFF file, found none", c->name, c->node, "XYZ"[c->dir - 1],
                            map->pad[k].node, "XYZ"[map->pad[k].dir - 1], pads[k]);
            } else {
                const rc_fn_record *r = &l->rec[rec[j][k]];
                chan[j * 2 + k] = r;
                snprintf(names[j * 2 + k], sizeof names[0], "%s %s", c->name, pads[k]);
                what[j * 2 + k] = names[j * 2 + k];
                /* a coherence goes with its own FRF's frequencies */
                if (crec[j][k] >= 0 && !same_axis(&l->rec[crec[j][k]], r)) {
                    const rc_fn_record *cr = &l->rec[crec[j][k]];
                    rc_node m = rc_file_mark(cr->file, cr->line, 1);
                    rc_err(L, &m, "coherence of %s: expected the frequencies of its FRF at line %d (%d points), found %d points "
                           "or other values", names[j * 2 + k], r->line, r->n, cr->n);
                }
            }
        }
    }
    if (L->errors || L->nomem) return;
    t->n_out = n;
    t->n_acc = n - loads;
    t->tyre_loads = loads > 0;
    if (common_axis(L, chan, 2 * n, what, t)) fill_channels(L, l, map, order, rec, crec, csv, t);
    else if (!L->errors) rc_nomem(L);
}

/* The test's name and numbers (wheelbase, speed, thresholds, static tyre
 * loads); returns coherence_type (0: the UFF default). */
static double read_test_numbers(rc_scope *top, const char *path, rc_rig_test *t)
{
    rc_read_name(top, path, "a test name", t->name, sizeof t->name);
    t->wheelbase = rc_number(top, "wheelbase", true, 1, RC_POSITIVE, "distance between the pad centres in m");
    char p[300];
    const rc_node *sp = rc_find(top, "speed", p, sizeof p);
    if (sp && sp->type == RC_N_SEQ)
        /* a rig rolled at several speeds: each speed is a test of its own */
        rc_err(top->L, sp, "speed: expected one pad speed in m/s, found a sequence (tests at several pad speeds: one "
               "description each, analysed one at a time; their FRFs are not combined)");
    else t->speed = rc_number(top, "speed", false, 0, RC_NONNEG, "surface speed of the pads in m/s (0: not rolling)");
    t->coherence_min = rc_number(top, "coherence_min", false, 0.8, RC_NONNEG, "coherence threshold");
    t->low_band_max = rc_number(top, "low_band_max", false, 1, RC_POSITIVE, "highest accepted first frequency in Hz");
    double sl[2] = { 0, 0 };
    double ct = rc_number(top, "coherence_type", false, 0, RC_POSITIVE, "a UFF function type");
    if (ct != floor(ct) || ct == 4 || ct == 5 || ct > 1000) {
        const rc_node *n = rc_find(top, "coherence_type", p, sizeof p);
        rc_err(top->L, n, "%s: expected a whole UFF function type other than 4 and 5 (FRFs), found %s", p, n ? n->text : "?");
    }
    if (rc_has(top, "static_tyre_load") && rc_number_list(top, "static_tyre_load", sl, 2, RC_POSITIVE, "load in N") != 2) {
        const rc_node *n = rc_find(top, "static_tyre_load", p, sizeof p);
        rc_err(top->L, n, "static_tyre_load: expected [front, rear] in N");
    }
    t->static_load[0] = sl[0];
    t->static_load[1] = sl[1];
    return ct;
}

/* The nodes of `data`: one path or a sequence of 1 to RC_RIG_MAX_FILES paths;
 * returns how many (0 after an error). */
static int data_nodes(rc_scope *top, const rc_node **items)
{
    char p[300], b[300];
    const rc_node *d = rc_find(top, "data", p, sizeof p);
    if (!d) {
        rc_err(top->L, top->map, "data: expected the path of a UFF 58 or CSV file, found nothing (missing key)");
        return 0;
    }
    if (d->type == RC_N_SCALAR) {
        items[0] = d;
        return 1;
    }
    if (d->type != RC_N_SEQ || d->n < 1 || d->n > RC_RIG_MAX_FILES) {
        rc_err(top->L, d, "data: expected the path of a UFF 58 or CSV file, or a sequence of 1 to %d of them, found %s",
               RC_RIG_MAX_FILES, rc_describe(d, b, sizeof b));
        return 0;
    }
    for (int i = 0; i < d->n; i++) {
        items[i] = d->vals[i];
        if (d->vals[i]->type != RC_N_SCALAR) {
            rc_err(top->L, d->vals[i], "data[%d]: expected the path of a UFF 58 or CSV file, found %s", i,
                   rc_describe(d->vals[i], b, sizeof b));
            return 0;
        }
    }
    return d->n;
}

/* The format of the data files: `format`, else each file's extension; one
 * format for all of them. False after an error. */
static bool data_format(rc_loader *L, const char *path, const rc_node *const *items, int n, const rc_node *fn,
                        bool *csv)
{
    for (int i = 0; i < n; i++) {
        char f[4096];
        rc_relative_to(path, items[i]->text, f, sizeof f);
        size_t l = strlen(f);
        bool c = l > 4 && !strcmp(f + l - 4, ".csv");
        if (i == 0) *csv = c;
        else if (!fn && c != *csv) {
            rc_err(L, items[i], "data[%d]: expected a %s file as data[0] (one format per test), found %s", i,
                   *csv ? "CSV" : "UFF 58", items[i]->text);
            return false;
        }
    }
    if (fn) {
        if (!strcmp(fn->text, "csv")) *csv = true;
        else if (!strcmp(fn->text, "uff58")) *csv = false;
        else {
            rc_err(L, fn, "format: expected uff58 or csv, found %s", fn->text);
            return false;
        }
    }
    return true;
}

/* Every data file's records into recs, in the order of `data`. */
static void read_data(rc_loader *L, const char *path, const rc_node *const *items, int n, bool csv, bool mag_phase,
                      int coh_type, rc_rig_test *t, rc_fn_list *recs)
{
    for (int i = 0; i < n; i++) {
        char f[4096];
        rc_relative_to(path, items[i]->text, f, sizeof f);
        if (i == 0) snprintf(t->data_file, sizeof t->data_file, "%s", f);
        if (csv) rc_frf_csv_read(L, f, recs);
        else rc_uff58_read(L, f, mag_phase, coh_type, recs);
    }
    t->n_data_files = n;
}

rc_status rc_config_load_rig(const char *path, rc_rig_test *t, rc_diag_list *diags)
{
    memset(t, 0, sizeof *t);
    t->coherence_min = 0.8;
    t->low_band_max = 1;
    rc_loader L = { .diags = diags };
    rc_node *root = rc_yaml_parse_file(&L, path);
    rc_status st = RC_OK;
    rc_fn_list recs = { 0 };
    if (!root) {
        st = rc_parse_status(&L);
        goto done;
    }
    static const char *const top_keys[] = { "name", "data", "format", "ordinate", "wheelbase", "speed", "coherence_min",
                                            "low_band_max", "static_tyre_load", "coherence_type", "inputs", "outputs", NULL };
    rc_scope top = { .L = &L, .map = root, .allowed = top_keys };
    rc_check_keys(&top);
    double ct = read_test_numbers(&top, path, t);
    char p[300];
    const rc_node *items[RC_RIG_MAX_FILES];
    int n_data = data_nodes(&top, items);
    const rc_node *dn = n_data ? items[0] : NULL;
    const rc_node *fn = rc_string_node(&top, "format", false, "uff58 or csv");
    const rc_node *on = rc_string_node(&top, "ordinate", false, "real_imaginary or magnitude_phase");
    bool mag_phase = false;
    if (on) {
        if (!strcmp(on->text, "magnitude_phase")) mag_phase = true;
        else if (strcmp(on->text, "real_imaginary")) rc_err(&L, on, "ordinate: expected real_imaginary or magnitude_phase, found %s", on->text);
    }
    bool csv = false;
    if (!dn || !data_format(&L, path, items, n_data, fn, &csv)) goto done;
    if (csv && on) rc_err(&L, on, "ordinate: expected no ordinate for a CSV file (its column names give the form)");
    t->format = csv ? RC_RIG_CSV : RC_RIG_UFF58;
    channel_map map;
    memset(&map, 0, sizeof map);
    if (csv) read_csv_map(&top, &map);
    else read_uff_map(&top, &map);
    if (L.errors || L.nomem) goto done;
    int before = L.errors;
    read_data(&L, path, items, n_data, csv, mag_phase, (int)ct, t, &recs);
    if (L.errors > before) goto done;
    if (csv && map.n_out == 0) {
        /* every FRF of the files, in file order */
        for (int i = 0; i < recs.n && map.n_out < RC_FRF_MAX_OUT; i++) {
            bool seen = false;
            for (int j = 0; j < map.n_out; j++) seen |= !strcmp(map.out[j].name, recs.rec[i].name);
            if (!seen && !recs.rec[i].coherence) {
                snprintf(map.out[map.n_out].name, RC_RIG_NAME, "%s", recs.rec[i].name);
                map.out[map.n_out++].at = dn;
            }
        }
    }
    assemble(&L, &recs, &map, csv, rc_has(&top, "outputs") ? rc_find(&top, "outputs", p, sizeof p) : root, t);
    if (!L.errors && t->freq && !(t->freq[0] <= t->low_band_max)) {
        const rc_node *n = rc_has(&top, "low_band_max") ? rc_find(&top, "low_band_max", p, sizeof p) : dn;
        rc_err(&L, n, "%s: expected measurements from at most %g Hz (low_band_max), found the first at %g Hz", t->data_file,
               t->low_band_max, t->freq[0]);
    }
done:
    rc_fn_list_free(&recs);
    st = rc_finish_loading(&L, root, path, st);
    if (st != RC_OK) rc_rig_test_free(t);
    return st;
}
