/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `ridecomfort optimize`: minimise a result over parameter paths within
 * bounds, subject to constraints; writes the optimum as a variant file, the
 * search path (CSV and a convergence figure) and a compare sheet of the
 * optimum against the input. */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "comparison.h"
#include "json.h"
#include "output.h"
#include "rc_version.h"
#include "ridecomfort/optimize.h"
#include "plot.h"

#define MAX_MISSIONS RC_CLI_MAX_MISSIONS

typedef struct {
    const char *vehicle, *dir, *minimize, *date;
    const char *vary[RC_OPT_MAX_PARAMS];
    int n_vary;
    const char *constraint[RC_OPT_MAX_CONSTRAINTS];
    int n_constraints;
    const char *missions[MAX_MISSIONS];
    int n_missions;
    int max_iterations, max_evaluations, starts;
    double tolerance, initial_step, speed, dpi;
    bool allow_large;
} optimize_options;

/* The search path, one entry per design evaluated. */
typedef struct {
    rc_opt_eval *e;
    int n, cap;
    bool nomem;
    bool progress;           /* a line on a terminal: designs, iteration, best feasible objective */
    const char *objective;
    double best;
    bool have_best;
} path_log;

static void show_progress(path_log *p, const rc_opt_eval *e)
{
    if (e->status == RC_OK && e->violation == 0 && (!p->have_best || e->objective < p->best)) {
        p->best = e->objective;
        p->have_best = true;
    }
    if (p->have_best)
        fprintf(stderr, "\roptimize: %d designs, iteration %d (run %d), best %s %.6g   ", e->evaluation, e->iteration,
                e->restart + 1, p->objective, p->best);
    else
        fprintf(stderr, "\roptimize: %d designs, iteration %d (run %d), none feasible yet   ", e->evaluation, e->iteration,
                e->restart + 1);
    fflush(stderr);
}

static void record(void *user, const rc_opt_eval *e)
{
    path_log *p = user;
    if (p->progress) show_progress(p, e);
    if (p->n == p->cap) {
        int cap = p->cap ? 2 * p->cap : 128;
        rc_opt_eval *ne = realloc(p->e, (size_t)cap * sizeof *ne);
        if (!ne) { p->nomem = true; return; }
        p->e = ne;
        p->cap = cap;
    }
    p->e[p->n++] = *e;
}

static int parse(int argc, char **argv, optimize_options *o)
{
    *o = (optimize_options){ .max_iterations = 400, .max_evaluations = 2000, .starts = 3, .tolerance = 1e-5, .initial_step = 0.25,
                             .speed = 20, .dpi = 150 };
    const rc_cli_option opts[] = {
        { .name = "vary", .type = RC_OPT_STRINGS, .to.str = o->vary, .metavar = "PATH=LO:HI",
          .help = "a numeric vehicle key and its bounds (the key's SI unit)", .cap = RC_OPT_MAX_PARAMS, .n = &o->n_vary },
        { .name = "minimize", .type = RC_OPT_STRING, .to.str = &o->minimize, .metavar = "RESULT[@MISSION]",
          .help = "the result to minimise (a mission result without @MISSION: its mean over the missions)" },
        { .name = "constraint", .type = RC_OPT_STRINGS, .to.str = o->constraint, .metavar = "'RESULT[@MISSION] <= X'",
          .help = "a limit on any result (<= or >=; without @MISSION: on every mission)",
          .cap = RC_OPT_MAX_CONSTRAINTS, .n = &o->n_constraints },
        { .name = "mission", .type = RC_OPT_STRINGS, .to.str = o->missions, .metavar = "M.yaml",
          .def = "the four missions of the default template, DATADIR/templates/design-review.yaml", .help = "mission file",
          .cap = MAX_MISSIONS, .n = &o->n_missions },
        { .name = "output", .short_name = 'o', .type = RC_OPT_STRING, .to.str = &o->dir, .metavar = "DIR",
          .help = "output directory (created)" },
        { .name = "max-iterations", .type = RC_OPT_INT, .to.i = &o->max_iterations, .metavar = "N", .def = "400",
          .help = "simplex iterations at most in each local search (over its restarts and boundary searches)", .min = 1,
          .max = 100000 },
        { .name = "starts", .type = RC_OPT_INT, .to.i = &o->starts, .metavar = "N", .def = "3",
          .help = "local searches from the best local minima of the scan after the one from the file's design "
                  "(0: no scan)", .min = 0, .max = RC_OPT_MAX_STARTS },
        { .name = "max-evaluations", .type = RC_OPT_INT, .to.i = &o->max_evaluations, .metavar = "N", .def = "2000",
          .help = "designs evaluated at most (the start besides)", .min = 1, .max = 10000000 },
        { .name = "tolerance", .type = RC_OPT_NUMBER, .to.num = &o->tolerance, .metavar = "T", .def = "1e-5",
          .help = "simplex size at which a run stops, in the bounded coordinates (rad)" },
        { .name = "initial-step", .type = RC_OPT_NUMBER, .to.num = &o->initial_step, .metavar = "F", .def = "0.25",
          .help = "first step of each simplex run, a fraction of each parameter's range", .min = 0, .max = 0.5 },
        { .name = "speed", .type = RC_OPT_NUMBER, .to.num = &o->speed, .metavar = "V", .unit = "m/s", .def = "20",
          .help = "speed of the modes (modes.* results)", .min = RC_MIN_SPEED_MPS, .max = RC_MAX_SPEED_MPS },
        { .name = "date", .type = RC_OPT_STRING, .to.str = &o->date, .metavar = "YYYY-MM-DD",
          .def = "SOURCE_DATE_EPOCH, or the vehicle file's modification date", .help = "date of the compare sheet" },
        { .name = "dpi", .type = RC_OPT_NUMBER, .to.num = &o->dpi, .metavar = "N", .unit = "pixels per inch", .def = "150",
          .help = "PNG resolution of the figures",
          .min = 1, .max = 1200 },
        { .name = "allow-large", .type = RC_OPT_FLAG, .to.flag = &o->allow_large,
          .help = "allow more work than the limit (the estimate of the most designs the search may evaluate; -v prints it)" },
    };
    const rc_cli_command c = {
        "optimize", "VEHICLE.yaml --vary PATH=LO:HI [--vary ...] --minimize RESULT[@MISSION] [--constraint EXPR ...] -o DIR",
        "Nelder-Mead simplex (GSL) over the varied keys within their bounds, constraints by an extreme\n"
        "barrier: DIR/optimum.yaml (a variant that extends the input), optimum.json, path.csv,\n"
        "convergence.{pdf,svg,png,csv} and DIR/compare/ (compare of the optimum against the input).\n"
        "A local search from the file's design, then a scan of the box and local searches from its\n"
        "best local minima (--starts). Each local search: rounds of a fresh simplex at its best design\n"
        "(first step --initial-step of each range, ending when its size is below --tolerance) and,\n"
        "when a constraint is active there, a simplex along that constraint's boundary, until a\n"
        "round finds no better design (converged), or --max-iterations or --max-evaluations.",
        opts, RC_CLI_COUNT(opts), 1, 1,
        "Results: I, I0, Q, Q0, weighted_rms_x, weighted_rms_z, adhesion_index.front|rear,\n"
        "point_weighted_rms.<output>, modes.<mode>.frequency_hz|damping_ratio, static_sag.front|rear.\n"
        "Exit status: 0 a feasible optimum, 3 no design met the constraints (nothing written),\n"
        "2 invalid input (nothing written), 1 other errors.\n",
    };
    int rc = rc_cli_parse(&c, argc, argv, &o->vehicle);
    if (rc) return rc;
    if (!o->dir || !o->minimize || o->n_vary == 0) {
        fprintf(stderr, "ridecomfort optimize: error: expected --vary, --minimize and -o DIR (see --help)\n");
        return RC_EXIT_INPUT;
    }
    return RC_EXIT_OK;
}

