/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `ridecomfort report`: analysis, report.pdf, figures and results.json. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "cli.h"
#include "output.h"
#include "rc_version.h"
#include "results_io.h"
#include "study_figures.h"
#include "ridecomfort/report.h"

#define MAX_MISSIONS 16

static void add_speed(rc_analysis_options *o, double v)
{
    for (int i = 0; i < o->n_speeds; i++)
        if (fabs(o->speeds[i] - v) < 1e-9) return;
    if (o->n_speeds < RC_MAX_SPEEDS) o->speeds[o->n_speeds++] = v;
}

typedef struct {
    const char *vehicle, *frf, *tpl_path, *dir, *date;
    const char *missions[MAX_MISSIONS];
    int n_missions;
    double dpi;
    int frames;
    bool no_anim;
    bool allow_large;
} report_options;

static int parse(int argc, char **argv, report_options *o)
{
    *o = (report_options){ .tpl_path = rc_cli_default_template(), .dpi = 150, .frames = 48 };
    const rc_cli_option opts[] = {
        { .name = "mission", .type = RC_OPT_STRINGS, .to.str = o->missions, .metavar = "M.yaml",
          .def = "the template's", .help = "mission file", .cap = MAX_MISSIONS, .n = &o->n_missions },
        { .name = "frf", .type = RC_OPT_CUSTOM, .to.custom = &o->frf, .parse = rc_cli_one_rig_test, .metavar = "TEST.yaml",
          .help = "report of a rig test's measured FRFs instead of a vehicle model (no vehicle, modes, "
                  "sensitivity or animation sections)" },
        { .name = "template", .type = RC_OPT_STRING, .to.str = &o->tpl_path, .metavar = "T.yaml",
          .def = rc_cli_default_template(), .help = "report template" },
        { .name = "output", .short_name = 'o', .type = RC_OPT_STRING, .to.str = &o->dir, .metavar = "DIR",
          .help = "output directory (created)" },
        { .name = "date", .type = RC_OPT_STRING, .to.str = &o->date, .metavar = "YYYY-MM-DD",
          .def = "the template's, SOURCE_DATE_EPOCH, or the vehicle file's modification date",
          .help = "report date" },
        { .name = "dpi", .type = RC_OPT_NUMBER, .to.num = &o->dpi, .metavar = "N", .unit = "pixels per inch",
          .def = "150", .help = "PNG resolution of the figures", .min = 0, .max = 1200 },
        { .name = "no-animations", .type = RC_OPT_FLAG, .to.flag = &o->no_anim,
          .help = "leave out the animation sections (no OSMesa rendering)" },
        { .name = "frames", .type = RC_OPT_INT, .to.i = &o->frames, .metavar = "N", .def = "48",
          .help = "frames per mode animation loop", .min = 8, .max = 480 },
        { .name = "allow-large", .type = RC_OPT_FLAG, .to.flag = &o->allow_large,
          .help = "run even when the work estimate is beyond the limit (see README)" },
    };
    const rc_cli_command c = {
        "report", "VEHICLE.yaml | --frf TEST.yaml  [--mission M.yaml ...] [--template T.yaml] -o DIR [OPTIONS]",
        "Design-review report laid out from a template: DIR/report.pdf, every figure in\n"
        "DIR/figures/ as PDF, SVG, PNG and CSV, DIR/results.json and, for a template with\n"
        "an animations section, DIR/modes/<mode>.gif. Progress is shown on a terminal.",
        opts, RC_CLI_COUNT(opts), 0, 1, NULL,
    };
    int rc = rc_cli_parse(&c, argc, argv, &o->vehicle);
    if (!rc && (!o->dir || !o->vehicle == !o->frf)) {
        fprintf(stderr, "ridecomfort report: error: expected a vehicle file or --frf TEST.yaml (not both) and -o DIR (see --help)\n");
        rc = RC_EXIT_INPUT;
    }
    return rc;
}

/* The inputs of a report: a vehicle or a rig test, the template, the missions
 * (the template's without --mission) and the date. Static: the vehicle and the
 * test are large and the command runs once. */
typedef struct {
    rc_vehicle v;
    rc_rig_test test;
    rc_template tpl;
    rc_mission ms[MAX_MISSIONS];
    int n_missions;
    const char *vehicle_file; /* the vehicle file, or the rig test's */
    char date[16];
} report_inputs;

static int load_inputs(report_options *o, report_inputs *in)
{
    int rc;
    in->vehicle_file = o->frf ? o->frf : o->vehicle;
    rc = rc_cli_load_source(o->vehicle, o->frf, " (rig test)", &in->v, &in->test);
    rc_diag_list d = { 0 };
    int bad = rc;
    int e = rc_cli_load_failed(o->tpl_path, rc_config_load_template(o->tpl_path, &in->tpl, &d), &d);
    if (e > bad) bad = e;
    rc_diag_list_clear(&d);
    if (bad) return bad;
    if (o->n_missions == 0) {
        for (int k = 0; k < in->tpl.n_missions; k++) o->missions[o->n_missions++] = in->tpl.missions[k];
        if (o->n_missions == 0) {
            fprintf(stderr, "ridecomfort report: error: %s lists no missions: give --mission\n", o->tpl_path);
            return RC_EXIT_INPUT;
        }
    }
    in->n_missions = o->n_missions;
    if ((bad = rc_cli_load_missions(o->missions, &in->n_missions, MAX_MISSIONS, in->ms))) return bad;
    return rc_cli_date("report", o->date, in->tpl.date, in->vehicle_file, in->date);
}

