/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The comparison's machine-readable files: comparison.json (schema in
 * README.md), comparison.csv (one row per variant and mission), summary.md
 * (a Markdown table for a CI job summary) and junit.xml (one test case per
 * variant and threshold; its failure lists each mission where it fails). */
#include "comparison.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "json.h"
#include "output.h"
#include "rc_version.h"

#define SCHEMA_VERSION 1

void rc_comparison_stem(const char *file, char *out, size_t n)
{
    const char *b = strrchr(file, '/');
    b = b ? b + 1 : file;
    size_t l = strlen(b);
    if (l > 5 && !strcmp(b + l - 5, ".yaml")) l -= 5;
    else if (l > 4 && !strcmp(b + l - 4, ".yml")) l -= 4;
    snprintf(out, n, "%.*s", (int)l, b);
}

int rc_comparison_failures(const rc_comparison *c)
{
    int n = 0;
    for (int v = 0; v < c->n_variants; v++) n += c->variants[v].n_failed;
    return n;
}

int rc_comparison_names(const rc_comparison *c, bool per_mission, char (*names)[RC_RESULT_NAME], int max)
{
    char all[RC_MAX_RESULTS][RC_RESULT_NAME];
    int na = rc_result_names(&c->base->set, all, RC_MAX_RESULTS), n = 0;
    for (int i = 0; i < na && n < max; i++)
        if ((rc_result_scope(all[i]) == 1) == per_mission) snprintf(names[n++], RC_RESULT_NAME, "%s", all[i]);
    return n;
}

/* Base, variant, change and % change of a result (false where a value is missing or not defined). */
typedef struct {
    bool has_base, has_value, has_pct;
    double base, value, delta, pct;
} change;

static change change_of(const rc_comparison *c, const rc_cmp_design *v, const char *name, int k)
{
    change ch = { 0 };
    ch.has_base = rc_result_value(&c->base->set, name, k, &ch.base);
    ch.has_value = rc_result_value(&v->set, name, k, &ch.value);
    if (ch.has_base && ch.has_value) {
        ch.delta = ch.value - ch.base;
        ch.has_pct = ch.base != 0;
        if (ch.has_pct) ch.pct = 100 * ch.delta / fabs(ch.base);
    }
    return ch;
}

static const char *mission_name(const rc_cmp_design *d, int k)
{
    return k >= 0 ? d->set.r->missions[k].mission.name : NULL;
}

/* ---- comparison.json ---- */

static void json_opt(rc_json *j, const char *key, bool has, double x)
{
    rc_json_key(j, key);
    if (has) rc_json_number(j, x);
    else rc_json_number(j, NAN); /* null */
}

static void json_change(rc_json *j, const char *name, change ch)
{
    rc_json_key(j, name);
    rc_json_begin_object(j);
    rc_json_key(j, "unit"); rc_json_string(j, rc_result_unit(name));
    json_opt(j, "base", ch.has_base, ch.base);
    json_opt(j, "variant", ch.has_value, ch.value);
    json_opt(j, "delta", ch.has_base && ch.has_value, ch.delta);
    json_opt(j, "delta_percent", ch.has_pct, ch.pct);
    rc_json_end_object(j);
}

static void json_text_or_null(rc_json *j, const char *key, const char *s)
{
    rc_json_key(j, key);
    if (s) rc_json_string(j, s);
    else rc_json_number(j, NAN);
}

static void json_checks(rc_json *j, const rc_comparison *c, const rc_cmp_design *v)
{
    rc_json_key(j, "checks");
    rc_json_begin_array(j, false);
    for (int i = 0; i < v->n_checks; i++) {
        const rc_check *k = &v->checks[i];
        const rc_threshold *th = &c->thresholds->item[k->threshold];
        rc_json_begin_object(j);
        rc_json_key(j, "result"); rc_json_string(j, th->result);
        json_text_or_null(j, "mission", mission_name(v, k->mission));
        rc_json_key(j, "limit_kind"); rc_json_string(j, rc_limit_kind_name(th->kind));
        rc_json_key(j, "limit"); rc_json_number(j, th->limit);
        rc_json_key(j, "base"); rc_json_number(j, k->base);
        rc_json_key(j, "variant"); rc_json_number(j, k->value);
        rc_json_key(j, "measured"); rc_json_number(j, k->measured);
        rc_json_key(j, "pass"); rc_json_bool(j, k->pass);
        rc_json_end_object(j);
    }
    rc_json_end_array(j);
}