/* ---- option values ---- */

/* A finite number in the vehicle files' decimal notation (no hexadecimal,
 * no spaces, no inf or nan). */
static int strict_number(const char *s, double *out)
{
    char *end;
    if (s[strspn(s, "0123456789+-.eE")]) return -1;
    errno = 0;
    double v = strtod(s, &end);
    if (end == s || *end || errno || !isfinite(v)) return -1;
    *out = v;
    return 0;
}

/* PATH=LO:HI, the path checked by the vehicle schema at both bounds. */
static int parse_vary(const char *text, const rc_vehicle_source *src, rc_opt_param *q)
{
    const char *eq = strchr(text, '=');
    char lo[64], hi[64];
    const char *colon = eq ? strchr(eq, ':') : NULL;
    if (!eq || !colon || eq == text || (size_t)(eq - text) >= sizeof q->path || (size_t)(colon - eq - 1) >= sizeof lo ||
        strlen(colon + 1) >= sizeof hi) {
        fprintf(stderr, "ridecomfort optimize: error: --vary: expected PATH=LO:HI, found '%s'\n", text);
        return RC_EXIT_INPUT;
    }
    snprintf(q->path, sizeof q->path, "%.*s", (int)(eq - text), text);
    snprintf(lo, sizeof lo, "%.*s", (int)(colon - eq - 1), eq + 1);
    snprintf(hi, sizeof hi, "%s", colon + 1);
    if (strict_number(lo, &q->lo) || strict_number(hi, &q->hi) || !(q->lo < q->hi)) {
        fprintf(stderr, "ridecomfort optimize: error: --vary %s: expected finite bounds LO < HI, found '%s:%s'\n",
                q->path, lo, hi);
        return RC_EXIT_INPUT;
    }
    for (int k = 0; k < 2; k++) {
        rc_override ov = { .path = q->path, .value = k ? q->hi : q->lo, .origin = text };
        rc_vehicle v;
        rc_diag_list d = { 0 };
        rc_status st = rc_vehicle_source_apply(src, &ov, 1, &v, &d);
        if (st == RC_ERR_NOMEM) fprintf(stderr, "ridecomfort optimize: error: out of memory\n");
        else if (st != RC_OK) rc_cli_print_diags(&d);
        rc_diag_list_clear(&d);
        if (st != RC_OK) return st == RC_ERR_NOMEM ? RC_EXIT_FAIL : RC_EXIT_INPUT;
    }
    return RC_EXIT_OK;
}

static int mission_index(const rc_mission *ms, int n, const char *name)
{
    for (int k = 0; k < n; k++)
        if (!strcmp(ms[k].name, name)) return k;
    return -1;
}

