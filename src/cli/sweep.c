/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `ridecomfort sweep`: a full factorial grid of parameter overrides, every
 * design through the analyze chain, rows streamed to DIR/sweep.csv; with
 * --shard K/N only one deterministic part (and DIR/shard.json). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "output.h"
#include "rc_version.h"
#include "sweep_io.h"

#define MAX_MISSIONS RC_STUDY_MAX_MISSIONS

typedef struct {
    const char *vehicle;
    const char *set[RC_STUDY_MAX_AXES];
    int n_set;
    const char *missions[MAX_MISSIONS];
    int n_missions;
    const char *dir;
    const char *shard;
    int jobs;
    bool allow_large;
    double speed, fmax, df;
} sweep_options;

/* PATH=LO:HI:N or PATH=v1,v2,...: the axis (values malloc'd). */
static int parse_set(const char *arg, char *origin, size_t no, char *path, size_t np, double **values, int *n)
{
    snprintf(origin, no, "--set %s", arg);
    char why[400];
    rc_status st = rc_study_axis_parse(arg, path, np, values, n, why, sizeof why);
    if (st == RC_ERR_NOMEM) {
        fprintf(stderr, "ridecomfort sweep: error: out of memory\n");
        return RC_EXIT_FAIL;
    }
    if (st != RC_OK) {
        fprintf(stderr, "ridecomfort sweep: error: %s: %s\n", origin, why);
        return RC_EXIT_INPUT;
    }
    return RC_EXIT_OK;
}

static int parse_shard(const char *s, int *k, int *n)
{
    *k = *n = 1;
    if (!s) return RC_EXIT_OK;
    char tail;
    if (sscanf(s, "%d/%d%c", k, n, &tail) != 2 || *n < 1 || *n > 1000000000 || *k < 1 || *k > *n) {
        fprintf(stderr, "ridecomfort sweep: error: --shard: expected K/N with 1 <= K <= N, found '%s'\n", s);
        return RC_EXIT_INPUT;
    }
    return RC_EXIT_OK;
}

static int parse(int argc, char **argv, sweep_options *o)
{
    memset(o, 0, sizeof *o);
    rc_study_options d = rc_study_defaults();
    o->speed = d.frf_speed;
    o->fmax = (d.grid.n - 1) * d.grid.df;
    o->df = d.grid.df;
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    o->jobs = cores > 0 && cores < 256 ? (int)cores : 1;
    const rc_cli_option opts[] = {
        { .name = "set", .type = RC_OPT_STRINGS, .to.str = o->set, .metavar = "PATH=LO:HI:N|PATH=v1,v2,...",
          .help = "a swept parameter: any numeric key of the vehicle file by its path "
                  "(suspension.front.damping, geometry.swingarm_pivot[1]); repeat for a full factorial grid",
          .cap = RC_STUDY_MAX_AXES, .n = &o->n_set },
        { .name = "mission", .type = RC_OPT_STRINGS, .to.str = o->missions, .metavar = "M.yaml",
          .def = "the paper's four (templates/design-review.yaml)", .help = "mission file", .cap = MAX_MISSIONS,
          .n = &o->n_missions },
        { .name = "output", .short_name = 'o', .type = RC_OPT_STRING, .to.str = &o->dir, .metavar = "DIR",
          .help = "output directory (created)" },
        { .name = "jobs", .short_name = 'j', .type = RC_OPT_INT, .to.i = &o->jobs, .metavar = "N",
          .def = "all cores", .help = "threads; the files do not depend on N", .min = 1, .max = 256 },
        { .name = "shard", .type = RC_OPT_STRING, .to.str = &o->shard, .metavar = "K/N",
          .help = "compute only shard K of N (contiguous designs) for `ridecomfort merge`" },
        { .name = "allow-large", .type = RC_OPT_FLAG, .to.flag = &o->allow_large,
          .help = "allow a grid of more than 1000000 designs, or more work than the limit (-v prints the estimate)" },
        { .name = "speed", .type = RC_OPT_NUMBER, .to.num = &o->speed, .metavar = "V", .unit = "m/s", .def = "20",
          .help = "speed of the modal columns", .min = RC_MIN_SPEED_MPS, .max = RC_MAX_SPEED_MPS },
        { .name = "fmax", .type = RC_OPT_NUMBER, .to.num = &o->fmax, .metavar = "F", .unit = "Hz", .def = "20",
          .help = "upper end of the frequency grid", .max = RC_MAX_FREQ_HZ },
        { .name = "df", .type = RC_OPT_NUMBER, .to.num = &o->df, .metavar = "D", .unit = "Hz", .def = "0.05",
          .help = "grid spacing" },
    };
    const rc_cli_command c = {
        "sweep", "VEHICLE.yaml --set PATH=LO:HI:N [--set ...] [--mission M.yaml ...] -o DIR [OPTIONS]",
        "Full factorial parameter sweep: DIR/sweep.csv (one row per design: parameter values,\n"
        "status, bounce/pitch/hop frequency and damping, per mission I, I0, Q, Q0 and adhesion\n"
        "indices), DIR/sweep.json (the sweep and a summary) and I0 figures in DIR/figures/.\n"
        "With --shard K/N: DIR/sweep.csv of that shard and DIR/shard.json, joined by merge.",
        opts, RC_CLI_COUNT(opts), 1, 1,
        "Exit status: 0 success (a design that fails is a row with its status), 2 invalid input,\n"
        "3 the base design fails, 1 other errors.",
    };
    int rc = rc_cli_parse(&c, argc, argv, &o->vehicle);
    if (rc) return rc;
    if (!o->n_set || !o->dir) {
        fprintf(stderr, "ridecomfort sweep: error: expected a vehicle, at least one --set and -o DIR (see --help)\n");
        return RC_EXIT_INPUT;
    }
    double steps = o->fmax / o->df;
    if (fabs(steps - floor(steps + 0.5)) > 1e-9 * steps || steps < 4 || steps > 200000) {
        fprintf(stderr, "ridecomfort sweep: error: --fmax/--df: expected a whole number of steps (4 to 200000), found %g\n", steps);
        return RC_EXIT_INPUT;
    }
    return RC_EXIT_OK;
}

