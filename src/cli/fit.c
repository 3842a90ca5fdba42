/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `ridecomfort fit`: vehicle parameters fitted to a rig test. Writes
 * DIR/fitted.yaml (a variant: `extends` the input, only the fitted keys, each
 * with its interval), DIR/fit.json, DIR/fit-report.pdf and its figure. */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "cli.h"
#include "fit_report.h"
#include "json.h"
#include "output.h"
#include "rc_version.h"
#include "ridecomfort/fit.h"

typedef struct {
    const char *vehicle, *frf, *dir, *date;
    rc_fit_options fo;
    double dpi;
} fit_cli;

/* --vary PATH=LO:HI */
static int parse_vary(const char *cmd, const rc_cli_option *o, const char *value)
{
    rc_fit_options *fo = o->to.custom;
    const char *eq = strchr(value, '=');
    char *end;
    if (fo->n_par >= RC_FIT_MAX_PAR) {
        fprintf(stderr, "ridecomfort %s: error: --vary: expected at most %d parameters\n", cmd, RC_FIT_MAX_PAR);
        return RC_EXIT_INPUT;
    }
    rc_fit_param *p = &fo->par[fo->n_par];
    /* the design studies' paths: keys and [index] (rc_vehicle_source_apply checks them against the file) */
    bool ok = eq && eq > value && (size_t)(eq - value) < sizeof p->path;
    if (ok) {
        snprintf(p->path, sizeof p->path, "%.*s", (int)(eq - value), value);
        errno = 0;
        p->lo = strtod(eq + 1, &end);
        ok = end != eq + 1 && *end == ':' && !errno;
        const char *hs = end + 1;
        if (ok) p->hi = strtod(hs, &end);
        ok = ok && end != hs && !*end && !errno && isfinite(p->lo) && isfinite(p->hi) && p->lo < p->hi;
    }
    if (!ok) {
        fprintf(stderr, "ridecomfort %s: error: --vary: expected PATH=LO:HI with a numeric key path "
                "(suspension.front.damping, geometry.swingarm_pivot[1]) and LO < HI, found '%s'\n", cmd, value);
        return RC_EXIT_INPUT;
    }
    fo->n_par++;
    return RC_EXIT_OK;
}

/* --band LO:HI */
static int parse_band(const char *cmd, const rc_cli_option *o, const char *value)
{
    rc_fit_options *fo = o->to.custom;
    char *end;
    double lo = strtod(value, &end), hi = NAN;
    if (end != value && *end == ':') hi = strtod(end + 1, &end);
    if (!(lo >= 0 && hi > lo && !*end && isfinite(hi))) {
        fprintf(stderr, "ridecomfort %s: error: --band: expected LO:HI in Hz with 0 <= LO < HI, found '%s'\n", cmd, value);
        return RC_EXIT_INPUT;
    }
    fo->f_lo = lo;
    fo->f_hi = hi;
    return RC_EXIT_OK;
}