/* RESULT[@MISSION]: the name and the mission index (-1 none). */
static int parse_result(const char *opt, const char *text, const rc_mission *ms, int n_ms, char *name, int *k)
{
    char buf[RC_RESULT_NAME + 64];
    snprintf(buf, sizeof buf, "%s", text);
    char *at = strchr(buf, '@');
    if (at) *at = 0;
    *k = -1;
    int scope = rc_result_scope(buf);
    if (scope < 0 || strlen(buf) >= RC_RESULT_NAME) {
        fprintf(stderr, "ridecomfort optimize: error: %s: expected a result (I, I0, Q, Q0, weighted_rms_x, weighted_rms_z, "
                "adhesion_index.front, adhesion_index.rear, point_weighted_rms.<output>, modes.<mode>.frequency_hz, "
                "modes.<mode>.damping_ratio, static_sag.front, static_sag.rear), found '%s'\n", opt, buf);
        return RC_EXIT_INPUT;
    }
    if (at && scope == 0) {
        fprintf(stderr, "ridecomfort optimize: error: %s: expected no @MISSION on a result of the vehicle, found '%s'\n",
                opt, text);
        return RC_EXIT_INPUT;
    }
    if (at && (*k = mission_index(ms, n_ms, at + 1)) < 0) {
        fprintf(stderr, "ridecomfort optimize: error: %s: expected a mission of this run after @, found '%s'\n", opt,
                at + 1);
        return RC_EXIT_INPUT;
    }
    snprintf(name, RC_RESULT_NAME, "%s", buf);
    return RC_EXIT_OK;
}

/* "RESULT[@MISSION] <= X" or ">= X". */
static int parse_constraint(const char *text, const rc_mission *ms, int n_ms, rc_opt_constraint *c)
{
    const char *le = strstr(text, "<="), *ge = strstr(text, ">="), *op = le ? le : ge;
    if (!op || (le && ge)) {
        fprintf(stderr, "ridecomfort optimize: error: --constraint: expected 'RESULT[@MISSION] <= X' or '>= X', "
                "found '%s'\n", text);
        return RC_EXIT_INPUT;
    }
    char lhs[RC_RESULT_NAME + 64], rhs[64];
    size_t a = strspn(text, " "), l = (size_t)(op - text);
    while (l > a && text[l - 1] == ' ') l--;
    snprintf(lhs, sizeof lhs, "%.*s", (int)(l - a), text + a);
    const char *r = op + 2 + strspn(op + 2, " ");
    snprintf(rhs, sizeof rhs, "%s", r);
    for (size_t i = strlen(rhs); i > 0 && rhs[i - 1] == ' '; i--) rhs[i - 1] = 0;
    c->op = le ? RC_CON_LE : RC_CON_GE;
    if (strict_number(rhs, &c->bound)) {
        fprintf(stderr, "ridecomfort optimize: error: --constraint '%s': expected a finite number after %s, found '%s'\n",
                text, le ? "<=" : ">=", rhs);
        return RC_EXIT_INPUT;
    }
    return parse_result("--constraint", lhs, ms, n_ms, c->result, &c->mission);
}

/* Missions: the given ones, or the default template's. */
static int load_missions(optimize_options *o, rc_mission *ms)
{
    return rc_cli_load_missions(o->missions, &o->n_missions, MAX_MISSIONS, ms);
}

static int build_problem(const optimize_options *o, const rc_vehicle_source *src, const rc_mission *ms,
                         rc_opt_problem *p)
{
    *p = rc_opt_defaults();
    p->tolerance = o->tolerance;
    p->max_iterations = o->max_iterations;
    p->max_evaluations = o->max_evaluations;
    p->initial_step = o->initial_step;
    p->starts = o->starts;
    p->n_params = o->n_vary;
    int rc = RC_EXIT_OK;
    for (int i = 0; i < o->n_vary && !rc; i++) {
        rc = parse_vary(o->vary[i], src, &p->param[i]);
        for (int j = 0; j < i && !rc; j++)
            if (!strcmp(p->param[j].path, p->param[i].path)) {
                fprintf(stderr, "ridecomfort optimize: error: --vary: expected each path once, found %s twice\n",
                        p->param[i].path);
                rc = RC_EXIT_INPUT;
            }
    }
    if (!rc) rc = parse_result("--minimize", o->minimize, ms, o->n_missions, p->objective, &p->objective_mission);
    p->n_constraints = o->n_constraints;
    for (int i = 0; i < o->n_constraints && !rc; i++) rc = parse_constraint(o->constraint[i], ms, o->n_missions, &p->con[i]);
    return rc;
}

/* The start: the file's values inside the bounds, else mid-range. */
static void start_point(const rc_vehicle_source *src, const rc_opt_problem *p, double *x0)
{
    for (int i = 0; i < p->n_params; i++) {
        const rc_opt_param *q = &p->param[i];
        double v;
        if (rc_vehicle_source_value(src, q->path, &v) && v >= q->lo && v <= q->hi) {
            x0[i] = v;
        } else {
            x0[i] = 0.5 * (q->lo + q->hi);
            rc_cli_note("--vary %s: the file's value is %s; starting from mid-range %g", q->path,
                        rc_vehicle_source_value(src, q->path, &v) ? "outside the bounds" : "not given", x0[i]);
        }
    }
}

/* ---- outputs ---- */

static const char *status_text(const rc_opt_eval *e)
{
    if (e->status == RC_OK) return e->violation > 0 ? "infeasible" : "ok";
    return e->status == RC_ERR_INPUT ? "missing result" : rc_status_str(e->status);
}

