/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `ridecomfort compare`: variants against a base design, with thresholds,
 * for a review (comparison.pdf) and for CI (comparison.json, .csv,
 * summary.md, junit.xml; exit status RC_EXIT_THRESHOLD when a limit fails). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "comparison.h"
#include "output.h"
#include "rc_version.h"
#include "ridecomfort/compare.h"

#define MAX_VARIANTS RC_CLI_MAX_VARIANTS
#define MAX_MISSIONS RC_CLI_MAX_MISSIONS

typedef rc_cli_compare_job compare_options;

/* One design being compared: its inputs, model and results. */
typedef struct {
    rc_vehicle vehicle;
    rc_flat_list flat;
    rc_model *model;
    rc_results *r;
    bool measured;                          /* a rig test: no model, no file differences */
    rc_rig_test test;
} loaded;

static int parse(int argc, char **argv, compare_options *o)
{
    *o = (compare_options){ .speed = 20, .dpi = 150 };
    char def_missions[4200];
    snprintf(def_missions, sizeof def_missions, "the four missions of %s", rc_cli_default_template());
    const rc_cli_option opts[] = {
        { .name = "mission", .type = RC_OPT_STRINGS, .to.str = o->missions, .metavar = "M.yaml",
          .def = def_missions, .help = "mission file",
          .cap = MAX_MISSIONS, .n = &o->n_missions },
        { .name = "thresholds", .type = RC_OPT_STRING, .to.str = &o->thresholds, .metavar = "T.yaml",
          .help = "limits on results (schema in vehicles/README.md); exit status 4 when one fails" },
        { .name = "output", .short_name = 'o', .type = RC_OPT_STRING, .to.str = &o->dir, .metavar = "DIR",
          .help = "output directory (created)" },
        { .name = "frf", .type = RC_OPT_STRINGS, .to.str = o->frf, .metavar = "TEST.yaml",
          .help = "a rig test's measured FRFs as a further variant (model against measurement)",
          .cap = MAX_VARIANTS, .n = &o->n_frf },
        { .name = "speed", .type = RC_OPT_NUMBER, .to.num = &o->speed, .metavar = "V", .unit = "m/s", .def = "20",
          .help = "speed of the modal table", .min = RC_MIN_SPEED_MPS, .max = RC_MAX_SPEED_MPS },
        { .name = "date", .type = RC_OPT_STRING, .to.str = &o->date, .metavar = "YYYY-MM-DD",
          .def = "SOURCE_DATE_EPOCH, or the base file's modification date", .help = "date of the sheet" },
        { .name = "dpi", .type = RC_OPT_NUMBER, .to.num = &o->dpi, .metavar = "N", .unit = "pixels per inch", .def = "150",
          .help = "PNG resolution of the figures",
          .min = 1, .max = 1200 },
        { .name = "allow-large", .type = RC_OPT_FLAG, .to.flag = &o->allow_large,
          .help = "allow more work than the limit (the estimate of every design's analysis; -v prints it)" },
    };
    const rc_cli_command c = {
        "compare", "BASE.yaml [VARIANT.yaml...] [--frf TEST.yaml ...] [--mission M.yaml ...] [--thresholds T.yaml] -o DIR",
        "Variants against a base design: DIR/comparison.pdf (keys that differ, modes, indices and\n"
        "their changes, overlays), comparison.json, comparison.csv, summary.md and junit.xml.",
        opts, RC_CLI_COUNT(opts), 1, MAX_VARIANTS + 1,
        "Exit status: 0 every threshold holds (or none given), 4 a threshold fails (all files\n"
        "are written), 2 invalid input (nothing written), 3 numerical failure, 1 other errors.\n",
    };
    int rc = rc_cli_parse(&c, argc, argv, o->files);
    if (rc) return rc;
    while (o->n_files < MAX_VARIANTS + 1 && o->files[o->n_files]) o->n_files++;
    o->n_vehicles = o->n_files;
    for (int k = 0; k < o->n_frf && o->n_files < MAX_VARIANTS + 1; k++) o->files[o->n_files++] = o->frf[k];
    if (o->n_files < 2 || o->n_vehicles + o->n_frf > MAX_VARIANTS + 1) {
        fprintf(stderr, "ridecomfort compare: error: expected a base and 1 to %d variants or --frf tests, found %d\n",
                MAX_VARIANTS, o->n_vehicles + o->n_frf - 1);
        return RC_EXIT_INPUT;
    }
    if (!o->dir) {
        fprintf(stderr, "ridecomfort compare: error: expected -o DIR (see --help)\n");
        return RC_EXIT_INPUT;
    }
    return RC_EXIT_OK;
}

/* Missions: the given ones, or the default template's. */
static int load_missions(compare_options *o, rc_mission *ms)
{
    int bad = rc_cli_load_missions(o->missions, &o->n_missions, MAX_MISSIONS, ms);
    if (bad) return bad;
    for (int k = 0; k < o->n_missions && !bad; k++)
        for (int j = 0; j < k; j++)
            if (!strcmp(ms[j].name, ms[k].name)) {
                fprintf(stderr, "ridecomfort compare: error: %s: expected missions with distinct names, found '%s' "
                        "twice\n", o->missions[k], ms[k].name);
                bad = 1;
            }
    return bad ? RC_EXIT_INPUT : RC_EXIT_OK;
}

