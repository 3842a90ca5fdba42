/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `ridecomfort analyze`: results.json and one CSV per curve. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "json.h"
#include "output.h"
#include "rc_version.h"
#include "ridecomfort/analysis.h"
#include "results_io.h"

#define MAX_MISSIONS 32

typedef struct {
    const char *vehicle;
    const char *frf;           /* a rig test description instead of the vehicle */
    const char *missions[MAX_MISSIONS];
    int n_missions;
    const char *dir;
    rc_analysis_options opt;
    bool allow_large;
} analyze_options;

/* Checks that concern several options, after parsing: the grid, the Nyquist pair. */
static int check(analyze_options *o, double fmax, double df, const double nyq[2], int n_nyq)
{
    if ((!o->vehicle == !o->frf) || !o->n_missions || !o->dir) {
        fprintf(stderr, "ridecomfort analyze: error: expected a vehicle or --frf TEST.yaml (not both), at least one "
                "--mission and -o DIR (see --help)\n");
        return RC_EXIT_INPUT;
    }
    if (n_nyq == 1) {
        fprintf(stderr, "ridecomfort analyze: error: --nyquist: expected F,V\n");
        return RC_EXIT_INPUT;
    }
    if (n_nyq == 2) { o->opt.nyquist_freq = nyq[0]; o->opt.nyquist_speed = nyq[1]; }
    double n = fmax / df;
    if (fabs(n - floor(n + 0.5)) > 1e-9 * n || n < 4 || n > 200000) {
        fprintf(stderr, "ridecomfort analyze: error: --fmax/--df: expected a whole number of steps (4 to 200000), found %g\n", n);
        return RC_EXIT_INPUT;
    }
    o->opt.grid.n = (int)floor(n + 0.5) + 1;
    o->opt.grid.df = df;
    return RC_EXIT_OK;
}

static int parse(int argc, char **argv, analyze_options *o)
{
    memset(o, 0, sizeof *o);
    o->opt = rc_analysis_defaults();
    double fmax = 20, df = 0.05, nyq[2];
    int n_nyq = 0;
    const rc_cli_option opts[] = {
        { .name = "mission", .type = RC_OPT_STRINGS, .to.str = o->missions, .metavar = "M.yaml",
          .help = "mission file", .cap = MAX_MISSIONS, .n = &o->n_missions },
        { .name = "frf", .type = RC_OPT_CUSTOM, .to.custom = &o->frf, .parse = rc_cli_one_rig_test, .metavar = "TEST.yaml",
          .help = "measured FRFs of a rig test instead of a vehicle model (schema in vehicles/README.md)" },
        { .name = "output", .short_name = 'o', .type = RC_OPT_STRING, .to.str = &o->dir, .metavar = "DIR",
          .help = "output directory (created)" },
        { .name = "speed", .type = RC_OPT_NUMBER, .to.num = &o->opt.frf_speed, .metavar = "V", .unit = "m/s",
          .def = "20", .help = "linearisation speed of the reported FRF", .min = RC_MIN_SPEED_MPS,
          .max = RC_MAX_SPEED_MPS },
        { .name = "speeds", .type = RC_OPT_NUMBERS, .to.num = o->opt.speeds, .metavar = "A,B,...",
          .unit = "m/s", .def = "5,20,35", .help = "speeds of the correlated FRFs and PSDs",
          .cap = RC_MAX_SPEEDS, .n = &o->opt.n_speeds },
        { .name = "fmax", .type = RC_OPT_NUMBER, .to.num = &fmax, .metavar = "F", .unit = "Hz", .def = "20",
          .help = "upper end of the frequency grid", .max = RC_MAX_FREQ_HZ },
        { .name = "df", .type = RC_OPT_NUMBER, .to.num = &df, .metavar = "D", .unit = "Hz", .def = "0.05",
          .help = "grid spacing" },
        { .name = "nyquist", .type = RC_OPT_NUMBERS, .to.num = nyq, .metavar = "F,V", .unit = "Hz and m/s",
          .def = "13.2,20", .help = "marked frequency and speed of the Nyquist data", .cap = 2, .n = &n_nyq },
        { .name = "relinearize", .type = RC_OPT_FLAG, .to.flag = &o->opt.relinearize,
          .help = "also re-linearise at every quadrature speed and report the change" },
        { .name = "allow-large", .type = RC_OPT_FLAG, .to.flag = &o->allow_large,
          .help = "run even when the work estimate is beyond the limit (see README)" },
    };
    const rc_cli_command c = {
        "analyze", "VEHICLE.yaml | --frf TEST.yaml  --mission M.yaml [--mission ...] -o DIR [OPTIONS]",
        "FRFs, road and acceleration PSDs, mission means and comfort indices: DIR/results.json\n"
        "and one CSV per curve, written only when everything succeeded.",
        opts, RC_CLI_COUNT(opts), 0, 1, NULL,
    };
    int rc = rc_cli_parse(&c, argc, argv, &o->vehicle);
    return rc ? rc : check(o, fmax, df, nyq, n_nyq);
}