/* The local search of a design: "scan", "start" or "scan-K". */
static const char *search_text(int k)
{
    static char buf[24];
    if (k < 0) return "scan";
    if (k == 0) return "start";
    snprintf(buf, sizeof buf, "scan-%d", k);
    return buf;
}

static void write_path_csv(FILE *f, const rc_opt_problem *p, const path_log *log)
{
    fputs("evaluation,search,stage,iteration,restart", f);
    for (int i = 0; i < p->n_params; i++) fprintf(f, ",%s", p->param[i].path);
    fprintf(f, ",%s [%s]", p->objective, rc_result_unit(p->objective));
    for (int i = 0; i < p->n_constraints; i++) fprintf(f, ",%s [%s]", p->con[i].result, rc_result_unit(p->con[i].result));
    fputs(",violation,merit,simplex_size [rad],status\n", f);
    for (int k = 0; k < log->n; k++) {
        const rc_opt_eval *e = &log->e[k];
        fprintf(f, "%d,%s,%s,%d,%d", e->evaluation, search_text(e->search), e->stage ? "boundary" : "simplex",
                e->iteration, e->restart);
        for (int i = 0; i < p->n_params; i++) fprintf(f, ",%.10g", e->x[i]);
        if (e->status == RC_OK) fprintf(f, ",%.10g", e->objective);
        else fputc(',', f);
        for (int i = 0; i < p->n_constraints; i++)
            if (e->status == RC_OK) fprintf(f, ",%.10g", e->con_value[i]);
            else fputc(',', f);
        fprintf(f, ",%.10g,%.10g,%.6g,%s\n", e->violation, e->merit, e->size, status_text(e));
    }
}

/* Convergence: every design's objective and the best so far; the parameters of the best, scaled to their range. */
static rc_figure *convergence_figure(const rc_opt_problem *p, const path_log *log)
{
    rc_figure *f = rc_figure_create("convergence", 475, 420, 2, 1);
    double *x = malloc((size_t)log->n * sizeof *x), *y = malloc((size_t)log->n * sizeof *y),
           *b = malloc((size_t)log->n * sizeof *b), *bx = malloc((size_t)log->n * sizeof *bx);
    if (!f || !x || !y || !b || !bx) { free(x); free(y); free(b); free(bx); rc_figure_destroy(f); return NULL; }
    int ny = 0, nb = 0;
    const rc_opt_eval *best = NULL;
    for (int k = 0; k < log->n; k++) {
        const rc_opt_eval *e = &log->e[k];
        bool ok = e->status == RC_OK && e->violation == 0;
        if (ok) { x[ny] = e->evaluation; y[ny++] = e->objective; }
        if (ok && (!best || e->merit < best->merit)) best = e;
        if (best) { bx[nb] = e->evaluation; b[nb++] = best->objective; }
    }
    char lab[200];
    rc_panel *a = rc_figure_panel(f, 0, 0);
    rc_panel_title(a, "a) objective of each feasible design and the best so far");
    rc_panel_x_axis(a, "Design evaluated", "evaluation", RC_SCALE_LINEAR, NAN, NAN);
    snprintf(lab, sizeof lab, "%s [%s]", p->objective, rc_result_unit(p->objective));
    rc_panel_y_axis(a, lab, lab, RC_SCALE_LINEAR, NAN, NAN);
    rc_panel_series(a, "feasible designs", ny, x, y, 1, RC_LINE_DOTTED);
    rc_panel_series(a, "best so far", nb, bx, b, 0, RC_LINE_SOLID);
    rc_panel *q = rc_figure_panel(f, 1, 0);
    rc_panel_title(q, "b) parameters of the best design so far, as a fraction of their range");
    rc_panel_x_axis(q, "Design evaluated", "evaluation", RC_SCALE_LINEAR, NAN, NAN);
    rc_panel_y_axis(q, "(x \u2212 lo)/(hi \u2212 lo)", "fraction of range", RC_SCALE_LINEAR, 0, 1);
    for (int i = 0; i < p->n_params; i++) {
        int n = 0;
        best = NULL;
        for (int k = 0; k < log->n; k++) {
            const rc_opt_eval *e = &log->e[k];
            if (e->status == RC_OK && e->violation == 0 && (!best || e->merit < best->merit)) best = e;
            if (best) { bx[n] = e->evaluation; b[n++] = (best->x[i] - p->param[i].lo) / (p->param[i].hi - p->param[i].lo); }
        }
        rc_panel_series(q, p->param[i].path, n, bx, b, (i + 1) % 8, (rc_line_style)(i % 4));
    }
    free(x); free(y); free(b); free(bx);
    return f;
}

/* A YAML double-quoted string. */
static void yaml_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (const char *c = s; *c; c++) {
        if (*c == '"' || *c == '\\') fputc('\\', f);
        fputc(*c, f);
    }
    fputc('"', f);
}

/* The relative path from directory `dir` to file `file` (both made absolute). */
static void relative_path(const char *dir, const char *file, char *out, size_t n)
{
    char a[PATH_MAX], b[PATH_MAX];
    if (!realpath(dir, a) || !realpath(file, b)) { snprintf(out, n, "%s", file); return; }
    size_t i = 0, common = 0;   /* the last '/' of the common directory */
    for (; a[i] && a[i] == b[i]; i++)
        if (a[i] == '/') common = i;
    if (!a[i] && b[i] == '/') common = i;
    out[0] = 0;
    for (const char *p = a + common; *p; p++)
        if (*p == '/') strncat(out, "../", n - strlen(out) - 1);
    strncat(out, b + common + 1, n - strlen(out) - 1);
}