/* Every input file, all problems reported before stopping. */
static int load_inputs(compare_options *o, loaded *ds, rc_mission *ms, rc_thresholds *th)
{
    int bad = 0;
    for (int i = 0; i < o->n_files; i++) {
        rc_diag_list d = { 0 };
        int e;
        const char *shown = o->names[i] ? o->names[i] : o->files[i]; /* optimize's variant: not its staging path */
        if (i >= o->n_vehicles) {
            ds[i].measured = true;
            e = rc_cli_load_failed(shown, rc_config_load_rig(o->files[i], &ds[i].test, &d), &d);
            if (e > bad) bad = e;
            snprintf(ds[i].vehicle.name, sizeof ds[i].vehicle.name, "%s (rig test)", ds[i].test.name);
        } else if ((e = rc_cli_load_failed(shown, rc_config_load_vehicle(o->files[i], &ds[i].vehicle, &d), &d))) {
            if (e > bad) bad = e;
        } else if ((e = rc_cli_load_failed(shown, rc_config_flatten(o->files[i], &ds[i].flat, &d), &d)) && e > bad)
            bad = e;
        rc_diag_list_clear(&d);
    }
    int em = load_missions(o, ms);
    if (em == RC_EXIT_FAIL || (em && !bad)) bad = em;
    if (o->thresholds) {
        rc_diag_list d = { 0 };
        int e = rc_cli_load_failed(o->thresholds, rc_config_load_thresholds(o->thresholds, th, &d), &d);
        if (e == RC_EXIT_FAIL || (e && !bad)) bad = e;
        rc_diag_list_clear(&d);
    }
    return bad == RC_EXIT_FAIL ? RC_EXIT_FAIL : bad ? RC_EXIT_INPUT : RC_EXIT_OK;
}

/* What each design's analysis computes: modes at the given speed, |H*| at each mission's mean speed. */
static rc_analysis_options analysis_options(const compare_options *o, const rc_mission *ms)
{
    rc_analysis_options opt = rc_analysis_defaults();
    opt.frf_speed = o->speed;
    opt.n_speeds = 0;
    for (int k = 0; k < o->n_missions; k++) {
        double V = rc_speed_mean(&ms[k].speed);
        bool seen = false;
        for (int s = 0; s < opt.n_speeds; s++) seen |= fabs(opt.speeds[s] - V) < 1e-9;
        if (!seen && opt.n_speeds < RC_MAX_SPEEDS) opt.speeds[opt.n_speeds++] = V;
    }
    return opt;
}

/* The work estimate of every design's analysis, before any (the longest wheelbase: most speed nodes). */
static int check_work(const compare_options *o, const loaded *ds, const rc_mission *ms)
{
    double p = 0;
    for (int i = 0; i < o->n_files; i++) p = fmax(p, ds[i].measured ? ds[i].test.wheelbase : ds[i].vehicle.wheelbase);
    rc_analysis_options opt = analysis_options(o, ms);
    return rc_cli_check_work("compare", ms, o->n_missions, &opt, o->n_files, o->n_files, 0, p, o->allow_large);
}

/* Analysis of one design (read from path): modes at the given speed, |H*| at
 * each mission's mean speed, static sag; a trim failure names its key. */
static int analyze_one(const compare_options *o, const char *path, loaded *d, const rc_mission *ms,
                       rc_cmp_design *out)
{
    rc_analysis_options opt = analysis_options(o, ms);
    rc_status sm = d->measured ? RC_OK : rc_model_create(&d->vehicle, &d->model);
    if (sm != RC_OK) {
        fprintf(stderr, "ridecomfort: error: %s: %s\n", d->vehicle.name, rc_status_str(sm));
        return RC_EXIT_FAIL;
    }
    char why[400];
    rc_frf_source src = { d->model, d->measured ? &d->test : NULL };
    rc_status st = rc_analyze_source(&src, ms, o->n_missions, &opt, &d->r, why, sizeof why);
    /* a rig test has no static sag (the rig does not measure it) */
    out->set.static_sag[0] = out->set.static_sag[1] = NAN;
    if (st == RC_OK && !d->measured) st = rc_static_sag(d->model, out->set.static_sag, why, sizeof why);
    if (st == RC_ERR_NOMEM) fprintf(stderr, "ridecomfort: error: %s: %s\n", d->vehicle.name, rc_status_str(st));
    else if (st != RC_OK) fprintf(stderr, "ridecomfort: error: %s: %s: %s\n", d->vehicle.name, rc_status_str(st), why);
    if (st == RC_ERR_NO_TRIM && !d->measured) rc_cli_trim_hint_analysis(path, &d->vehicle, &opt);
    if (st != RC_OK) return rc_cli_exit_status(st);
    out->vehicle = &d->vehicle;
    out->set.r = d->r;
    return RC_EXIT_OK;
}