/* The missions: given, or the default template's. */
static int load_missions(sweep_options *o, rc_mission *ms, char (*files)[1024])
{
    static rc_template tpl;
    rc_diag_list d = { 0 };
    if (o->n_missions == 0) {
        const char *tp = rc_cli_default_template();
        int e = rc_cli_load_failed(tp, rc_config_load_template(tp, &tpl, &d), &d);
        rc_diag_list_clear(&d);
        if (e) return e;
        for (int k = 0; k < tpl.n_missions && k < MAX_MISSIONS; k++) o->missions[o->n_missions++] = tpl.missions[k];
    }
    int bad = 0;
    for (int k = 0; k < o->n_missions; k++) {
        snprintf(files[k], 1024, "%s", o->missions[k]);
        int e = rc_cli_load_failed(o->missions[k], rc_config_load_mission(o->missions[k], &ms[k], &d), &d);
        if (e > bad) bad = e;
        rc_diag_list_clear(&d);
        if (!e && ms[k].freq_max > o->fmax + 1e-9) {
            fprintf(stderr, "ridecomfort sweep: error: %s: frequency_max %g Hz is beyond the grid (--fmax %g)\n",
                    o->missions[k], ms[k].freq_max, o->fmax);
            bad = RC_EXIT_INPUT;
        }
    }
    return bad;
}

typedef struct {
    FILE *f;
    const rc_sweep_meta *meta;
    const rc_study_grid *grid;
    double t0;
    bool bar;
    long no_trim, first_no_trim; /* designs that did not trim, the first of them (-1: none) */
} run_state;

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int on_row(void *user, long i, const rc_study_result *res)
{
    run_state *r = user;
    double x[RC_STUDY_MAX_AXES];
    for (int a = 0; a < r->meta->n_axes; a++) x[a] = rc_study_grid_value(r->grid, i, a);
    rc_sweep_csv_row(r->f, r->meta, i, x, res);
    if (res->status == RC_ERR_NO_TRIM && r->no_trim++ == 0) r->first_no_trim = i;
    return ferror(r->f) ? -1 : 0;
}