/* The value to write at sequence item path[i] or path[i][j]: the optimum's if varied, else the file's. */
static bool item_value(const rc_vehicle_source *src, const rc_opt_problem *p, const double *x, const char *path,
                       double *v)
{
    for (int i = 0; i < p->n_params; i++)
        if (!strcmp(p->param[i].path, path)) { *v = x[i]; return true; }
    return rc_vehicle_source_value(src, path, v);
}

/* A whole sequence key ("geometry.swingarm_pivot", "suspension.rear.curve") as a flow sequence. */
static void write_sequence(FILE *f, const rc_vehicle_source *src, const rc_opt_problem *p, const double *x,
                           const char *key)
{
    char path[RC_MAX_PATH_LEN + 32];
    double v;
    fputc('[', f);
    for (int i = 0;; i++) {
        snprintf(path, sizeof path, "%s[%d]", key, i);
        if (item_value(src, p, x, path, &v)) { fprintf(f, "%s%.17g", i ? ", " : "", v); continue; }
        snprintf(path, sizeof path, "%s[%d][0]", key, i);
        if (!item_value(src, p, x, path, &v)) break;
        fprintf(f, "%s[%.17g", i ? ", " : "", v);
        for (int j = 1;; j++) {
            snprintf(path, sizeof path, "%s[%d][%d]", key, i, j);
            if (!item_value(src, p, x, path, &v)) break;
            fprintf(f, ", %.17g", v);
        }
        fputc(']', f);
    }
    fputc(']', f);
}

/* The changed keys as nested YAML: keys sorted so that shared prefixes are written once. */
static int by_path(const void *a, const void *b) { return strcmp(*(const char *const *)a, *(const char *const *)b); }

static void write_changed_keys(FILE *f, const rc_vehicle_source *src, const rc_opt_problem *p, const double *x)
{
    char keys[RC_OPT_MAX_PARAMS][RC_MAX_PATH_LEN];
    const char *sorted[RC_OPT_MAX_PARAMS];
    int n = 0;
    for (int i = 0; i < p->n_params; i++) {
        char k[RC_MAX_PATH_LEN];
        snprintf(k, sizeof k, "%.*s", (int)strcspn(p->param[i].path, "["), p->param[i].path);
        bool dup = false;
        for (int j = 0; j < n; j++) dup |= !strcmp(keys[j], k);
        if (!dup) { snprintf(keys[n], RC_MAX_PATH_LEN, "%s", k); sorted[n] = keys[n]; n++; }
    }
    qsort(sorted, (size_t)n, sizeof *sorted, by_path);
    const char *prev = "";
    for (int i = 0; i < n; i++) {
        const char *k = sorted[i];
        /* segments shared with the previous key are already open */
        int depth = 0;
        const char *a = k, *b = prev;
        for (;;) {
            size_t la = strcspn(a, "."), lb = strcspn(b, ".");
            if (!a[la] || la != lb || strncmp(a, b, la) || !b[lb]) break;
            a += la + 1;
            b += lb + 1;
            depth++;
        }
        for (;;) {
            size_t l = strcspn(a, ".");
            fprintf(f, "%*s%.*s:", 2 * depth, "", (int)l, a);
            if (!a[l]) break;
            fputc('\n', f);
            a += l + 1;
            depth++;
        }
        bool seq = false;
        for (int j = 0; j < p->n_params; j++)
            if (!strncmp(p->param[j].path, k, strlen(k)) && p->param[j].path[strlen(k)] == '[') seq = true;
        fputc(' ', f);
        if (seq) {
            write_sequence(f, src, p, x, k);
        } else {
            for (int j = 0; j < p->n_params; j++)
                if (!strcmp(p->param[j].path, k)) fprintf(f, "%.17g", x[j]); /* round-trips exactly */
        }
        fputc('\n', f);
        prev = k;
    }
}

static void describe_problem(FILE *f, const rc_opt_problem *p, const rc_mission *ms)
{
    fprintf(f, "# minimise %s%s%s over", p->objective, p->objective_mission >= 0 ? "@" : "",
            p->objective_mission >= 0 ? ms[p->objective_mission].name : "");
    for (int i = 0; i < p->n_params; i++)
        fprintf(f, "%s %s in [%g, %g]", i ? "," : "", p->param[i].path, p->param[i].lo, p->param[i].hi);
    fputc('\n', f);
    for (int i = 0; i < p->n_constraints; i++)
        fprintf(f, "# subject to %s%s%s %s %g\n", p->con[i].result, p->con[i].mission >= 0 ? "@" : "",
                p->con[i].mission >= 0 ? ms[p->con[i].mission].name : "", p->con[i].op == RC_CON_LE ? "<=" : ">=",
                p->con[i].bound);
}