/* Threshold names against every design (exit 2 before anything is written), then the checks. */
static int evaluate(const compare_options *o, const rc_thresholds *th, rc_cmp_design *cd, const loaded *ds)
{
    if (o->thresholds) {
        rc_result_set sets[MAX_VARIANTS + 1];
        for (int i = 0; i < o->n_files; i++) sets[i] = cd[i].set;
        rc_diag_list d = { 0 };
        rc_status st = rc_thresholds_validate(th, sets, o->n_files, &d);
        if (st != RC_OK) rc_cli_print_diags(&d);
        rc_diag_list_clear(&d);
        if (st != RC_OK) return RC_EXIT_INPUT;
    }
    for (int i = 1; i < o->n_files; i++) {
        rc_cmp_design *v = &cd[i];
        v->n_diff = ds[i].measured ? 0 : rc_flat_differences(&ds[0].flat, &ds[i].flat, v->diff, RC_CMP_MAX_DIFF);
        v->n_checks = o->thresholds ? rc_thresholds_check(th, &cd[0].set, &v->set, v->checks, RC_CMP_MAX_CHECKS) : 0;
        for (int k = 0; k < v->n_checks; k++) v->n_failed += !v->checks[k].pass;
    }
    return RC_EXIT_OK;
}

/* The files into dir (a staging tree, or the caller's own with job.inside). */
static int write_files(const char *dir, const rc_comparison *c)
{
    char why[4400];
    if (rc_out_mkdirs(dir) != 0) {
        rc_cli_write_error(dir);
        return RC_EXIT_FAIL;
    }
    if (rc_comparison_write_files(c, dir, why, sizeof why) != 0) {
        fprintf(stderr, "ridecomfort: error: %s\n", why);
        return RC_EXIT_FAIL;
    }
    rc_status st = rc_comparison_write_pdf(c, dir, why, sizeof why);
    if (st != RC_OK) {
        rc_cli_status_error(st, why);
        return RC_EXIT_FAIL;
    }
    return RC_EXIT_OK;
}

/* All or nothing: DIR is the previous result or the whole new one. */
static int write_all(const compare_options *o, const rc_comparison *c)
{
    if (o->inside) return write_files(o->dir, c);
    rc_outdir *od = NULL;
    int rc = rc_cli_outdir_begin(o->dir, &od);
    if (rc) return rc;
    return rc_cli_outdir_end(od, write_files(rc_outdir_path(od), c));
}

static void note_verdict(const rc_comparison *c)
{
    for (int v = 0; v < c->n_variants; v++) {
        const rc_cmp_design *d = &c->variants[v];
        if (!c->thresholds) rc_cli_note("%s: %zu keys differ from the base", d->file, d->n_diff);
        else rc_cli_note("%s: %d of %d checks failed", d->file, d->n_failed, d->n_checks);
    }
}

int rc_cli_compare(int argc, char **argv)
{
    compare_options o;
    int rc = parse(argc, argv, &o);
    if (rc) return rc == RC_CLI_HELP ? RC_EXIT_OK : rc;
    return rc_cli_compare_run(&o);
}

int rc_cli_compare_run(rc_cli_compare_job *job)
{
    compare_options o = *job;
    int rc = RC_EXIT_OK;
    loaded *ds = calloc((size_t)o.n_files, sizeof *ds);
    rc_cmp_design *cd = calloc((size_t)o.n_files, sizeof *cd);
    rc_thresholds th;
    rc_mission ms[MAX_MISSIONS];
    char date[16];
    if (!ds || !cd) {
        fprintf(stderr, "ridecomfort: error: %s\n", rc_status_str(RC_ERR_NOMEM));
        rc = RC_EXIT_FAIL;
    }
    if (!rc) rc = load_inputs(&o, ds, ms, &th);
    if (!rc) rc = check_work(&o, ds, ms);
    if (!rc) rc = rc_cli_date("compare", o.date, NULL, o.files[0], date);
    for (int i = 0; i < o.n_files && !rc; i++) {
        cd[i].file = o.names[i] ? o.names[i] : o.files[i];
        rc = analyze_one(&o, o.files[i], &ds[i], ms, &cd[i]);
    }
    if (!rc) rc = evaluate(&o, &th, cd, ds);
    rc_comparison c = { &cd[0], o.n_files - 1, cd + 1, o.thresholds ? &th : NULL, date, o.dpi };
    if (!rc) rc = write_all(&o, &c);
    if (!rc) {
        note_verdict(&c);
        if (rc_comparison_failures(&c)) rc = RC_EXIT_THRESHOLD;
    }
    for (int i = 0; ds && i < o.n_files; i++) {
        rc_results_destroy(ds[i].r);
        rc_model_destroy(ds[i].model);
        rc_flat_list_clear(&ds[i].flat);
        rc_rig_test_free(&ds[i].test);
    }
    free(ds);
    free(cd);
    return rc;
}
