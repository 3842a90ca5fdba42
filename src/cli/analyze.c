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
    const char *missions[MAX_MISSIONS];
    int n_missions;
    const char *dir;
    rc_analysis_options opt;
} analyze_options;

static void usage(FILE *f)
{
    fputs("Usage: ridecomfort analyze VEHICLE.yaml --mission M.yaml [--mission ...] -o DIR\n"
          "  --speed V           linearisation speed of the reported FRF, m/s (20)\n"
          "  --speeds A,B,...    speeds of the correlated FRFs and PSDs, m/s (5,20,35)\n"
          "  --fmax F            upper end of the frequency grid, Hz (20)\n"
          "  --df D              grid spacing, Hz (0.05)\n"
          "  --nyquist F,V       marked frequency (Hz) and speed (m/s) of the Nyquist data (13.2,20)\n"
          "  --relinearize       also re-linearise at every quadrature speed and report the change\n", f);
}

static int parse_list(const char *opt, const char *text, double *out, int max, int *n)
{
    *n = 0;
    if (!text) {
        fprintf(stderr, "ridecomfort analyze: error: %s: expected a comma-separated list, found nothing\n", opt);
        return RC_EXIT_INPUT;
    }
    char buf[512];
    snprintf(buf, sizeof buf, "%s", text);
    for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
        if (*n >= max) {
            fprintf(stderr, "ridecomfort analyze: error: %s: expected at most %d values\n", opt, max);
            return RC_EXIT_INPUT;
        }
        if (rc_cli_parse_positive(opt, tok, &out[*n])) return RC_EXIT_INPUT;
        (*n)++;
    }
    if (*n == 0) {
        fprintf(stderr, "ridecomfort analyze: error: %s: expected values, found none\n", opt);
        return RC_EXIT_INPUT;
    }
    return RC_EXIT_OK;
}

static int parse(int argc, char **argv, analyze_options *o)
{
    memset(o, 0, sizeof *o);
    o->opt = rc_analysis_defaults();
    double fmax = 20, df = 0.05;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *val = i + 1 < argc ? argv[i + 1] : NULL;
        int rc = RC_EXIT_OK;
        if (!strcmp(a, "--mission")) {
            if (!val) { fprintf(stderr, "ridecomfort analyze: error: --mission: expected a file\n"); return RC_EXIT_INPUT; }
            if (o->n_missions >= MAX_MISSIONS) { fprintf(stderr, "ridecomfort analyze: error: at most %d missions\n", MAX_MISSIONS); return RC_EXIT_INPUT; }
            o->missions[o->n_missions++] = val;
            i++;
        } else if (!strcmp(a, "-o") || !strcmp(a, "--output")) {
            if (!val) { fprintf(stderr, "ridecomfort analyze: error: -o: expected a directory\n"); return RC_EXIT_INPUT; }
            o->dir = val;
            i++;
        } else if (!strcmp(a, "--speed")) {
            rc = rc_cli_parse_positive("--speed", val, &o->opt.frf_speed);
            i++;
        } else if (!strcmp(a, "--speeds")) {
            rc = parse_list("--speeds", val, o->opt.speeds, RC_MAX_SPEEDS, &o->opt.n_speeds);
            i++;
        } else if (!strcmp(a, "--fmax")) {
            rc = rc_cli_parse_positive("--fmax", val, &fmax);
            i++;
        } else if (!strcmp(a, "--df")) {
            rc = rc_cli_parse_positive("--df", val, &df);
            i++;
        } else if (!strcmp(a, "--nyquist")) {
            double v[2];
            int n;
            rc = parse_list("--nyquist", val, v, 2, &n);
            if (!rc && n != 2) { fprintf(stderr, "ridecomfort analyze: error: --nyquist: expected F,V\n"); rc = RC_EXIT_INPUT; }
            if (!rc) { o->opt.nyquist_freq = v[0]; o->opt.nyquist_speed = v[1]; }
            i++;
        } else if (!strcmp(a, "--relinearize")) {
            o->opt.relinearize = true;
        } else if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            usage(stdout);
            exit(0);
        } else if (a[0] == '-' && a[1]) {
            fprintf(stderr, "ridecomfort analyze: error: unknown option '%s'\n", a);
            return RC_EXIT_INPUT;
        } else if (!o->vehicle) {
            o->vehicle = a;
        } else {
            fprintf(stderr, "ridecomfort analyze: error: expected one vehicle file, found also '%s'\n", a);
            return RC_EXIT_INPUT;
        }
        if (rc) return rc;
    }
    if (!o->vehicle || !o->n_missions || !o->dir) {
        fprintf(stderr, "ridecomfort analyze: error: expected a vehicle, at least one --mission and -o DIR\n");
        usage(stderr);
        return RC_EXIT_INPUT;
    }
    double n = fmax / df;
    if (fabs(n - floor(n + 0.5)) > 1e-9 * n || n < 4 || n > 200000) {
        fprintf(stderr, "ridecomfort analyze: error: --fmax/--df: expected a whole number of steps (4 to 200000), found %g\n", n);
        return RC_EXIT_INPUT;
    }
    o->opt.grid.n = (int)floor(n + 0.5) + 1;
    o->opt.grid.df = df;
    return RC_EXIT_OK;
}

int rc_cli_analyze(int argc, char **argv)
{
    analyze_options o;
    int rc = parse(argc, argv, &o);
    if (rc) return rc;
    rc_vehicle v;
    if ((rc = rc_cli_load_vehicle(o.vehicle, &v))) return rc;
    rc_mission ms[MAX_MISSIONS];
    int bad = 0;
    for (int k = 0; k < o.n_missions; k++) {
        rc_diag_list d = { 0 };
        rc_status st = rc_config_load_mission(o.missions[k], &ms[k], &d);
        if (st != RC_OK) { rc_cli_print_diags(&d); bad = 1; }
        rc_diag_list_clear(&d);
    }
    if (bad) return RC_EXIT_INPUT;
    for (int k = 0; k < o.n_missions; k++)
        if (ms[k].freq_max > (o.opt.grid.n - 1) * o.opt.grid.df + 1e-9) {
            fprintf(stderr, "ridecomfort analyze: error: %s: frequency_max %g Hz is beyond the grid (--fmax %g)\n",
                    o.missions[k], ms[k].freq_max, (o.opt.grid.n - 1) * o.opt.grid.df);
            return RC_EXIT_INPUT;
        }
    rc_model *m;
    if (rc_model_create(&v, &m) != RC_OK) return RC_EXIT_FAIL;
    rc_results *r;
    char why[300];
    rc_status st = rc_analyze(m, ms, o.n_missions, &o.opt, &r, why, sizeof why);
    if (st != RC_OK) {
        fprintf(stderr, "ridecomfort: error: %s: %s: %s\n", v.name, rc_status_str(st), why);
        rc_model_destroy(m);
        return st == RC_ERR_NOMEM ? RC_EXIT_FAIL : RC_EXIT_NUMERIC;
    }
    int out_bad = rc_out_mkdirs(o.dir);
    rc_outfile of;
    if (!out_bad && rc_out_open(&of, o.dir, "results.json") == 0) {
        rc_results_write_json(of.f, &v, r);
        out_bad = rc_out_commit(&of);
    } else out_bad = -1;
    if (!out_bad) out_bad = rc_results_write_csv(o.dir, r);
    if (out_bad) fprintf(stderr, "ridecomfort: error: cannot write results in %s\n", o.dir);
    rc_results_destroy(r);
    rc_model_destroy(m);
    return out_bad ? RC_EXIT_FAIL : RC_EXIT_OK;
}