static void write_optimum_yaml(FILE *f, const char *dir, const optimize_options *o, const rc_vehicle_source *src,
                               const rc_vehicle *v, const rc_opt_problem *p, const rc_mission *ms,
                               const rc_opt_result *res)
{
    /* dir is the staging tree beside DIR: the same way up to the input */
    char rel[PATH_MAX];
    relative_path(dir, o->vehicle, rel, sizeof rel);
    fprintf(f, "# The optimum of ridecomfort %s optimize on %s:\n", RC_VERSION, o->vehicle);
    describe_problem(f, p, ms);
    fprintf(f, "# %s: %.10g at the start, %.10g here; %d iterations, %d restarts, %d designs, %s.\n", p->objective,
            res->start.objective, res->best.objective, res->iterations, res->restarts, res->evaluations,
            res->converged ? "converged" : "stopped at the iteration or evaluation limit");
    fputs("extends: ", f);
    yaml_string(f, rel);
    fputs("\nname: ", f);
    char name[200];
    snprintf(name, sizeof name, "%s (optimum)", v->name);
    yaml_string(f, name);
    fputc('\n', f);
    write_changed_keys(f, src, p, res->best.x);
}

static void json_eval(rc_json *j, const char *key, const rc_opt_problem *p, const rc_opt_eval *e)
{
    rc_json_key(j, key);
    rc_json_begin_object(j);
    rc_json_key(j, "parameters");
    rc_json_begin_object(j);
    for (int i = 0; i < p->n_params; i++) { rc_json_key(j, p->param[i].path); rc_json_number(j, e->x[i]); }
    rc_json_end_object(j);
    rc_json_key(j, "status"); rc_json_string(j, status_text(e));
    rc_json_key(j, "objective"); rc_json_number(j, e->status == RC_OK ? e->objective : NAN);
    rc_json_key(j, "constraints");
    rc_json_begin_array(j, true);
    for (int i = 0; i < p->n_constraints; i++) rc_json_number(j, e->status == RC_OK ? e->con_value[i] : NAN);
    rc_json_end_array(j);
    rc_json_key(j, "violation"); rc_json_number(j, e->violation);
    rc_json_end_object(j);
}

static void write_optimum_json(FILE *f, const rc_opt_problem *p, const rc_mission *ms, const rc_opt_result *res)
{
    rc_json j;
    rc_json_init(&j, f);
    rc_json_begin_object(&j);
    rc_json_key(&j, "tool"); rc_json_string(&j, "ridecomfort " RC_VERSION);
    rc_json_key(&j, "objective"); rc_json_string(&j, p->objective);
    rc_json_key(&j, "objective_mission");
    if (p->objective_mission >= 0) rc_json_string(&j, ms[p->objective_mission].name);
    else rc_json_number(&j, NAN);
    rc_json_key(&j, "parameters");
    rc_json_begin_array(&j, false);
    for (int i = 0; i < p->n_params; i++) {
        rc_json_begin_object(&j);
        rc_json_key(&j, "path"); rc_json_string(&j, p->param[i].path);
        rc_json_key(&j, "lo"); rc_json_number(&j, p->param[i].lo);
        rc_json_key(&j, "hi"); rc_json_number(&j, p->param[i].hi);
        rc_json_end_object(&j);
    }
    rc_json_end_array(&j);
    rc_json_key(&j, "constraints");
    rc_json_begin_array(&j, false);
    for (int i = 0; i < p->n_constraints; i++) {
        rc_json_begin_object(&j);
        rc_json_key(&j, "result"); rc_json_string(&j, p->con[i].result);
        rc_json_key(&j, "mission");
        if (p->con[i].mission >= 0) rc_json_string(&j, ms[p->con[i].mission].name);
        else rc_json_number(&j, NAN);
        rc_json_key(&j, "op"); rc_json_string(&j, p->con[i].op == RC_CON_LE ? "<=" : ">=");
        rc_json_key(&j, "bound"); rc_json_number(&j, p->con[i].bound);
        rc_json_end_object(&j);
    }
    rc_json_end_array(&j);
    json_eval(&j, "start", p, &res->start);
    json_eval(&j, "optimum", p, &res->best);
    rc_json_key(&j, "iterations"); rc_json_number(&j, res->iterations);
    rc_json_key(&j, "restarts"); rc_json_number(&j, res->restarts);
    rc_json_key(&j, "searches"); rc_json_number(&j, res->searches);
    rc_json_key(&j, "scan_designs"); rc_json_number(&j, res->scanned);
    rc_json_key(&j, "evaluations"); rc_json_number(&j, res->evaluations);
    rc_json_key(&j, "converged"); rc_json_bool(&j, res->converged);
    rc_json_end_object(&j);
    rc_json_finish(&j);
}

typedef struct {
    const optimize_options *o;
    const rc_vehicle_source *src;
    const rc_vehicle *v;
    const rc_opt_problem *p;
    const rc_mission *ms;
    const rc_opt_result *res;
    const path_log *log;
} outputs;

static int write_text(const char *dir, const char *name, const outputs *w, int which)
{
    rc_outfile of;
    if (rc_out_open(&of, dir, name) != 0) {
        fprintf(stderr, "ridecomfort: error: cannot create %s/%s\n", dir, name);
        return RC_EXIT_FAIL;
    }
    if (which == 0) write_optimum_yaml(of.f, dir, w->o, w->src, w->v, w->p, w->ms, w->res);
    else if (which == 1) write_optimum_json(of.f, w->p, w->ms, w->res);
    else write_path_csv(of.f, w->p, w->log);
    if (rc_out_commit(&of) != 0) {
        fprintf(stderr, "ridecomfort: error: cannot write %s/%s\n", dir, name);
        return RC_EXIT_FAIL;
    }
    return RC_EXIT_OK;
}