static void json_variant(rc_json *j, const rc_comparison *c, const rc_cmp_design *v)
{
    char names[RC_MAX_RESULTS][RC_RESULT_NAME];
    rc_json_begin_object(j);
    rc_json_key(j, "file"); rc_json_string(j, v->file);
    rc_json_key(j, "vehicle"); rc_json_string(j, v->vehicle->name);
    rc_json_key(j, "differences");
    rc_json_begin_array(j, false);
    for (size_t i = 0; i < v->n_diff && i < RC_CMP_MAX_DIFF; i++) {
        rc_json_begin_object(j);
        rc_json_key(j, "path"); rc_json_string(j, v->diff[i].path);
        json_text_or_null(j, "base", v->diff[i].base);
        json_text_or_null(j, "variant", v->diff[i].variant);
        rc_json_end_object(j);
    }
    rc_json_end_array(j);
    rc_json_key(j, "vehicle_results");
    rc_json_begin_object(j);
    int nv = rc_comparison_names(c, false, names, RC_MAX_RESULTS);
    for (int i = 0; i < nv; i++) json_change(j, names[i], change_of(c, v, names[i], -1));
    rc_json_end_object(j);
    rc_json_key(j, "missions");
    rc_json_begin_array(j, false);
    int nm = rc_comparison_names(c, true, names, RC_MAX_RESULTS);
    for (int k = 0; k < c->base->set.r->n_missions; k++) {
        rc_json_begin_object(j);
        rc_json_key(j, "name"); rc_json_string(j, mission_name(c->base, k));
        rc_json_key(j, "results");
        rc_json_begin_object(j);
        for (int i = 0; i < nm; i++) json_change(j, names[i], change_of(c, v, names[i], k));
        rc_json_end_object(j);
        rc_json_end_object(j);
    }
    rc_json_end_array(j);
    if (c->thresholds) json_checks(j, c, v);
    rc_json_key(j, "failed"); rc_json_number(j, v->n_failed);
    rc_json_key(j, "pass"); rc_json_bool(j, v->n_failed == 0);
    rc_json_end_object(j);
}

static void write_json(FILE *f, const rc_comparison *c)
{
    rc_json j;
    rc_json_init(&j, f);
    rc_json_begin_object(&j);
    rc_json_key(&j, "tool"); rc_json_string(&j, "ridecomfort " RC_VERSION);
    rc_json_key(&j, "schema_version"); rc_json_number(&j, SCHEMA_VERSION);
    rc_json_key(&j, "base");
    rc_json_begin_object(&j);
    rc_json_key(&j, "file"); rc_json_string(&j, c->base->file);
    rc_json_key(&j, "vehicle"); rc_json_string(&j, c->base->vehicle->name);
    rc_json_end_object(&j);
    rc_json_key(&j, "missions");
    rc_json_begin_array(&j, true);
    for (int k = 0; k < c->base->set.r->n_missions; k++) rc_json_string(&j, mission_name(c->base, k));
    rc_json_end_array(&j);
    json_text_or_null(&j, "thresholds", c->thresholds ? c->thresholds->file : NULL);
    rc_json_key(&j, "failed"); rc_json_number(&j, rc_comparison_failures(c));
    rc_json_key(&j, "pass"); rc_json_bool(&j, rc_comparison_failures(c) == 0);
    rc_json_key(&j, "variants");
    rc_json_begin_array(&j, false);
    for (int v = 0; v < c->n_variants; v++) json_variant(&j, c, &c->variants[v]);
    rc_json_end_array(&j);
    rc_json_end_object(&j);
    rc_json_finish(&j);
}

