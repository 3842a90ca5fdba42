/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <sys/stat.h>

#include <signal.h>

#include "cli.h"
#include "output.h"
#include "results_io.h"

void rc_cli_print_source_line(const char *file, int line, int col)
{
    FILE *f = fopen(file, "rb");
    if (!f) return;
    char buf[512];
    int n = 1;
    while (fgets(buf, sizeof buf, f)) {
        size_t len = strlen(buf);
        int whole = len > 0 && buf[len - 1] == '\n';
        if (n == line) {
            buf[strcspn(buf, "\r\n")] = 0;
            for (char *c = buf; *c; c++)
                if ((unsigned char)*c < 0x20 && *c != '\t') *c = '?'; /* control bytes of a binary file */
            fprintf(stderr, "  %s\n  ", buf);
            for (int i = 1; i < col && buf[i - 1]; i++) fputc(buf[i - 1] == '\t' ? '\t' : ' ', stderr);
            fputs("^\n", stderr);
            break;
        }
        if (whole) n++;
    }
    fclose(f);
}

/* Whether diagnostic i repeats an earlier one word for word (a bad key path
 * is found once per swept value). */
static bool repeats_earlier(const rc_diag_list *d, size_t i)
{
    const rc_diag *a = &d->items[i];
    for (size_t j = 0; j < i; j++) {
        const rc_diag *b = &d->items[j];
        if (a->line == b->line && a->column == b->column && !strcmp(a->file, b->file) && !strcmp(a->message, b->message))
            return true;
    }
    return false;
}

void rc_cli_print_diags(const rc_diag_list *d)
{
    for (size_t i = 0; i < d->n; i++) {
        if (repeats_earlier(d, i)) continue;
        char *s = rc_diag_format(d, i);
        if (!s) continue;
        fprintf(stderr, "%s\n", s);
        free(s);
        if (d->items[i].line > 0)
            rc_cli_print_source_line(d->items[i].file, d->items[i].line, d->items[i].column);
    }
}

int rc_cli_load_failed(const char *path, rc_status st, const rc_diag_list *d)
{
    if (st == RC_OK) return RC_EXIT_OK;
    if (st == RC_ERR_NOMEM) {
        fprintf(stderr, "ridecomfort: error: %s: %s\n", path, rc_status_str(st));
        return RC_EXIT_FAIL;
    }
    rc_cli_print_diags(d);
    return RC_EXIT_INPUT;
}

int rc_cli_load_vehicle(const char *path, rc_vehicle *v)
{
    rc_diag_list d = { 0 };
    int rc = rc_cli_load_failed(path, rc_config_load_vehicle(path, v, &d), &d);
    rc_diag_list_clear(&d);
    return rc;
}

int rc_cli_parse_positive(const char *opt, const char *text, double *out)
{
    char *end;
    errno = 0;
    double x = text ? strtod(text, &end) : 0;
    if (!text || end == text || *end || errno || !isfinite(x) || !(x > 0)) {
        fprintf(stderr, "ridecomfort: error: %s: expected a positive number, found '%s'\n", opt,
                text ? text : "nothing");
        return RC_EXIT_INPUT;
    }
    *out = x;
    return RC_EXIT_OK;
}

int rc_cli_linear_model(const char *path, const rc_vehicle *v, double speed, rc_model **m, rc_trim *t, rc_linear *lin)
{
    rc_status st = rc_model_create(v, m);
    if (st != RC_OK) {
        fprintf(stderr, "ridecomfort: error: %s\n", rc_status_str(st));
        return RC_EXIT_FAIL;
    }
    st = rc_trim_solve(*m, speed, t);
    if (st != RC_OK) {
        fprintf(stderr, "ridecomfort: error: %s: %s: %s\n", v->name, rc_status_str(st), t->message);
        if (st == RC_ERR_NO_TRIM) rc_cli_trim_hint(path, v, speed);
        return RC_EXIT_NUMERIC;
    }
    rc_linearize(*m, t, RC_LINEARIZE_STEP, lin);
    return RC_EXIT_OK;
}


/* A document's date: explicit, a fixed one (a template's), SOURCE_DATE_EPOCH, or the
 * vehicle file's modification time (all reproducible for the same input). */