static void on_progress(void *user, long done, long total)
{
    run_state *r = user;
    if (!r->bar) return;
    double t = now() - r->t0, rate = t > 0 ? done / t : 0;
    fprintf(stderr, "\rsweep: %ld/%ld designs, %.0f designs/s, ETA %.0f s   ", done, total, rate,
            rate > 0 ? (total - done) / rate : 0);
    if (done >= total) fputc('\n', stderr);
    fflush(stderr);
}

/* The sweep's description: inputs by content, parameters, options; 0, -1
 * when an input cannot be read again, -2 when out of memory. */
static int describe(const sweep_options *o, const rc_vehicle_source *src, const rc_study *st, const rc_study_axis *ax,
                    const rc_mission *ms, char (*files)[1024], long designs, rc_sweep_meta *m)
{
    memset(m, 0, sizeof *m);
    snprintf(m->tool, sizeof m->tool, "ridecomfort %s", RC_VERSION);
    snprintf(m->vehicle, sizeof m->vehicle, "%s", o->vehicle);
    int nf = rc_vehicle_source_n_files(src);
    for (int i = 0; i < nf && i < RC_SWEEP_MAX_INPUTS; i++) {
        snprintf(m->input[i], sizeof m->input[i], "%s", rc_vehicle_source_file(src, i));
        if (rc_sweep_hash_file(m->input[i], m->input_hash[i]) != 0) return -1;
        m->n_inputs++;
    }
    m->n_missions = rc_study_n_missions(st);
    for (int k = 0; k < m->n_missions; k++) {
        snprintf(m->mission[k], sizeof m->mission[k], "%s", ms[k].name);
        snprintf(m->mission_file[k], sizeof m->mission_file[k], "%s", files[k]);
        if (rc_sweep_hash_file(files[k], m->mission_hash[k]) != 0) return -1;
        static char used[2][RC_MISSION_FILE_LEN]; /* the mission file and its speed log */
        int nu = rc_config_mission_files(files[k], used, 2);
        if (nu < 1) return nu == -2 ? -2 : -1;
        if (nu == 2) {
            snprintf(m->mission_log[k], sizeof m->mission_log[k], "%s", used[1]);
            if (rc_sweep_hash_file(used[1], m->mission_log_hash[k]) != 0) return -1;
        }
    }
    m->frf_speed = o->speed;
    m->fmax = o->fmax;
    m->df = o->df;
    for (int a = 0; a < o->n_set; a++) {
        snprintf(m->path[a], sizeof m->path[a], "%s", ax[a].path);
        m->n[a] = ax[a].n;
        if (!(m->values[a] = malloc((size_t)ax[a].n * sizeof *m->values[a]))) return -2;
        m->n_axes = a + 1;
        memcpy(m->values[a], ax[a].values, (size_t)ax[a].n * sizeof *m->values[a]);
        m->has_ref[a] = rc_vehicle_source_value(src, ax[a].path, &m->ref[a]);
        if (!rc_vehicle_source_unit(src, ax[a].path, m->unit[a], sizeof m->unit[a])) return -1;
    }
    m->designs = designs;
    rc_sweep_meta_identify(m);
    return 0;
}

/* Compute the designs and write DIR: sweep.csv, then shard.json or sweep.json
 * and figures; *rs says which designs did not trim. */