/* ---- comparison.csv ---- */

/* A CSV field, quoted when it holds a comma, quote or newline. */
static void csv_text(FILE *f, const char *s)
{
    if (!strpbrk(s, ",\"\n")) { fputs(s, f); return; }
    fputc('"', f);
    for (const char *p = s; *p; p++) {
        if (*p == '"') fputc('"', f);
        fputc(*p, f);
    }
    fputc('"', f);
}

static void csv_number(FILE *f, bool has, double x)
{
    fputc(',', f);
    if (has && isfinite(x)) fprintf(f, "%.10g", x == 0 ? 0 : x);
}

static void csv_header(FILE *f, char (*names)[RC_RESULT_NAME], int n)
{
    fputs("variant_file,variant,mission", f);
    for (int i = 0; i < n; i++) {
        const char *u = rc_result_unit(names[i]);
        fprintf(f, ",%s base [%s],%s variant [%s],%s delta [%s],%s delta [%%]", names[i], u, names[i], u, names[i], u,
                names[i]);
    }
    fputs(",checks,checks_failed,pass\n", f);
}

static void write_csv(FILE *f, const rc_comparison *c)
{
    char names[RC_MAX_RESULTS][RC_RESULT_NAME];
    int nm = rc_comparison_names(c, true, names, RC_MAX_RESULTS);
    int n = nm + rc_comparison_names(c, false, names + nm, RC_MAX_RESULTS - nm);
    csv_header(f, names, n);
    for (int vi = 0; vi < c->n_variants; vi++) {
        const rc_cmp_design *v = &c->variants[vi];
        for (int k = 0; k < c->base->set.r->n_missions; k++) {
            csv_text(f, v->file);
            fputc(',', f);
            csv_text(f, v->vehicle->name);
            fputc(',', f);
            csv_text(f, mission_name(c->base, k));
            for (int i = 0; i < n; i++) {
                change ch = change_of(c, v, names[i], i < nm ? k : -1);
                csv_number(f, ch.has_base, ch.base);
                csv_number(f, ch.has_value, ch.value);
                csv_number(f, ch.has_base && ch.has_value, ch.delta);
                csv_number(f, ch.has_pct, ch.pct);
            }
            /* the checks of this mission and of the vehicle results */
            int nc = 0, nf = 0;
            for (int i = 0; i < v->n_checks; i++)
                if (v->checks[i].mission == k || v->checks[i].mission < 0) {
                    nc++;
                    nf += !v->checks[i].pass;
                }
            fprintf(f, ",%d,%d,%s\n", nc, nf, nf ? "false" : "true");
        }
    }
}

/* ---- summary.md ---- */

static void md_change(FILE *f, change ch, const char *fmt)
{
    fputs(" | ", f);
    if (!ch.has_base || !ch.has_value) { fputs("\u2014", f); return; }
    fprintf(f, fmt, ch.base);
    fputs(" \u2192 ", f);
    fprintf(f, fmt, ch.value);
    if (ch.has_pct) fprintf(f, " (%+.2f %%)", ch.pct);
}

/* "I0 on urban: max_increase_percent 2, measured +3.1" */
static void describe_check(const rc_comparison *c, const rc_cmp_design *v, const rc_check *k, char *out, size_t n)
{
    const rc_threshold *th = &c->thresholds->item[k->threshold];
    const char *mn = mission_name(v, k->mission);
    snprintf(out, n, "%s%s%s: %s %.6g, measured %.6g (base %.6g, variant %.6g)", th->result, mn ? " on " : "",
             mn ? mn : "", rc_limit_kind_name(th->kind), th->limit, k->measured, k->base, k->value);
}