int rc_cli_date(const char *cmd, const char *opt, const char *fixed, const char *file, char out[16])
{
    if (opt) {
        int y, m, d;
        char extra;
        if (sscanf(opt, "%4d-%2d-%2d%c", &y, &m, &d, &extra) != 3 || m < 1 || m > 12 || d < 1 || d > 31) {
            fprintf(stderr, "ridecomfort %s: error: --date: expected YYYY-MM-DD, found '%s'\n", cmd, opt);
            return RC_EXIT_INPUT;
        }
        snprintf(out, 16, "%04d-%02d-%02d", y, m, d);
        return RC_EXIT_OK;
    }
    if (fixed && fixed[0]) { snprintf(out, 16, "%s", fixed); return RC_EXIT_OK; }
    time_t when = 0;
    const char *sde = getenv("SOURCE_DATE_EPOCH");
    if (sde && *sde) {
        char *end;
        long long v = strtoll(sde, &end, 10);
        if (*end || v < 0) {
            fprintf(stderr, "ridecomfort %s: error: SOURCE_DATE_EPOCH: expected seconds since 1970, found '%s'\n", cmd, sde);
            return RC_EXIT_INPUT;
        }
        when = (time_t)v;
    } else {
        struct stat st;
        if (stat(file, &st) == 0) when = st.st_mtime;
    }
    struct tm tm;
    gmtime_r(&when, &tm);
    strftime(out, 16, "%Y-%m-%d", &tm);
    return RC_EXIT_OK;
}

void rc_cli_validity_notes(const rc_results *r)
{
    if (rc_cli_verbosity < 0) return;
    for (int k = 0; k < r->n_missions; k++) {
        const rc_validity *v = &r->missions[k].validity;
        if (v->valid) continue;
        fprintf(stderr, "ridecomfort: warning: mission %s: the linear result is doubtful:", r->missions[k].mission.name);
        for (int i = 0; i < v->n_reasons; i++) fprintf(stderr, "%s %s", i ? ";" : "", v->reasons[i]);
        fputc('\n', stderr);
    }
}

const char *rc_cli_default_template(void)
{
    static char path[4096];
    if (!path[0]) snprintf(path, sizeof path, "%s/templates/design-review.yaml", rc_data_dir());
    return path;
}

int rc_cli_load_missions(const char **paths, int *n, int max, rc_mission *ms)
{
    static rc_template tpl; /* owns the default paths for the rest of the run */
    rc_diag_list d = { 0 };
    int bad = 0;
    if (*n == 0) {
        const char *t = rc_cli_default_template();
        bad = rc_cli_load_failed(t, rc_config_load_template(t, &tpl, &d), &d);
        rc_diag_list_clear(&d);
        if (bad) return bad;
        for (int k = 0; k < tpl.n_missions && k < max; k++) paths[(*n)++] = tpl.missions[k];
    }
    /* the worst status wins: out of memory (1) is reported as such, not as invalid input */
    for (int k = 0; k < *n; k++) {
        int e = rc_cli_load_failed(paths[k], rc_config_load_mission(paths[k], &ms[k], &d), &d);
        if (e == RC_EXIT_FAIL || (e && !bad)) bad = e;
        rc_diag_list_clear(&d);
    }
    return bad;
}

/* One speed of an analysis within the plausible range (mission.h). */
static int check_speed(const char *cmd, const char *what, double v)
{
    if (v > RC_MIN_SPEED_MPS && v <= RC_MAX_SPEED_MPS) return RC_EXIT_OK;
    fprintf(stderr, "ridecomfort %s: error: %s: expected a speed above %g m/s and at most %g m/s "
            "(a ride analysis is about steady running), found %g m/s\n", cmd, what, RC_MIN_SPEED_MPS,
            RC_MAX_SPEED_MPS, v);
    return RC_EXIT_INPUT;
}

int rc_cli_check_analysis(const char *cmd, const rc_mission *ms, int n_missions, const rc_analysis_options *opt,
                          double designs, double wheelbase_m, bool allow_large)
{
    return rc_cli_check_work(cmd, ms, n_missions, opt, 1, 1, designs, wheelbase_m, allow_large);
}

/* Speeds and frequency range within what a ride analysis can mean. */
static int check_ranges(const char *cmd, const rc_analysis_options *opt)
{
    int rc = check_speed(cmd, "linearisation speed", opt->frf_speed);
    for (int i = 0; i < opt->n_speeds && !rc; i++) rc = check_speed(cmd, "speeds", opt->speeds[i]);
    if (!rc) rc = check_speed(cmd, "Nyquist speed", opt->nyquist_speed);
    double fmax = (opt->grid.n - 1) * opt->grid.df;
    if (!rc && fmax > RC_MAX_FREQ_HZ + 1e-9) {
        fprintf(stderr, "ridecomfort %s: error: frequency range: expected at most %g Hz (beyond what a ride "
                "analysis can mean), found %g Hz\n", cmd, RC_MAX_FREQ_HZ, fmax);
        rc = RC_EXIT_INPUT;
    }
    return rc;
}

