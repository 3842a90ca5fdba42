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
    bool no_anim;
    bool allow_large;
} report_options;

static int parse(int argc, char **argv, report_options *o)
{
    *o = (report_options){ .tpl_path = rc_cli_default_template(), .dpi = 150 };
    const rc_cli_option opts[] = {
        { .name = "mission", .type = RC_OPT_STRINGS, .to.str = o->missions, .metavar = "M.yaml",
          .def = "the template's", .help = "mission file", .cap = MAX_MISSIONS, .n = &o->n_missions },
        { .name = "frf", .type = RC_OPT_STRING, .to.str = &o->frf, .metavar = "TEST.yaml",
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

int rc_cli_report(int argc, char **argv)
{
    report_options o;
    int rc = parse(argc, argv, &o);
    if (rc) return rc == RC_CLI_HELP ? RC_EXIT_OK : rc;
    const char *vehicle = o.vehicle, *tpl_path = o.tpl_path, *dir = o.dir, *date_opt = o.date;
    const char **mission_paths = o.missions;
    int n_missions = o.n_missions;
    double dpi = o.dpi;
    bool anim = !o.no_anim;
    static rc_vehicle v;
    static rc_rig_test test;
    if (o.frf) {
        rc_diag_list dt = { 0 };
        rc = rc_cli_load_failed(o.frf, rc_config_load_rig(o.frf, &test, &dt), &dt);
        rc_diag_list_clear(&dt);
        memset(&v, 0, sizeof v);
        snprintf(v.name, sizeof v.name, "%s (rig test)", test.name);
        vehicle = o.frf;
    } else rc = rc_cli_load_vehicle(vehicle, &v);
    static rc_template tpl;
    rc_diag_list d = { 0 };
    int bad = rc;
    int e = rc_cli_load_failed(tpl_path, rc_config_load_template(tpl_path, &tpl, &d), &d);
    if (e > bad) bad = e;
    rc_diag_list_clear(&d);
    if (bad) return bad;
    if (n_missions == 0) {
        for (int k = 0; k < tpl.n_missions; k++) mission_paths[n_missions++] = tpl.missions[k];
        if (n_missions == 0) {
            fprintf(stderr, "ridecomfort report: error: %s lists no missions: give --mission\n", tpl_path);
            return RC_EXIT_INPUT;
        }
    }
    rc_mission ms[MAX_MISSIONS];
    for (int k = 0; k < n_missions; k++) {
        e = rc_cli_load_failed(mission_paths[k], rc_config_load_mission(mission_paths[k], &ms[k], &d), &d);
        if (e > bad) bad = e;
        rc_diag_list_clear(&d);
    }
    if (bad) return bad;
    char date[16];
    if ((rc = rc_cli_date("report", date_opt, tpl.date, vehicle, date))) return rc;

    rc_analysis_options opt = rc_analysis_defaults();
    opt.frf_speed = tpl.frf_speed;
    opt.n_speeds = 0;
    for (int i = 0; i < tpl.n_sections; i++) {
        const rc_section *s = &tpl.sections[i];
        for (int k = 0; k < s->n_speeds; k++) add_speed(&opt, s->speeds[k]);
        if (s->type == RC_SEC_FIGURE && s->figure == RC_FIG_NYQUIST) {
            opt.nyquist_freq = s->nyquist_freq;
            opt.nyquist_speed = s->speed;
        }
    }
    if (opt.n_speeds == 0) add_speed(&opt, opt.frf_speed);
    double designs = 0; /* a sensitivity figure: two maps of grid x grid designs */
    for (int i = 0; i < tpl.n_sections; i++)
        if (tpl.sections[i].type == RC_SEC_FIGURE && tpl.sections[i].figure == RC_FIG_SENSITIVITY)
            designs += 2.0 * tpl.sections[i].grid * tpl.sections[i].grid;
    if ((rc = rc_cli_check_analysis("report", ms, n_missions, &opt, o.frf ? 0 : designs,
                                    o.frf ? test.wheelbase : v.wheelbase, o.allow_large))) {
        rc_rig_test_free(&test);
        return rc;
    }
    /* the inputs are valid: lock the output directory before the work, so that
     * a second run on it fails at once; write into a staging directory that is
     * swapped in for dir when complete */
    rc_outdir *od;
    if ((rc = rc_cli_outdir_begin(dir, &od))) { rc_rig_test_free(&test); return rc; }
    rc_model *m = NULL;
    if (!o.frf && rc_model_create(&v, &m) != RC_OK) {
        fprintf(stderr, "ridecomfort: error: %s\n", rc_status_str(RC_ERR_NOMEM));
        rc_rig_test_free(&test);
        return rc_cli_outdir_end(od, RC_EXIT_FAIL);
    }
    rc_results *r;
    char why[400];
    rc_frf_source src = { m, o.frf ? &test : NULL };
    rc_status st = rc_analyze_source(&src, ms, n_missions, &opt, &r, why, sizeof why);
    if (st != RC_OK) {
        fprintf(stderr, "ridecomfort: error: %s: %s: %s\n", v.name, rc_status_str(st), why);
        rc_model_destroy(m);
        rc_rig_test_free(&test);
        return rc_cli_outdir_end(od, st == RC_ERR_NOMEM ? RC_EXIT_FAIL : st == RC_ERR_INPUT ? RC_EXIT_INPUT : RC_EXIT_NUMERIC);
    }
    rc_cli_validity_notes(r);
    int exit_code = RC_EXIT_OK;
    const char *stage = rc_outdir_path(od);
    rc_report_input in = { &v, vehicle, m, &tpl, r, date, dpi, anim,
                           rc_cli_show_progress() ? rc_cli_progress : NULL, rc_cli_library_note, NULL };
    st = rc_report_write(&in, stage, why, sizeof why);
    if (st != RC_OK) {
        const char *reason = st == RC_ERR_IO ? rc_out_last_error() : "";
        fprintf(stderr, "ridecomfort: error: %s: %s%s%s\n", rc_status_str(st), why, reason[0] ? ": " : "", reason);
        exit_code = st == RC_ERR_INPUT ? RC_EXIT_INPUT
                  : st == RC_ERR_IO || st == RC_ERR_NOMEM || st == RC_ERR_GL ? RC_EXIT_FAIL : RC_EXIT_NUMERIC;
    } else {
        rc_outfile of;
        int wbad = rc_out_open(&of, stage, "results.json");
        if (!wbad) {
            if (rc_results_write_json(of.f, &v, r)) { rc_out_abort(&of); wbad = -1; }
            else wbad = rc_out_commit(&of);
        }
        if (wbad) {
            char what[4200];
            snprintf(what, sizeof what, "cannot write %s/results.json", dir);
            rc_cli_write_error(what);
            exit_code = RC_EXIT_FAIL;
        }
    }
    exit_code = rc_cli_outdir_end(od, exit_code);
    rc_results_destroy(r);
    rc_model_destroy(m);
    rc_rig_test_free(&test);
    return exit_code;
}