/* Everything into dir, the staging tree of the output directory. */
static int write_outputs(const outputs *w, const char *dir)
{
    static const char *const names[3] = { "optimum.yaml", "optimum.json", "path.csv" };
    for (int i = 0; i < 3; i++) {
        int rc = write_text(dir, names[i], w, i);
        if (rc) return rc;
    }
    rc_figure *f = convergence_figure(w->p, w->log);
    if (!f || !rc_figure_ok(f) || rc_figure_write(f, dir, w->o->dpi) != 0) {
        bool nomem = !f || !rc_figure_ok(f) || rc_out_last_status() == RC_ERR_NOMEM;
        if (nomem) fprintf(stderr, "ridecomfort: error: out of memory\n");
        else fprintf(stderr, "ridecomfort: error: cannot write %s/convergence.*\n", w->o->dir); /* not the staging tree */
        rc_figure_destroy(f);
        return RC_EXIT_FAIL;
    }
    rc_figure_destroy(f);
    /* the compare sheet of the optimum against the input, through the written variant file */
    rc_cli_compare_job job = { .n_files = 2, .n_vehicles = 2, .thresholds = NULL, .date = w->o->date, .speed = w->o->speed,
                               .dpi = w->o->dpi, .allow_large = true /* in the estimate of optimize */ };
    char optimum[4200], cdir[4200], shown[4200];
    snprintf(optimum, sizeof optimum, "%s/optimum.yaml", dir);
    snprintf(shown, sizeof shown, "%s/optimum.yaml", w->o->dir);
    snprintf(cdir, sizeof cdir, "%s/compare", dir);
    job.files[0] = w->o->vehicle;
    job.files[1] = optimum;
    job.names[1] = shown;    /* where the file will be, not the staging tree */
    job.inside = true;
    job.dir = cdir;
    job.n_missions = w->o->n_missions;
    for (int k = 0; k < w->o->n_missions; k++) job.missions[k] = w->o->missions[k];
    return rc_cli_compare_run(&job);
}

/* ---- the command ---- */

/* Whether every result of p is one the design engine computes. */
static bool engine_problem(const rc_opt_problem *p)
{
    bool ok = rc_opt_engine_result(p->objective);
    for (int i = 0; i < p->n_constraints; i++) ok &= rc_opt_engine_result(p->con[i].result);
    return ok;
}

/* Designs of one local search at most: each simplex run starts with at most N + 1 designs,
 * each iteration takes at most N + 2 (reflection, expansion or contraction, and a shrink of
 * N); with two or more parameters a boundary search may follow each run: N designs for its
 * set-up and up to 12 per point of its simplex (the projection), so 12 (N + 1) to start a
 * run and 12 (N + 2) an iteration. A round takes at least one iteration, and each round has at
 * most three runs that take none (the last round's, its boundary search's first and the one
 * cut short by the limit): at most 3 (iterations + 1) runs. */
static double search_designs(double n, double it)
{
    if (n < 2) return (n + 1) * (it + 1) + it * (n + 2);
    return 3 * (it + 1) * (12 * (n + 1) + n) + it * 12 * (n + 2);
}

/* The work estimate before the search: the start, and at most --max-evaluations designs or,
 * if fewer, the scan and 1 + --starts local searches of search_designs, each through the
 * design engine or a full analysis, and the two analyses of the compare sheet. */
static int check_work(const optimize_options *o, const rc_mission *ms, const rc_opt_problem *p, const rc_vehicle *base)
{
    double n = p->n_params, it = o->max_iterations, scan = o->starts ? rc_opt_scan_size(p->n_params) : 0;
    double designs = 1 + fmin((double)o->max_evaluations, scan + (1 + o->starts) * search_designs(n, it));
    bool engine = engine_problem(p);
    rc_analysis_options opt = rc_analysis_defaults();
    opt.frf_speed = o->speed;
    opt.n_speeds = 0;
    return rc_cli_check_work("optimize", ms, o->n_missions, &opt, engine ? 2 : 2 + designs, 2, engine ? designs : 0,
                             base->wheelbase, o->allow_large);
}

/* The design x did not trim: the hint at the modal speed or the first
 * mission mean speed at which a check applies, a key --vary sets named by
 * its override (path=value). */
static void trim_hint(const optimize_options *o, const rc_vehicle_source *src, const rc_mission *ms,
                      const rc_opt_problem *p, const double *x)
{
    rc_override ov[RC_OPT_MAX_PARAMS];
    for (int i = 0; i < p->n_params; i++) ov[i] = (rc_override){ p->param[i].path, x[i], "--vary", 0, 0 };
    static rc_vehicle v;
    rc_diag_list d = { 0 };
    rc_status st = rc_vehicle_source_apply(src, ov, p->n_params, &v, &d);
    rc_diag_list_clear(&d);
    if (st != RC_OK) return;
    bool done = rc_cli_trim_hint_design(o->vehicle, &v, o->speed, ov, p->n_params);
    for (int k = 0; k < o->n_missions && !done; k++)
        done = rc_cli_trim_hint_design(o->vehicle, &v, rc_speed_mean(&ms[k].speed), ov, p->n_params);
}