static void write_md(FILE *f, const rc_comparison *c)
{
    int failed = rc_comparison_failures(c);
    fprintf(f, "## ridecomfort compare: %s\n\n", !c->thresholds ? "no thresholds" : failed ? "FAIL" : "pass");
    fprintf(f, "Base `%s` (%s)", c->base->file, c->base->vehicle->name);
    if (c->thresholds) fprintf(f, ", thresholds `%s`: %d failed", c->thresholds->file, failed);
    fputs(".\n\n| Variant | Mission | I0 | Q0 | I [m/s\u00b2] | adhesion front | adhesion rear | checks |\n"
          "|---|---|---|---|---|---|---|---|\n", f);
    for (int vi = 0; vi < c->n_variants; vi++) {
        const rc_cmp_design *v = &c->variants[vi];
        for (int k = 0; k < c->base->set.r->n_missions; k++) {
            fprintf(f, "| `%s` | %s", v->file, mission_name(c->base, k));
            md_change(f, change_of(c, v, "I0", k), "%.1f");
            md_change(f, change_of(c, v, "Q0", k), "%.1f");
            md_change(f, change_of(c, v, "I", k), "%.4g");
            md_change(f, change_of(c, v, "adhesion_index.front", k), "%.4f");
            md_change(f, change_of(c, v, "adhesion_index.rear", k), "%.4f");
            int nc = 0, nf = 0;
            for (int i = 0; i < v->n_checks; i++)
                if (v->checks[i].mission == k || v->checks[i].mission < 0) { nc++; nf += !v->checks[i].pass; }
            if (!c->thresholds) fputs(" | \u2014 |\n", f);
            else if (nf) fprintf(f, " | **%d of %d failed** |\n", nf, nc);
            else fprintf(f, " | %d passed |\n", nc);
        }
    }
    if (failed) fputs("\nFailed thresholds:\n\n", f);
    for (int vi = 0; vi < c->n_variants; vi++)
        for (int i = 0; i < c->variants[vi].n_checks; i++) {
            const rc_check *k = &c->variants[vi].checks[i];
            if (k->pass) continue;
            char d[600];
            describe_check(c, &c->variants[vi], k, d, sizeof d);
            fprintf(f, "- `%s`: %s\n", c->variants[vi].file, d);
        }
}

/* ---- junit.xml ---- */

static void xml_text(FILE *f, const char *s)
{
    for (const char *p = s; *p; p++) {
        switch (*p) {
        case '&': fputs("&amp;", f); break;
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '"': fputs("&quot;", f); break;
        default: fputc(*p, f);
        }
    }
}

/* The checks of threshold t on variant v: how many, how many failed. */
static void threshold_counts(const rc_cmp_design *v, int t, int *n, int *failed)
{
    *n = *failed = 0;
    for (int i = 0; i < v->n_checks; i++)
        if (v->checks[i].threshold == t) { (*n)++; *failed += !v->checks[i].pass; }
}

/* The <failure> of threshold t on v: the missions where it fails in the
 * message, and per mission the measured value, the limit and both values. */
static void junit_failure(FILE *f, const rc_cmp_design *v, int t, const rc_threshold *th, const char *name,
                          int failed, int n)
{
    fputs("      <failure type=\"threshold\" message=\"", f);
    xml_text(f, name);
    if (rc_result_scope(th->result) == 1) fprintf(f, " fails on %d of %d missions:", failed, n);
    else fputs(" fails:", f);
    for (int i = 0, first = 1; i < v->n_checks; i++) {
        const rc_check *k = &v->checks[i];
        if (k->threshold != t || k->pass) continue;
        const char *mn = mission_name(v, k->mission);
        fputs(first ? " " : "; ", f);
        if (mn) { xml_text(f, mn); fputc(' ', f); }
        fprintf(f, "measured %.6g", k->measured);
        first = 0;
    }
    fputs("\">", f);
    for (int i = 0; i < v->n_checks; i++) {
        const rc_check *k = &v->checks[i];
        if (k->threshold != t || k->pass) continue;
        const char *mn = mission_name(v, k->mission);
        if (mn) { xml_text(f, mn); fputs(": ", f); }
        fprintf(f, "measured %.10g, limit %s %.10g; base %.10g, variant %.10g\n", k->measured,
                rc_limit_kind_name(th->kind), th->limit, k->base, k->value);
    }
    fputs("</failure>\n", f);
}