static int write_outputs(const sweep_options *o, const rc_study_grid *g, const rc_sweep_meta *m, int k, int n,
                         run_state *rs)
{
    long first, count;
    rc_study_shard_range(rc_study_grid_size(g), k, n, &first, &count);
    char *text = rc_sweep_meta_text(m);
    if (!text) return RC_EXIT_FAIL;
    rc_outdir *od = NULL;
    if (rc_cli_outdir_begin(o->dir, &od)) { free(text); return RC_EXIT_FAIL; }
    const char *dir = rc_outdir_path(od); /* staging: DIR changes only when all is written */
    rc_outfile csv;
    if (rc_out_open(&csv, dir, "sweep.csv") != 0) {
        fprintf(stderr, "ridecomfort sweep: error: cannot write in %s: %s\n", o->dir, rc_out_last_error());
        free(text);
        return rc_cli_outdir_end(od, RC_EXIT_FAIL);
    }
    rc_sweep_csv_header(csv.f, m);
    *rs = (run_state){ csv.f, m, g, now(), rc_cli_show_progress(), 0, -1 };
    rc_cli_info("sweep: %ld designs (%ld to %ld of %ld) on %d threads", count, first, first + count - 1,
                rc_study_grid_size(g), o->jobs);
    rc_status st = rc_study_grid_run(g, first, count, o->jobs, on_row, on_progress, rs);
    char why[600] = "";
    int bad = st != RC_OK || fflush(csv.f) != 0 || ferror(csv.f);
    if (bad) snprintf(why, sizeof why, "%s", st == RC_ERR_NOMEM ? "out of memory" : "cannot write sweep.csv");
    else if (o->shard) bad = rc_sweep_write_shard(dir, text, k, n, first, count) != 0;
    else bad = rc_sweep_finish(dir, csv.tmp, text, m, NULL, o->jobs, why, sizeof why) != 0;
    if (!bad) bad = rc_out_commit(&csv) != 0;
    else rc_out_abort(&csv);
    free(text);
    if (bad) fprintf(stderr, "ridecomfort sweep: error: %s: %s\n", o->dir, why[0] ? why : "cannot write the results");
    return rc_cli_outdir_end(od, bad ? RC_EXIT_FAIL : RC_EXIT_OK);
}

/* The work estimate of what a sweep does once, before it (the mission
 * weights on the frequency grid: the term that --fmax/--df and the missions'
 * quadrature make large); the designs themselves are bounded by the grid's
 * own limit (RC_STUDY_MAX_DESIGNS). */
static int check_work(const sweep_options *o, const rc_vehicle_source *src, const rc_mission *ms,
                      const rc_study_options *so)
{
    rc_vehicle v;
    rc_diag_list d = { 0 };
    rc_status st = rc_vehicle_source_apply(src, NULL, 0, &v, &d);
    rc_diag_list_clear(&d);
    if (st != RC_OK) { /* loaded and validated before: cannot fail but for memory */
        fprintf(stderr, "ridecomfort sweep: error: %s\n", rc_status_str(st));
        return rc_cli_exit_status(st);
    }
    rc_analysis_options opt = rc_analysis_defaults();
    opt.grid = so->grid;
    opt.frf_speed = so->frf_speed;
    opt.n_speeds = 0;
    return rc_cli_check_work("sweep", ms, o->n_missions, &opt, 1, 1, 0, v.wheelbase, o->allow_large);
}

/* A trim failure of the vehicle file with the overrides ov[0..n) (none: the
 * base design): the hint at the first of the modal speed and the missions'
 * mean speeds at which a check applies. */
static void trim_hint(const sweep_options *o, const rc_vehicle_source *src, const rc_override *ov, int n,
                      const rc_mission *ms)
{
    static rc_vehicle v;
    rc_diag_list d = { 0 };
    rc_status st = rc_vehicle_source_apply(src, ov, n, &v, &d);
    rc_diag_list_clear(&d);
    if (st != RC_OK) return;
    bool done = rc_cli_trim_hint_design(o->vehicle, &v, o->speed, ov, n);
    for (int k = 0; k < o->n_missions && !done; k++)
        done = rc_cli_trim_hint_design(o->vehicle, &v, rc_speed_mean(&ms[k].speed), ov, n);
}

/* After the sweep: how many designs did not trim, and the hint for the first. */
static void note_no_trim(const sweep_options *o, const rc_vehicle_source *src, const rc_study_axis *ax,
                         const rc_study_grid *g, const run_state *rs, const rc_mission *ms)
{
    if (rs->no_trim == 0 || rc_cli_verbosity < 0) return;
    rc_cli_note("%ld of %ld designs did not trim (status no_trim in sweep.csv); the first is design %ld:",
                rs->no_trim, rc_study_grid_size(g), rs->first_no_trim);
    rc_override ov[RC_STUDY_MAX_AXES];
    for (int a = 0; a < o->n_set; a++)
        ov[a] = (rc_override){ ax[a].path, rc_study_grid_value(g, rs->first_no_trim, a), ax[a].origin, 0, 0 };
    trim_hint(o, src, ov, o->n_set, ms);
}

