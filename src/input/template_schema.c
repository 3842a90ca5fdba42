/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The report template schema: title, paper, missions and sections. */
#include "ridecomfort/config.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ridecomfort/study.h"
#include "schema.h"

const char *rc_figure_kind_name(rc_figure_kind k)
{
    static const char *const names[RC_FIG_COUNT] = {
        "frf", "nyquist", "correlated_frf", "road_psd", "acceleration_psd", "mission_psd",
        "speed_density", "mission_comparison", "weighted_psd", "sensitivity", "sweep",
    };
    return (k >= 0 && k < RC_FIG_COUNT) ? names[k] : "?";
}
/* paper: A4 or letter; date: YYYY-MM-DD. */
static void read_paper_and_date(rc_scope *top, rc_template *t)
{
    char b[300];
    const rc_node *pn = rc_string_node(top, "paper", false, "A4 or letter");
    if (pn) {
        if (!strcmp(pn->text, "letter")) t->letter = true;
        else if (strcmp(pn->text, "A4")) rc_err(top->L, pn, "paper: expected A4 or letter, found %s", rc_describe(pn, b, sizeof b));
    }
    const rc_node *dn = rc_string_node(top, "date", false, "a date YYYY-MM-DD");
    if (dn) {
        int y, mo, d;
        char extra;
        if (sscanf(dn->text, "%4d-%2d-%2d%c", &y, &mo, &d, &extra) != 3 || mo < 1 || mo > 12 || d < 1 || d > 31)
            rc_err(top->L, dn, "date: expected a date YYYY-MM-DD, found %s", rc_describe(dn, b, sizeof b));
        else snprintf(t->date, sizeof t->date, "%04d-%02d-%02d", y, mo, d);
    }
}

/* A section's type and, for a figure, its kind; false when the type is
 * missing or unknown (the error is recorded). */
static bool read_section_kind(rc_scope *s, rc_section *sc)
{
    static const char *const types[] = { "title", "contents", "vehicle", "modes", "figure", "indices",
                                         "adhesion", "method", "text", "animations", "time_domain", NULL };
    char b[300];
    const rc_node *tn = rc_string_node(s, "type", true, "a section type");
    if (!tn) return false;
    int ty = -1;
    for (int k = 0; types[k]; k++)
        if (!strcmp(types[k], tn->text)) ty = k;
    if (ty < 0) {
        rc_err(s->L, tn, "%s.type: expected title, contents, vehicle, modes, figure, indices, adhesion, method, "
            "text, animations or time_domain, found %s", s->path, rc_describe(tn, b, sizeof b));
        return false;
    }
    sc->type = (rc_section_type)ty;
    if (sc->type == RC_SEC_FIGURE) {
        const rc_node *fn = rc_string_node(s, "figure", true, "a figure kind");
        int fk = -1;
        for (int k = 0; fn && k < RC_FIG_COUNT; k++)
            if (!strcmp(rc_figure_kind_name((rc_figure_kind)k), fn->text)) fk = k;
        if (fn && fk < 0) {
            char list[400] = "";
            for (int k = 0; k < RC_FIG_COUNT; k++) {
                if (k) strcat(list, ", ");
                strcat(list, rc_figure_kind_name((rc_figure_kind)k));
            }
            rc_err(s->L, fn, "%s.figure: expected one of %s, found %s", s->path, list, rc_describe(fn, b, sizeof b));
        }
        sc->figure = fk < 0 ? RC_FIG_FRF : (rc_figure_kind)fk;
    }
    return true;
}

/* A speed (item of a list at key when item >= 0) within the plausible range of
 * a ride analysis (mission.h), else an error at its node. */
static void check_speed(rc_scope *s, const char *key, int item, double v)
{
    if (v > RC_MIN_SPEED_MPS && v <= RC_MAX_SPEED_MPS) return;
    char p[512];
    const rc_node *n = rc_find(s, key, p, sizeof p);
    if (n && item >= 0 && n->type == RC_N_SEQ && item < n->n) {
        n = n->vals[item];
        snprintf(p + strlen(p), sizeof p - strlen(p), "[%d]", item);
    }
    rc_err(s->L, n ? n : s->map, "%s: expected a speed above %g m/s and at most %g m/s (a ride analysis is about "
           "steady running), found %g m/s", p, RC_MIN_SPEED_MPS, RC_MAX_SPEED_MPS, v);
}