/* One test case per variant and threshold: "I0 max_increase_percent 2" (a
 * mission's own threshold "I0@urban ..."); its failure lists every mission
 * (or the vehicle result) where the limit does not hold, one line each. */
static void junit_case(FILE *f, const rc_comparison *c, const rc_cmp_design *v, int t)
{
    const rc_threshold *th = &c->thresholds->item[t];
    int n, failed;
    threshold_counts(v, t, &n, &failed);
    char name[400];
    snprintf(name, sizeof name, "%s%s%s %s %.6g", th->result, th->mission[0] ? "@" : "", th->mission,
             rc_limit_kind_name(th->kind), th->limit);
    /* JUnit readers split the class name at dots: the file's stem with '_' for them */
    char stem[256];
    rc_comparison_stem(v->file, stem, sizeof stem);
    for (char *p = stem; *p; p++)
        if (*p == '.') *p = '_';
    fputs("    <testcase classname=\"ridecomfort.compare.", f);
    xml_text(f, stem);
    fputs("\" name=\"", f);
    xml_text(f, name);
    if (!failed) { fputs("\"/>\n", f); return; }
    fputs("\">\n", f);
    junit_failure(f, v, t, th, name, failed, n);
    fputs("    </testcase>\n", f);
}

/* Thresholds that apply to variant v (at least one check), and those failed. */
static void variant_cases(const rc_comparison *c, const rc_cmp_design *v, int *cases, int *failures)
{
    *cases = *failures = 0;
    for (int t = 0; c->thresholds && t < c->thresholds->n; t++) {
        int n, failed;
        threshold_counts(v, t, &n, &failed);
        *cases += n > 0;
        *failures += failed > 0;
    }
}

static void write_junit(FILE *f, const rc_comparison *c)
{
    int total = 0, total_failed = 0;
    for (int vi = 0; vi < c->n_variants; vi++) {
        int n, nf;
        variant_cases(c, &c->variants[vi], &n, &nf);
        total += n;
        total_failed += nf;
    }
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"ridecomfort compare\" tests=\"%d\" "
            "failures=\"%d\" errors=\"0\">\n", total, total_failed);
    for (int vi = 0; vi < c->n_variants; vi++) {
        const rc_cmp_design *v = &c->variants[vi];
        int n, nf;
        variant_cases(c, v, &n, &nf);
        fputs("  <testsuite name=\"", f);
        xml_text(f, v->file);
        fprintf(f, "\" tests=\"%d\" failures=\"%d\" errors=\"0\" skipped=\"0\">\n", n, nf);
        for (int t = 0; c->thresholds && t < c->thresholds->n; t++) {
            int nc, failed;
            threshold_counts(v, t, &nc, &failed);
            if (nc) junit_case(f, c, v, t);
        }
        fputs("  </testsuite>\n", f);
    }
    fputs("</testsuites>\n", f);
}

/* ---- all four ---- */

typedef void (*writer)(FILE *f, const rc_comparison *c);

int rc_comparison_write_files(const rc_comparison *c, const char *dir, char *why, size_t n)
{
    static const struct { const char *name; writer w; } files[] = {
        { "comparison.json", write_json }, { "comparison.csv", write_csv },
        { "summary.md", write_md }, { "junit.xml", write_junit },
    };
    for (size_t i = 0; i < sizeof files / sizeof *files; i++) {
        rc_outfile o;
        if (rc_out_open(&o, dir, files[i].name) != 0) {
            snprintf(why, n, "cannot create %s/%s", dir, files[i].name);
            return -1;
        }
        files[i].w(o.f, c);
        if (rc_out_commit(&o) != 0) {
            snprintf(why, n, "cannot write %s/%s", dir, files[i].name);
            return -1;
        }
    }
    return 0;
}