/* The analysis the template's sections need: their speeds, the Nyquist
 * section's frequency and speed; *designs, the sensitivity maps' designs. */
static rc_analysis_options template_analysis(const rc_template *tpl, double *designs)
{
    rc_analysis_options opt = rc_analysis_defaults();
    opt.frf_speed = tpl->frf_speed;
    opt.n_speeds = 0;
    *designs = 0;
    for (int i = 0; i < tpl->n_sections; i++) {
        const rc_section *s = &tpl->sections[i];
        for (int k = 0; k < s->n_speeds; k++) add_speed(&opt, s->speeds[k]);
        if (s->type == RC_SEC_FIGURE && s->figure == RC_FIG_NYQUIST) {
            opt.nyquist_freq = s->nyquist_freq;
            opt.nyquist_speed = s->speed;
        }
        if (s->type == RC_SEC_FIGURE && s->figure == RC_FIG_SENSITIVITY)
            *designs += 2.0 * s->grid * s->grid; /* two maps of grid x grid designs */
    }
    if (opt.n_speeds == 0) add_speed(&opt, opt.frf_speed);
    return opt;
}

/* Every sweep figure's `set:` against the vehicle file (errors at the
 * template's marks, before any work); their designs are added to *designs. */
static int check_sweeps(const report_options *o, const report_inputs *in, double *designs)
{
    if (o->frf) return RC_EXIT_OK;
    double n = 0;
    rc_diag_list d = { 0 };
    rc_status st = rc_report_check_sweeps(&in->tpl, in->vehicle_file, in->ms, in->n_missions, &n, &d);
    if (st == RC_ERR_NOMEM) fprintf(stderr, "ridecomfort: error: %s\n", rc_status_str(st));
    else if (st != RC_OK) rc_cli_print_diags(&d);
    rc_diag_list_clear(&d);
    *designs += n;
    return st == RC_OK ? RC_EXIT_OK : st == RC_ERR_NOMEM ? RC_EXIT_FAIL : RC_EXIT_INPUT;
}

static int exit_status(rc_status st)
{
    return st == RC_ERR_INPUT ? RC_EXIT_INPUT
         : st == RC_ERR_IO || st == RC_ERR_NOMEM || st == RC_ERR_GL ? RC_EXIT_FAIL : RC_EXIT_NUMERIC;
}

/* report.pdf, the figures and results.json into the staging directory. */
static int write_report(const report_options *o, const report_inputs *in, const rc_model *m,
                        const rc_results *r, const char *stage)
{
    char why[400];
    rc_report_input ri = { &in->v, in->vehicle_file, m, &in->tpl, r, in->date, o->dpi, !o->no_anim,
                           rc_cli_show_progress() ? rc_cli_progress : NULL, rc_cli_library_note, NULL,
                           o->frames };
    rc_status st = rc_report_write(&ri, stage, why, sizeof why);
    if (st != RC_OK) {
        rc_cli_status_error(st, why);
        return exit_status(st);
    }
    if (rc_cli_write_results_json(stage, &in->v, r)) {
        char what[4200];
        snprintf(what, sizeof what, "cannot write %s/results.json", o->dir);
        rc_cli_write_error(what);
        return RC_EXIT_FAIL;
    }
    return RC_EXIT_OK;
}

/* Analysis and report in the locked output directory (swapped in when complete). */
static int analyze_and_write(const report_options *o, const report_inputs *in, const rc_analysis_options *opt)
{
    rc_outdir *od;
    int rc = rc_cli_outdir_begin(o->dir, &od);
    if (rc) return rc;
    rc_model *m = NULL;
    if (!o->frf && rc_model_create(&in->v, &m) != RC_OK) {
        fprintf(stderr, "ridecomfort: error: %s\n", rc_status_str(RC_ERR_NOMEM));
        return rc_cli_outdir_end(od, RC_EXIT_FAIL);
    }
    rc_results *r;
    rc_frf_source src = { m, o->frf ? &in->test : NULL };
    if ((rc = rc_cli_analysis(&src, o->vehicle, &in->v, in->ms, in->n_missions, opt, &r))) {
        rc_model_destroy(m);
        return rc_cli_outdir_end(od, rc);
    }
    rc = rc_cli_outdir_end(od, write_report(o, in, m, r, rc_outdir_path(od)));
    rc_results_destroy(r);
    rc_model_destroy(m);
    return rc;
}

int rc_cli_report(int argc, char **argv)
{
    report_options o;
    int rc = parse(argc, argv, &o);
    if (rc) return rc == RC_CLI_HELP ? RC_EXIT_OK : rc;
    static report_inputs in;
    if ((rc = load_inputs(&o, &in))) {
        rc_rig_test_free(&in.test);
        return rc;
    }
    double designs;
    rc_analysis_options opt = template_analysis(&in.tpl, &designs);
    /* the inputs are valid: lock the output directory before the work, so that
     * a second run on it fails at once; write into a staging directory that is
     * swapped in for dir when complete */
    rc = check_sweeps(&o, &in, &designs);
    if (!rc) rc = rc_cli_check_analysis("report", in.ms, in.n_missions, &opt, o.frf ? 0 : designs,
                               o.frf ? in.test.wheelbase : in.v.wheelbase, o.allow_large);
    if (!rc) rc = analyze_and_write(&o, &in, &opt);
    rc_rig_test_free(&in.test);
    return rc;
}