/* A frequency at key (item as above) at most RC_MAX_FREQ_HZ. */
static void check_frequency(rc_scope *s, const char *key, int item, double f)
{
    if (f <= RC_MAX_FREQ_HZ) return;
    char p[512];
    const rc_node *n = rc_find(s, key, p, sizeof p);
    if (n && item >= 0 && n->type == RC_N_SEQ && item < n->n) {
        n = n->vals[item];
        snprintf(p + strlen(p), sizeof p - strlen(p), "[%d]", item);
    }
    rc_err(s->L, n ? n : s->map, "%s: expected at most %g Hz (beyond what a ride analysis can mean), found %g Hz", p,
           RC_MAX_FREQ_HZ, f);
}

/* Texts, speeds, missions, frequency range, Nyquist settings, map grid, new_page. */
static void read_section_settings(rc_scope *s, rc_section *sc, double frf_speed)
{
    char p[512];
    rc_text_field(s, "title", sc->title, sizeof sc->title);
    rc_text_field(s, "text", sc->text, sizeof sc->text);
    rc_text_field(s, "caption", sc->caption, sizeof sc->caption);
    sc->n_speeds = rc_number_list(s, "speeds", sc->speeds, RC_TPL_MAX_LIST, RC_POSITIVE, "speed in m/s");
    for (int i = 0; i < sc->n_speeds; i++) check_speed(s, "speeds", i, sc->speeds[i]);
    sc->n_missions = rc_string_list(s, "missions", sc->missions, RC_TPL_MAX_LIST);
    double fr[2] = { 0, 20 };
    int nfr = rc_number_list(s, "frequency", fr, 2, RC_NONNEG, "frequency in Hz");
    if (nfr == 1 || (nfr == 2 && !(fr[1] > fr[0]))) {
        const rc_node *n = rc_find(s, "frequency", p, sizeof p);
        rc_err(s->L, n, "%s: expected [low, high] in Hz with low < high, found %s", p, nfr == 1 ? "one value" : "a reversed range");
    }
    if (nfr == 2) check_frequency(s, "frequency", 1, fr[1]);
    sc->freq_lo = fr[0];
    sc->freq_hi = fr[1];
    sc->nyquist_freq = rc_number(s, "nyquist_frequency", false, 13.2, RC_POSITIVE, "marked frequency in Hz");
    check_frequency(s, "nyquist_frequency", -1, sc->nyquist_freq);
    sc->speed = rc_number(s, "speed", false, frf_speed, RC_POSITIVE, "speed in m/s");
    if (rc_has(s, "speed")) check_speed(s, "speed", -1, sc->speed);
    double g = rc_number(s, "grid", false, 11, RC_POSITIVE, "map points per axis");
    if (g != floor(g) || g < 3 || g > 41) {
        const rc_node *n = rc_find(s, "grid", p, sizeof p);
        rc_err(s->L, n ? n : s->map, "%s.grid: expected a whole number from 3 to 41, found %g", s->path, g);
    }
    sc->grid = (int)g;
    sc->new_page = rc_bool_field(s, "new_page", false);
}

/* One item of `set:`: the parameter as `sweep --set` takes it; its design count (0: invalid). */
static long read_set_item(rc_scope *s, const rc_node *e, const char *path, rc_section *sc)
{
    char b[300], why[400], key[RC_MAX_PATH_LEN];
    if (e->type != RC_N_SCALAR || strlen(e->text) >= RC_TPL_SET_LEN) {
        rc_err(s->L, e, "%s: expected PATH=LO:HI:N or PATH=v1,v2,... (as sweep --set), found %s", path,
               e->type == RC_N_SCALAR ? "a longer text" : rc_describe(e, b, sizeof b));
        return 0;
    }
    double *values = NULL;
    int n = 0;
    rc_status st = rc_study_axis_parse(e->text, key, sizeof key, &values, &n, why, sizeof why);
    free(values);
    if (st == RC_ERR_NOMEM) { rc_nomem(s->L); return 0; }
    if (st != RC_OK) { rc_err(s->L, e, "%s: %s", path, why); return 0; }
    int j = sc->n_set++;
    snprintf(sc->set[j], sizeof sc->set[j], "%s", e->text);
    sc->set_line[j] = e->line;
    sc->set_col[j] = e->col;
    return n;
}