static int parse(int argc, char **argv, fit_cli *o)
{
    *o = (fit_cli){ .fo = rc_fit_defaults(), .dpi = 150 };
    const rc_cli_option opts[] = {
        { .name = "frf", .type = RC_OPT_CUSTOM, .to.custom = &o->frf, .parse = rc_cli_one_rig_test, .metavar = "TEST.yaml",
          .help = "the rig test (schema in vehicles/README.md)" },
        { .name = "vary", .type = RC_OPT_CUSTOM, .to.custom = &o->fo, .metavar = "PATH=LO:HI",
          .help = "a parameter to fit (vehicle key path, SI) within its bounds; repeatable", .parse = parse_vary },
        { .name = "output", .short_name = 'o', .type = RC_OPT_STRING, .to.str = &o->dir, .metavar = "DIR",
          .help = "output directory (created)" },
        { .name = "speed", .type = RC_OPT_NUMBER, .to.num = &o->fo.speed, .metavar = "V", .unit = "m/s", .def = "1",
          .help = "model speed when the rig did not roll the wheels (the test's speed otherwise)",
          .min = RC_MIN_SPEED_MPS, .max = RC_MAX_SPEED_MPS },
        { .name = "band", .type = RC_OPT_CUSTOM, .to.custom = &o->fo, .metavar = "LO:HI", .unit = "Hz",
          .def = "the measured band", .help = "frequencies fitted", .parse = parse_band },
        { .name = "max-iter", .type = RC_OPT_INT, .to.i = &o->fo.max_iter, .metavar = "N", .def = "100",
          .help = "Levenberg-Marquardt iterations", .min = 1, .max = 10000 },
        { .name = "date", .type = RC_OPT_STRING, .to.str = &o->date, .metavar = "YYYY-MM-DD",
          .def = "SOURCE_DATE_EPOCH or the test file's date", .help = "date printed on the report" },
    };
    const rc_cli_command c = {
        "fit", "VEHICLE.yaml --frf TEST.yaml --vary PATH=LO:HI [--vary ...] -o DIR [OPTIONS]",
        "Fit vehicle parameters to the FRFs of a rig test: weighted least squares (GSL\n"
        "multifit_nlinear) on log-magnitude and phase, weights from the coherence. Writes\n"
        "DIR/fitted.yaml (extends VEHICLE.yaml, the fitted keys with their 95 % intervals),\n"
        "DIR/fit.json and DIR/fit-report.pdf; nothing when the fit fails or is not identifiable.",
        opts, RC_CLI_COUNT(opts), 1, 1, NULL,
    };
    int rc = rc_cli_parse(&c, argc, argv, &o->vehicle);
    if (rc) return rc;
    if (!o->frf || !o->dir || o->fo.n_par == 0) {
        fprintf(stderr, "ridecomfort fit: error: expected --frf TEST.yaml, at least one --vary and -o DIR (see --help)\n");
        return RC_EXIT_INPUT;
    }
    for (int i = 0; i < o->fo.n_par; i++)
        for (int j = 0; j < i; j++)
            if (!strcmp(o->fo.par[i].path, o->fo.par[j].path)) {
                fprintf(stderr, "ridecomfort fit: error: --vary %s: expected each parameter once, found it twice\n", o->fo.par[i].path);
                return RC_EXIT_INPUT;
            }
    return RC_EXIT_OK;
}

static void report_date(const char *opt, const char *file, char out[16])
{
    if (opt) { snprintf(out, 16, "%.10s", opt); return; }
    const char *sde = getenv("SOURCE_DATE_EPOCH");
    struct stat st;
    time_t when = sde ? (time_t)strtoll(sde, NULL, 10) : stat(file, &st) == 0 ? st.st_mtime : 0;
    struct tm tm;
    gmtime_r(&when, &tm);
    strftime(out, 16, "%Y-%m-%d", &tm);
}

/* The path of `target` relative to directory `dir` (both made absolute). */
static void relative_path(const char *dir, const char *target, char *out, size_t n)
{
    char a[PATH_MAX], b[PATH_MAX];
    if (!realpath(dir, a) || !realpath(target, b)) { snprintf(out, n, "%s", target); return; }
    size_t i = 0, last = 0;
    while (a[i] && b[i] && a[i] == b[i]) {
        if (a[i] == '/') last = i;
        i++;
    }
    if (!a[i] && b[i] == '/') last = i;
    out[0] = 0;
    for (const char *p = a + last; *p; p++)
        if (*p == '/') strncat(out, "../", n - strlen(out) - 1);
    strncat(out, b + last + 1, n - strlen(out) - 1);
}

static int cmp_str(const void *x, const void *y) { return strcmp(*(const char *const *)x, *(const char *const *)y); }

/* The shortest text that reads back as exactly x. */
static void exact_text(double x, char *out, size_t n)
{
    for (int prec = 15; prec <= 17; prec++) {
        snprintf(out, n, "%.*g", prec, x);
        if (strtod(out, NULL) == x) return;
    }
}

/* The fitted parameter at `path`, or -1. */
static int fitted_at(const rc_fit_result *r, const char *path)
{
    for (int j = 0; j < r->n_par; j++)
        if (!strcmp(r->par[j].path, path)) return j;
    return -1;
}

/* "# fitted, 95 % interval ..." of parameter j (which: the item of a nested sequence, or ""). */
static void fit_comment(FILE *f, const rc_fit_result *r, int j, const char *which, bool first)
{
    fprintf(f, "%s%s%sfitted, 95 %% interval +-%.3g (%.6g to %.6g); start %.6g, bounds %g:%g", first ? "   # " : "; ",
            which, which[0] ? " " : "", r->ci95[j], r->value[j] - r->ci95[j], r->value[j] + r->ci95[j], r->start[j], r->par[j].lo, r->par[j].hi);
}