int rc_cli_check_work(const char *cmd, const rc_mission *ms, int n_missions, const rc_analysis_options *opt,
                      double analyses, double held, double designs, double wheelbase_m, bool allow_large)
{
    int rc = check_ranges(cmd, opt);
    if (rc) return rc;
    rc_work one, all;
    if (rc_analysis_work(ms, n_missions, opt, 0, wheelbase_m, &one) != RC_OK ||
        rc_analysis_work(ms, n_missions, opt, designs, wheelbase_m, &all) != RC_OK) {
        fprintf(stderr, "ridecomfort: error: %s\n", rc_status_str(RC_ERR_NOMEM));
        return RC_EXIT_FAIL;
    }
    /* every analysis after the first, and the design evaluations beyond one analysis */
    double terms = all.evaluations + (analyses - 1) * one.evaluations, bytes = held * one.bytes;
    rc_cli_info("work estimate: %.3g quadrature terms (limit %.3g), %.0f MiB of results (limit %.0f MiB)",
                terms, RC_WORK_LIMIT, bytes / 1048576, RC_MEMORY_LIMIT / 1048576);
    if (allow_large || (terms <= RC_WORK_LIMIT && bytes <= RC_MEMORY_LIMIT)) return RC_EXIT_OK;
    char count[80] = "";
    if (analyses != 1) snprintf(count, sizeof count, ", %.0f analyses", analyses);
    const char *hint = analyses != 1 ? "fewer designs (variants, --max-evaluations) or missions, fewer quadrature_panels"
                                     : "a coarser grid (--df), a lower --fmax, fewer missions or a smaller sensitivity grid";
    fprintf(stderr, "ridecomfort %s: error: expected an analysis within %.3g quadrature terms and %.0f MiB, "
            "found %.3g terms and %.0f MiB (%d frequency points, %d missions%s, %.0f designs): use %s, or --allow-large\n",
            cmd, RC_WORK_LIMIT, RC_MEMORY_LIMIT / 1048576, terms, bytes / 1048576, opt->grid.n,
            n_missions, count, designs, hint);
    return RC_EXIT_INPUT;
}

/* ---- the output directory being written, removed on SIGINT/SIGTERM ---- */

static rc_outdir *volatile guarded;
/* Set while the finished tree is swapped in (or an unfinished one removed):
 * a signal then only waits, and is raised again once that is done, so the
 * directory is never left half-swapped. */
static volatile sig_atomic_t swapping, pending_signal;

static void on_signal(int sig)
{
    if (swapping) {
        pending_signal = sig;
        return;
    }
    rc_outdir *o = guarded;
    if (o) rc_outdir_abort_signal_safe(o);
    signal(sig, SIG_DFL);
    raise(sig);
}

static void swap_begin(void)
{
    swapping = 1;
    rc_cli_guard_outdir(NULL);
}

/* the signal that came during the swap, now that the directory is whole */
static void swap_end(void)
{
    swapping = 0;
    int sig = pending_signal;
    if (sig) {
        signal(sig, SIG_DFL);
        raise(sig);
    }
}

void rc_cli_guard_outdir(rc_outdir *o)
{
    static bool installed;
    if (!installed) {
        struct sigaction sa;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_signal;
        sigemptyset(&sa.sa_mask);
        sigaction(SIGINT, &sa, NULL);
        sigaction(SIGTERM, &sa, NULL);
        sigaction(SIGHUP, &sa, NULL);
        installed = true;
    }
    guarded = o;
}

int rc_cli_outdir_begin(const char *dir, rc_outdir **od)
{
    char why[1200];
    rc_status st = rc_outdir_begin(dir, od, why, sizeof why);
    if (st != RC_OK) {
        fprintf(stderr, "ridecomfort: error: %s\n", st == RC_ERR_NOMEM ? rc_status_str(st) : why);
        return RC_EXIT_FAIL;
    }
    rc_cli_guard_outdir(*od);
    return RC_EXIT_OK;
}