/* set: the swept parameters of a sweep figure (required there, nowhere else). */
static void read_set(rc_scope *s, rc_section *sc)
{
    char p[512], b[300];
    const rc_node *v = rc_find(s, "set", p, sizeof p);
    bool sweep = sc->type == RC_SEC_FIGURE && sc->figure == RC_FIG_SWEEP;
    if (!v) {
        if (sweep) rc_err(s->L, s->map, "%s: expected the swept parameters (a sequence of PATH=LO:HI:N), found nothing "
                          "(missing key)", p);
        return;
    }
    if (!sweep) { rc_err(s->L, v, "%s: expected only in a section with figure: sweep, found it here", p); return; }
    if (v->type != RC_N_SEQ || v->n < 1 || v->n > RC_TPL_MAX_SET) {
        rc_err(s->L, v, "%s: expected a sequence of 1 to %d PATH=LO:HI:N or PATH=v1,v2,..., found %s", p, RC_TPL_MAX_SET,
               v->type == RC_N_SEQ ? "another length" : rc_describe(v, b, sizeof b));
        return;
    }
    double designs = 1;
    for (int i = 0; i < v->n; i++) {
        char ip[540];
        snprintf(ip, sizeof ip, "%s[%d]", p, i);
        designs *= (double)read_set_item(s, v->vals[i], ip, sc);
    }
    if (designs > RC_TPL_MAX_SWEEP)
        rc_err(s->L, v, "%s: expected a sweep of at most %d designs in a report (ridecomfort sweep for more), found %.0f",
               p, RC_TPL_MAX_SWEEP, designs);
}

static void read_sections(rc_scope *top, const rc_node *root, rc_template *t)
{
    static const char *const sec_keys[] = { "type", "figure", "title", "text", "caption", "speeds", "missions",
                                            "frequency", "nyquist_frequency", "speed", "grid", "set", "new_page", NULL };
    char b[300], p[512];
    rc_loader *L = top->L;
    const rc_node *secs = rc_find(top, "sections", p, sizeof p);
    if (!secs) {
        rc_err(L, root, "sections: expected a sequence of sections, found nothing (missing key)");
        return;
    }
    if (secs->type != RC_N_SEQ || secs->n < 1 || secs->n > RC_TPL_MAX_SECTIONS) {
        rc_err(L, secs, "sections: expected a sequence of 1 to %d sections, found %s", RC_TPL_MAX_SECTIONS,
            secs->type == RC_N_SEQ ? "another length" : rc_describe(secs, b, sizeof b));
        return;
    }
    for (int i = 0; i < secs->n; i++) {
        rc_section *sc = &t->sections[t->n_sections];
        rc_scope s = { .L = L, .map = secs->vals[i], .allowed = sec_keys };
        snprintf(s.path, sizeof s.path, "sections[%d]", i);
        if (secs->vals[i]->type != RC_N_MAP) {
            rc_err(L, secs->vals[i], "%s: expected a mapping, found %s", s.path, rc_describe(secs->vals[i], b, sizeof b));
            continue;
        }
        rc_check_keys(&s);
        if (!read_section_kind(&s, sc)) continue;
        read_section_settings(&s, sc, t->frf_speed);
        read_set(&s, sc);
        t->n_sections++;
    }
}

rc_status rc_config_load_template(const char *path, rc_template *t, rc_diag_list *diags)
{
    memset(t, 0, sizeof *t);
    snprintf(t->file, sizeof t->file, "%s", path);
    t->frf_speed = 20;
    rc_loader L = { .diags = diags };
    rc_node *root = rc_yaml_parse_file(&L, path);
    if (!root) return rc_finish_loading(&L, root, path, rc_parse_status(&L));
    static const char *const top_keys[] = { "title", "paper", "date", "missions", "frf_speed", "sections", NULL };
    rc_scope top = { .L = &L, .map = root, .allowed = top_keys };
    rc_check_keys(&top);
    snprintf(t->title, sizeof t->title, "Ride comfort report");
    rc_text_field(&top, "title", t->title, sizeof t->title);
    read_paper_and_date(&top, t);
    t->frf_speed = rc_number(&top, "frf_speed", false, 20, RC_POSITIVE, "linearisation speed of the FRF figures in m/s");
    if (rc_has(&top, "frf_speed")) check_speed(&top, "frf_speed", -1, t->frf_speed);
    char names[RC_TPL_MAX_LIST][64];
    t->n_missions = rc_string_list(&top, "missions", names, RC_TPL_MAX_LIST);
    for (int i = 0; i < t->n_missions; i++) rc_relative_to(path, names[i], t->missions[i], sizeof t->missions[i]);
    read_sections(&top, root, t);
    return rc_finish_loading(&L, root, path, RC_OK);
}