/* Item `path` of a sequence: the fitted value (6 digits) or the file's (exact); false past the end. */
static bool item_text(const rc_vehicle_source *src, const rc_fit_result *r, const char *path, char *out, size_t n)
{
    int j = fitted_at(r, path);
    double v;
    if (j >= 0) { snprintf(out, n, "%.6g", r->value[j]); return true; }
    if (!rc_vehicle_source_value(src, path, &v)) return false;
    exact_text(v, out, n);
    return true;
}

/* A sequence key with fitted items (geometry.swingarm_pivot, suspension.rear.curve) written whole, one item a
 * line, each fitted item's interval in the line's comment (a variant replaces the whole sequence). */
static void write_sequence(FILE *f, const rc_vehicle_source *src, const rc_fit_result *r, const char *key, int indent)
{
    char path[RC_MAX_PATH_LEN + 32], text[40];
    fputc('\n', f);
    for (int i = 0;; i++) {
        bool nested = false, first = true;
        snprintf(path, sizeof path, "%s[%d]", key, i);
        if (item_text(src, r, path, text, sizeof text)) fprintf(f, "%*s- %s", indent, "", text);
        else {
            snprintf(path, sizeof path, "%s[%d][0]", key, i);
            if (!item_text(src, r, path, text, sizeof text)) break;
            nested = true;
            fprintf(f, "%*s- [%s", indent, "", text);
            for (int k = 1;; k++) {
                snprintf(path, sizeof path, "%s[%d][%d]", key, i, k);
                if (!item_text(src, r, path, text, sizeof text)) break;
                fprintf(f, ", %s", text);
            }
            fputc(']', f);
        }
        for (int k = 0; k < (nested ? 64 : 1); k++) {
            if (nested) snprintf(path, sizeof path, "%s[%d][%d]", key, i, k);
            else snprintf(path, sizeof path, "%s[%d]", key, i);
            int j = fitted_at(r, path);
            char which[16] = "";
            if (nested) snprintf(which, sizeof which, "[%d]", k);
            if (j >= 0) { fit_comment(f, r, j, which, first); first = false; }
        }
        fputc('\n', f);
    }
}

/* fitted.yaml: the fitted keys nested under their path, sorted; a fitted sequence item brings its whole sequence.
 * Written in dir (the staging tree), to be o->dir. */
static int write_yaml(const fit_cli *o, const char *dir, const rc_fit_result *r, const rc_rig_test *t,
                      const rc_vehicle_source *src)
{
    rc_outfile of;
    if (rc_out_open(&of, dir, "fitted.yaml")) return -1;
    char ext[PATH_MAX];
    relative_path(dir, o->vehicle, ext, sizeof ext); /* the staging tree is DIR's sibling: same relative path */
    fprintf(of.f, "# %s fitted to the rig test %s (%s) by ridecomfort " RC_VERSION " fit:\n"
                  "# %d residuals (log-magnitude and phase, %g-%g Hz, weighted by coherence), weighted rms %.4g\n"
                  "# (start %.4g); intervals 95 %% (Student t) from the covariance s^2 (J^T J)^-1.\n",
            o->vehicle, t->name, t->data_file, r->n_res, r->freq[0], r->freq[r->n_f - 1], r->rms, r->rms_start);
    fprintf(of.f, "extends: %s\n", ext);
    char keys[RC_FIT_MAX_PAR][RC_MAX_PATH_LEN];
    const char *sorted[RC_FIT_MAX_PAR];
    int nk = 0;
    for (int j = 0; j < r->n_par; j++) {
        char k[RC_MAX_PATH_LEN];
        snprintf(k, sizeof k, "%.*s", (int)strcspn(r->par[j].path, "["), r->par[j].path);
        bool dup = false;
        for (int i = 0; i < nk; i++) dup |= !strcmp(keys[i], k);
        if (!dup) { snprintf(keys[nk], RC_MAX_PATH_LEN, "%s", k); sorted[nk] = keys[nk]; nk++; }
    }
    qsort(sorted, (size_t)nk, sizeof *sorted, cmp_str);
    char prev[RC_MAX_PATH_LEN] = "";
    for (int s = 0; s < nk; s++) {
        char cur[RC_MAX_PATH_LEN];
        snprintf(cur, sizeof cur, "%s", sorted[s]);
        /* components shared with the previous key are already open */
        char *comp[16], *pcomp[16], pbuf[RC_MAX_PATH_LEN];
        int nc = 0, np = 0;
        snprintf(pbuf, sizeof pbuf, "%s", prev);
        char *save;
        for (char *q = strtok_r(cur, ".", &save); q && nc < 16; q = strtok_r(NULL, ".", &save)) comp[nc++] = q;
        for (char *q = strtok_r(pbuf, ".", &save); q && np < 16; q = strtok_r(NULL, ".", &save)) pcomp[np++] = q;
        int same = 0;
        while (same < nc - 1 && same < np - 1 && !strcmp(comp[same], pcomp[same])) same++;
        for (int k = same; k < nc - 1; k++) fprintf(of.f, "%*s%s:\n", 2 * k, "", comp[k]);
        fprintf(of.f, "%*s%s:", 2 * (nc - 1), "", comp[nc - 1]);
        int j = fitted_at(r, sorted[s]);
        if (j >= 0) {
            fprintf(of.f, " %.6g", r->value[j]);
            fit_comment(of.f, r, j, "", true);
            fputc('\n', of.f);
        } else write_sequence(of.f, src, r, sorted[s], 2 * nc);
        snprintf(prev, sizeof prev, "%s", sorted[s]);
    }
    return rc_out_commit(&of);
}