int rc_cli_outdir_end(rc_outdir *od, int exit_code)
{
    char why[1200];
    /* the fsyncs while a signal still removes the staging tree: the swap
     * after them is short */
    if (exit_code == RC_EXIT_OK && rc_outdir_sync(od, why, sizeof why) != RC_OK) {
        swap_begin();
        fprintf(stderr, "ridecomfort: error: %s\n", why);
        rc_outdir_abort(od);
        swap_end();
        return RC_EXIT_FAIL;
    }
    swap_begin();
    if (exit_code != RC_EXIT_OK) {
        rc_outdir_abort(od);
        swap_end();
        return exit_code;
    }
    int status = RC_EXIT_OK;
    if (rc_outdir_commit(od, why, sizeof why) != RC_OK) {
        fprintf(stderr, "ridecomfort: error: %s\n", why);
        status = RC_EXIT_FAIL;
    }
    swap_end();
    return status;
}

void rc_cli_write_error(const char *what)
{
    const char *reason = rc_out_last_error();
    fprintf(stderr, "ridecomfort: error: %s%s%s\n", what, reason[0] ? ": " : "", reason);
}

int rc_cli_exit_status(rc_status st)
{
    return st == RC_ERR_NOMEM ? RC_EXIT_FAIL : st == RC_ERR_INPUT ? RC_EXIT_INPUT : RC_EXIT_NUMERIC;
}

int rc_cli_one_rig_test(const char *cmd, const rc_cli_option *o, const char *value)
{
    const char **dst = o->to.custom;
    if (*dst) {
        fprintf(stderr, "ridecomfort %s: error: --frf: expected one rig test, found %s after %s: a test's FRFs, measured "
                "at one pad speed, serve every mission speed, and tests at several pad speeds are not combined (one test "
                "per run; see the rig assumptions in vehicles/README.md); `ridecomfort compare` puts several tests side "
                "by side\n", cmd, value, *dst);
        return RC_EXIT_INPUT;
    }
    *dst = value;
    return RC_EXIT_OK;
}

int rc_cli_load_source(const char *vehicle, const char *frf, const char *name_suffix, rc_vehicle *v,
                       rc_rig_test *test)
{
    if (!frf) return rc_cli_load_vehicle(vehicle, v);
    rc_diag_list d = { 0 };
    int rc = rc_cli_load_failed(frf, rc_config_load_rig(frf, test, &d), &d);
    rc_diag_list_clear(&d);
    if (rc) return rc;
    memset(v, 0, sizeof *v);
    snprintf(v->name, sizeof v->name, "%s%s", test->name, name_suffix);
    return RC_EXIT_OK;
}

int rc_cli_analysis(const rc_frf_source *src, const char *vehicle_file, const rc_vehicle *v, const rc_mission *ms,
                    int n_missions, const rc_analysis_options *opt, rc_results **r)
{
    char why[400];
    rc_status st = rc_analyze_source(src, ms, n_missions, opt, r, why, sizeof why);
    if (st == RC_OK) {
        rc_cli_validity_notes(*r);
        return RC_EXIT_OK;
    }
    bool nomem = st == RC_ERR_NOMEM; /* then the why of the failed step may be empty or cut short */
    fprintf(stderr, "ridecomfort: error: %s: %s%s%s\n", v->name, rc_status_str(st), nomem ? "" : ": ", nomem ? "" : why);
    if (st == RC_ERR_NO_TRIM && !src->measured) rc_cli_trim_hint_analysis(vehicle_file, v, opt);
    return rc_cli_exit_status(st);
}

int rc_cli_write_results_json(const char *dir, const rc_vehicle *v, const rc_results *r)
{
    rc_outfile of;
    int bad = rc_out_open(&of, dir, "results.json");
    if (bad) return bad;
    if (rc_results_write_json(of.f, v, r)) {
        rc_out_abort(&of);
        return -1;
    }
    return rc_out_commit(&of);
}

void rc_cli_status_error(rc_status st, const char *why)
{
    if (st == RC_ERR_NOMEM) {
        fprintf(stderr, "ridecomfort: error: %s\n", rc_status_str(st));
        return;
    }
    const char *reason = st == RC_ERR_IO ? rc_out_last_error() : "";
    if (strstr(why, reason)) reason = ""; /* the why names it already */
    fprintf(stderr, "ridecomfort: error: %s%s%s%s%s\n", rc_status_str(st), why[0] ? ": " : "", why,
            reason[0] ? ": " : "", reason);
}