static int run(sweep_options *o, rc_study_axis *ax)
{
    int k, n, rc;
    if ((rc = parse_shard(o->shard, &k, &n))) return rc;
    rc_diag_list d = { 0 };
    rc_vehicle_source *src = NULL;
    if ((rc = rc_cli_load_failed(o->vehicle, rc_vehicle_source_load(o->vehicle, &src, &d), &d))) {
        rc_diag_list_clear(&d);
        return rc;
    }
    static rc_mission ms[MAX_MISSIONS];
    static char files[MAX_MISSIONS][1024];
    rc_study *st = NULL;
    rc_study_grid *g = NULL;
    rc_sweep_meta meta = { 0 };
    if ((rc = load_missions(o, ms, files))) goto done;
    rc_study_options so = rc_study_defaults();
    so.frf_speed = o->speed;
    so.grid.n = (int)floor(o->fmax / o->df + 0.5) + 1;
    so.grid.df = o->df;
    so.jobs = o->jobs;
    if ((rc = check_work(o, src, ms, &so))) goto done;
    char why[300];
    rc_status s = rc_study_create(src, ms, o->n_missions, &so, &st, why, sizeof why);
    if (s != RC_OK) {
        fprintf(stderr, "ridecomfort sweep: error: %s: %s%s%s\n", o->vehicle, rc_status_str(s), why[0] ? ": " : "", why);
        if (s == RC_ERR_NO_TRIM) trim_hint(o, src, NULL, 0, ms);
        rc = rc_cli_exit_status(s);
        goto done;
    }
    if (!o->shard) rc_sweep_figures_prepare(); /* Fontconfig beside the grid's checks (one core) */
    s = rc_study_grid_create(st, src, ax, o->n_set, o->allow_large, &g, &d);
    if (s != RC_OK) {
        if (s == RC_ERR_NOMEM) fprintf(stderr, "ridecomfort sweep: error: out of memory\n");
        else rc_cli_print_diags(&d);
        rc = s == RC_ERR_NOMEM ? RC_EXIT_FAIL : RC_EXIT_INPUT;
        goto done;
    }
    int dr = describe(o, src, st, ax, ms, files, rc_study_grid_size(g), &meta);
    if (dr != 0) {
        fprintf(stderr, "ridecomfort sweep: error: %s\n",
                dr == -2 ? "out of memory" : "cannot read the inputs again to record their hashes");
        rc = RC_EXIT_FAIL;
        goto done;
    }
    run_state rs;
    rc = write_outputs(o, g, &meta, k, n, &rs);
    if (!rc) note_no_trim(o, src, ax, g, &rs, ms);
done:
    rc_sweep_figures_prepared();
    rc_sweep_meta_clear(&meta);
    rc_study_grid_destroy(g);
    rc_study_destroy(st);
    rc_vehicle_source_destroy(src);
    rc_diag_list_clear(&d);
    return rc;
}

int rc_cli_sweep(int argc, char **argv)
{
    sweep_options o;
    int rc = parse(argc, argv, &o);
    if (rc) return rc == RC_CLI_HELP ? RC_EXIT_OK : rc;
    rc_study_axis ax[RC_STUDY_MAX_AXES];
    static char origin[RC_STUDY_MAX_AXES][300], path[RC_STUDY_MAX_AXES][RC_MAX_PATH_LEN];
    double *values[RC_STUDY_MAX_AXES] = { 0 };
    int n_ok = 0;
    for (int a = 0; a < o.n_set && !rc; a++) {
        int nv = 0;
        rc = parse_set(o.set[a], origin[a], sizeof origin[a], path[a], sizeof path[a], &values[a], &nv);
        ax[a] = (rc_study_axis){ path[a], nv, values[a], origin[a], 0, 0 };
        n_ok = a + 1;
    }
    if (!rc) rc = run(&o, ax);
    for (int a = 0; a < n_ok; a++) free(values[a]);
    return rc;
}