static int write_json(const fit_cli *o, const char *dir, const rc_fit_result *r, const rc_rig_test *t)
{
    rc_outfile of;
    if (rc_out_open(&of, dir, "fit.json")) return -1;
    rc_json j;
    rc_json_init(&j, of.f);
    rc_json_begin_object(&j);
    rc_json_key(&j, "tool"); rc_json_string(&j, "ridecomfort " RC_VERSION);
    rc_json_key(&j, "vehicle_file"); rc_json_string(&j, o->vehicle);
    rc_json_key(&j, "test"); rc_json_string(&j, t->name);
    rc_json_key(&j, "model_speed_mps"); rc_json_number(&j, r->speed);
    rc_json_key(&j, "band_hz");
    rc_json_begin_array(&j, true);
    rc_json_number(&j, r->freq[0]);
    rc_json_number(&j, r->freq[r->n_f - 1]);
    rc_json_end_array(&j);
    rc_json_key(&j, "residuals"); rc_json_number(&j, r->n_res);
    rc_json_key(&j, "residual_form"); rc_json_string(&j, "sqrt(w) [ln|H/Hm|, arg(H/Hm)], w = gamma^2/(1-gamma^2)");
    rc_json_key(&j, "iterations"); rc_json_number(&j, r->iterations);
    rc_json_key(&j, "weighted_rms_start"); rc_json_number(&j, r->rms_start);
    rc_json_key(&j, "weighted_rms"); rc_json_number(&j, r->rms);
    rc_json_key(&j, "condition_number"); rc_json_number(&j, r->cond);
    rc_json_key(&j, "parameters");
    rc_json_begin_array(&j, false);
    for (int k = 0; k < r->n_par; k++) {
        rc_json_begin_object(&j);
        rc_json_key(&j, "path"); rc_json_string(&j, r->par[k].path);
        rc_json_key(&j, "start"); rc_json_number(&j, r->start[k]);
        rc_json_key(&j, "value"); rc_json_number(&j, r->value[k]);
        rc_json_key(&j, "sigma"); rc_json_number(&j, r->sigma[k]);
        rc_json_key(&j, "ci95"); rc_json_number(&j, r->ci95[k]);
        rc_json_key(&j, "bounds");
        rc_json_begin_array(&j, true);
        rc_json_number(&j, r->par[k].lo);
        rc_json_number(&j, r->par[k].hi);
        rc_json_end_array(&j);
        rc_json_key(&j, "correlation");
        rc_json_begin_array(&j, true);
        for (int m = 0; m < r->n_par; m++) rc_json_number(&j, r->corr[k * r->n_par + m]);
        rc_json_end_array(&j);
        rc_json_end_object(&j);
    }
    rc_json_end_array(&j);
    rc_json_end_object(&j);
    rc_json_finish(&j);
    return rc_out_commit(&of);
}