static int search(const optimize_options *o, const rc_vehicle_source *src, const rc_mission *ms, const rc_opt_problem *p,
                  rc_opt_result *res, path_log *log)
{
    rc_opt_context ctx = { .source = src, .missions = ms, .n_missions = o->n_missions,
                           .analysis = rc_analysis_defaults() };
    ctx.analysis.frf_speed = o->speed;
    ctx.analysis.n_speeds = 0;
    ctx.need_sag = !strncmp(p->objective, "static_sag.", 11);
    for (int i = 0; i < p->n_constraints; i++) ctx.need_sag |= !strncmp(p->con[i].result, "static_sag.", 11);
    /* the design engine of sweeps when it has every result asked for */
    rc_study *study = NULL;
    rc_study_workspace *ws = NULL;
    rc_study_options so = rc_study_defaults();
    so.frf_speed = o->speed;
    char why[300];
    rc_status se = rc_study_create(src, ms, o->n_missions, &so, &study, why, sizeof why);
    if (se == RC_OK) se = rc_study_workspace_create(study, &ws);
    if (se == RC_OK) {
        ctx.study = study;
        ctx.ws = ws;
    } else if (se == RC_ERR_NOMEM) { /* any other failure: every design by a full analysis */
        rc_study_destroy(study);
        fprintf(stderr, "ridecomfort: error: %s\n", rc_status_str(se));
        return RC_EXIT_FAIL;
    }
    rc_cli_info("designs evaluated by %s", ctx.study && rc_opt_engine_result(p->objective) ? "the sweep engine (if every "
                "constraint's result is one of it)" : "a full analysis");
    double x0[RC_OPT_MAX_PARAMS];
    start_point(src, p, x0);
    rc_diag_list d = { 0 };
    log->progress = rc_cli_show_progress();
    log->objective = p->objective;
    rc_status st = rc_optimize(&ctx, p, x0, res, record, log, &d);
    if (log->progress) fputc('\n', stderr);
    rc_study_workspace_destroy(ws);
    rc_study_destroy(study);
    if (st != RC_OK) rc_cli_print_diags(&d);
    rc_diag_list_clear(&d);
    if (st != RC_OK || log->nomem) {
        if (st == RC_OK || st == RC_ERR_NOMEM) fprintf(stderr, "ridecomfort: error: %s\n", rc_status_str(RC_ERR_NOMEM));
        return st == RC_ERR_INPUT ? RC_EXIT_INPUT : RC_EXIT_FAIL;
    }
    if (res->start.status == RC_ERR_INPUT) {
        char names[1200];
        snprintf(names, sizeof names, "%s", p->objective);
        for (int i = 0; i < p->n_constraints; i++)
            snprintf(names + strlen(names), sizeof names - strlen(names), ", %s", p->con[i].result);
        fprintf(stderr, "ridecomfort optimize: error: --minimize/--constraint: expected results of %s, found one of "
                "%s naming a mode or comfort point the design lacks\n", o->vehicle, names);
        return RC_EXIT_INPUT;
    }
    if (res->best.status != RC_OK || res->best.violation > 0) {
        fprintf(stderr, "ridecomfort optimize: error: no feasible design found in %d designs (best: %s, relative "
                "violation %.3g)\n", res->evaluations, status_text(&res->best), res->best.violation);
        if (res->best.status == RC_ERR_NO_TRIM) trim_hint(o, src, ms, p, res->best.x);
        return RC_EXIT_NUMERIC;
    }
    rc_cli_note("%s: %.6g at the start, %.6g at the optimum; %d local searches, %d iterations, %d restarts, %d designs%s",
                p->objective, res->start.objective, res->best.objective, res->searches, res->iterations, res->restarts,
                res->evaluations,
                res->converged ? "" : " (iteration or evaluation limit reached)");
    return RC_EXIT_OK;
}

int rc_cli_optimize(int argc, char **argv)
{
    optimize_options o;
    int rc = parse(argc, argv, &o);
    if (rc) return rc == RC_CLI_HELP ? RC_EXIT_OK : rc;
    rc_vehicle_source *src = NULL;
    rc_diag_list d = { 0 };
    rc_mission ms[MAX_MISSIONS];
    rc = rc_cli_load_failed(o.vehicle, rc_vehicle_source_load(o.vehicle, &src, &d), &d);
    rc_diag_list_clear(&d);
    int em = load_missions(&o, ms);
    if (em == RC_EXIT_FAIL || (em && !rc)) rc = em;
    rc_opt_problem p;
    if (!rc) rc = build_problem(&o, src, ms, &p);
    rc_vehicle base;
    if (!rc) rc = rc_cli_load_failed(o.vehicle, rc_vehicle_source_apply(src, NULL, 0, &base, &d), &d);
    rc_diag_list_clear(&d);
    char date[16];
    if (!rc) rc = check_work(&o, ms, &p, &base);
    if (!rc) rc = rc_cli_date("optimize", o.date, NULL, o.vehicle, date);
    o.date = date;
    rc_opt_result res;
    path_log log = { 0 };
    /* locked before the search: a second run on DIR fails at once */
    rc_outdir *od = NULL;
    if (!rc && !(rc = rc_cli_outdir_begin(o.dir, &od))) {
        rc = search(&o, src, ms, &p, &res, &log);
        outputs w = { &o, src, &base, &p, ms, &res, &log };
        if (!rc) rc = write_outputs(&w, rc_outdir_path(od));
        rc = rc_cli_outdir_end(od, rc);
    }
    free(log.e);
    rc_vehicle_source_destroy(src);
    return rc;
}