/* The missions (the worst load status wins), each within the frequency grid. */
static int load_missions(analyze_options *o, rc_mission *ms)
{
    int bad = rc_cli_load_missions(o->missions, &o->n_missions, MAX_MISSIONS, ms);
    double f_max = (o->opt.grid.n - 1) * o->opt.grid.df;
    for (int k = 0; k < o->n_missions && !bad; k++)
        if (ms[k].freq_max > f_max + 1e-9) {
            fprintf(stderr, "ridecomfort analyze: error: %s: frequency_max %g Hz is beyond the grid (--fmax %g)\n",
                    o->missions[k], ms[k].freq_max, f_max);
            bad = RC_EXIT_INPUT;
        }
    return bad;
}

/* results.json and one CSV per curve into the staging directory. */
static int write_results(const analyze_options *o, const rc_vehicle *v, const rc_results *r, const char *stage)
{
    if (!rc_cli_write_results_json(stage, v, r) && !rc_results_write_csv(stage, r)) return RC_EXIT_OK;
    char what[4200];
    snprintf(what, sizeof what, "cannot write results in %s", o->dir);
    rc_cli_write_error(what);
    return RC_EXIT_FAIL;
}

int rc_cli_analyze(int argc, char **argv)
{
    analyze_options o;
    int rc = parse(argc, argv, &o);
    if (rc) return rc == RC_CLI_HELP ? RC_EXIT_OK : rc;
    static rc_vehicle v;
    rc_rig_test test;
    memset(&test, 0, sizeof test);
    if ((rc = rc_cli_load_source(o.vehicle, o.frf, "", &v, &test))) return rc;
    rc_mission ms[MAX_MISSIONS];
    int bad = load_missions(&o, ms);
    rc_model *m = NULL;
    if (!bad) bad = rc_cli_check_analysis("analyze", ms, o.n_missions, &o.opt, 0, o.frf ? test.wheelbase : v.wheelbase, o.allow_large);
    if (!bad && !o.frf && rc_model_create(&v, &m) != RC_OK) {
        fprintf(stderr, "ridecomfort: error: %s\n", rc_status_str(RC_ERR_NOMEM));
        bad = RC_EXIT_FAIL;
    }
    /* the inputs are valid: lock the output directory before the work, so that
     * a second run on it fails at once; write into a staging directory that is
     * swapped in for o.dir when complete */
    rc_outdir *od = NULL;
    if (!bad) bad = rc_cli_outdir_begin(o.dir, &od);
    if (bad) { rc_model_destroy(m); rc_rig_test_free(&test); return bad; }
    rc_results *r;
    rc_frf_source src = { m, o.frf ? &test : NULL };
    bad = rc_cli_analysis(&src, o.vehicle, &v, ms, o.n_missions, &o.opt, &r);
    if (!bad) {
        if (r->measured && r->n_low_coherence)
            rc_cli_note("%s: coherence below %g at %d of %d frequencies (listed in results.json: measured.low_coherence_hz)",
                        test.name, r->coherence_min, r->n_low_coherence, r->n_f);
        bad = write_results(&o, &v, r, rc_outdir_path(od));
        rc_results_destroy(r);
    }
    rc_model_destroy(m);
    rc_rig_test_free(&test);
    return rc_cli_outdir_end(od, bad);
}