/* Everything into the staging tree of od (output.h), swapped in for o->dir
 * by the caller when complete. */
static int write_outputs(const fit_cli *o, rc_outdir *od, const rc_vehicle_source *src, const rc_fit_result *r,
                         const rc_rig_test *t)
{
    char date[16];
    report_date(o->date, o->frf, date);
    static rc_vehicle v;
    rc_diag_list d = { 0 };
    rc_status st = rc_vehicle_source_apply(src, NULL, 0, &v, &d);
    rc_diag_list_clear(&d);
    if (st != RC_OK) {
        fprintf(stderr, "ridecomfort fit: error: %s: %s\n", o->vehicle, rc_status_str(st));
        return st == RC_ERR_NOMEM ? RC_EXIT_FAIL : RC_EXIT_INPUT;
    }
    const char *dir = rc_outdir_path(od);
    int bad = write_yaml(o, dir, r, t, src) != 0;
    if (!bad) bad = write_json(o, dir, r, t) != 0;
    if (!bad) bad = rc_fit_report_write(r, t->name, v.name, date, dir, o->dpi) != 0;
    if (bad) {
        char what[4200];
        snprintf(what, sizeof what, "cannot write the results in %s", o->dir);
        rc_cli_write_error(what);
    }
    return bad ? RC_EXIT_FAIL : RC_EXIT_OK;
}

/* The start vehicle (the file's values) did not trim at the model speed:
 * the key behind it at its file:line:col. */
static void start_trim_hint(const fit_cli *o, const rc_vehicle_source *src, const rc_rig_test *t)
{
    static rc_vehicle v;
    rc_diag_list d = { 0 };
    rc_status st = rc_vehicle_source_apply(src, NULL, 0, &v, &d);
    rc_diag_list_clear(&d);
    if (st == RC_OK) rc_cli_trim_hint(o->vehicle, &v, t->speed > 0 ? t->speed : o->fo.speed);
}

int rc_cli_fit(int argc, char **argv)
{
    fit_cli o;
    int rc = parse(argc, argv, &o);
    if (rc) return rc == RC_CLI_HELP ? RC_EXIT_OK : rc;
    rc_rig_test t;
    rc_diag_list d = { 0 };
    rc = rc_cli_load_failed(o.frf, rc_config_load_rig(o.frf, &t, &d), &d);
    rc_diag_list_clear(&d);
    if (rc) return rc;
    rc_vehicle_source *src = NULL;
    rc = rc_cli_load_failed(o.vehicle, rc_vehicle_source_load(o.vehicle, &src, &d), &d);
    rc_diag_list_clear(&d);
    if (rc) { rc_rig_test_free(&t); return rc; }
    /* the output directory is locked before the fit: a second run on it
     * fails at once, not after its own fit (an input error found by the fit
     * still leaves nothing: the staging tree is removed) */
    rc_outdir *od = NULL;
    if ((rc = rc_cli_outdir_begin(o.dir, &od))) {
        rc_vehicle_source_destroy(src);
        rc_rig_test_free(&t);
        return rc;
    }
    rc_fit_result *r = NULL;
    char why[600];
    rc_status st = rc_fit(src, &t, &o.fo, &r, &d, why, sizeof why);
    if (st == RC_ERR_INPUT && d.n) rc = rc_cli_load_failed(o.vehicle, st, &d);
    else if (st != RC_OK) {
        fprintf(stderr, "ridecomfort fit: error: %s: %s\n", rc_status_str(st), why);
        if (st == RC_ERR_NO_TRIM) start_trim_hint(&o, src, &t);
        rc = rc_cli_exit_status(st);
    }
    rc_diag_list_clear(&d);
    if (!rc) rc = write_outputs(&o, od, src, r, &t);
    rc = rc_cli_outdir_end(od, rc);
    for (int j = 0; !rc && j < r->n_par; j++)
        rc_cli_note("%s = %.6g +- %.3g (95 %%), start %.6g", r->par[j].path, r->value[j], r->ci95[j], r->start[j]);
    rc_fit_result_destroy(r);
    rc_vehicle_source_destroy(src);
    rc_rig_test_free(&t);
    return rc;
}
