/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `ridecomfort modes` and `ridecomfort linearize`. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "json.h"
#include "results_io.h"

typedef struct {
    const char *vehicle;
    double speed;
    bool json;
} options;

static int parse(int argc, char **argv, const char *cmd, int allow_json, options *o)
{
    o->vehicle = NULL;
    o->speed = 20.0;
    o->json = false;
    const rc_cli_option opts[] = {
        { .name = "speed", .type = RC_OPT_NUMBER, .to.num = &o->speed, .metavar = "V", .unit = "m/s",
          .def = "20", .help = "trim and linearisation speed", .min = RC_MIN_SPEED_MPS, .max = RC_MAX_SPEED_MPS },
        { .name = "json", .type = RC_OPT_FLAG, .to.flag = &o->json,
          .help = "the modes as JSON on stdout (name, frequency, damping, eigenvalue, energy, shape)" },
    };
    const rc_cli_command c = {
        cmd, allow_json ? "VEHICLE.yaml [--speed V] [--json]" : "VEHICLE.yaml [--speed V]",
        allow_json ? "The vehicle's modes at speed V: damped natural frequency, damping ratio, eigenvalue\n"
                     "(a table, or JSON with --json). Overdamped modes are listed as such."
                   : "Trim at speed V and the linear matrices M, C, K, C_road, K_road and output rows D,\n"
                     "as JSON on stdout.",
        opts, allow_json ? 2 : 1, 1, 1, NULL,
    };
    return rc_cli_parse(&c, argc, argv, &o->vehicle);
}

/* What both subcommands start from: the options, the vehicle, its trim and
 * linear model at the speed. Non-zero: stop with that status (RC_CLI_HELP
 * after --help), nothing left to free. */
typedef struct {
    options o;
    rc_vehicle v;
    rc_model *m;
    rc_trim t;
    rc_linear lin;
} linear_run;

static int start(int argc, char **argv, const char *cmd, int allow_json, linear_run *l)
{
    l->m = NULL;
    int rc = parse(argc, argv, cmd, allow_json, &l->o);
    if (!rc) rc = rc_cli_load_vehicle(l->o.vehicle, &l->v);
    if (!rc) rc = rc_cli_linear_model(l->o.vehicle, &l->v, l->o.speed, &l->m, &l->t, &l->lin);
    if (rc) rc_model_destroy(l->m);
    return rc;
}

static void write_modes_json(const rc_vehicle *v, double speed, const rc_modes *md)
{
    rc_json j;
    rc_json_init(&j, stdout);
    rc_json_begin_object(&j);
    rc_json_key(&j, "vehicle"); rc_json_string(&j, v->name);
    rc_results_json_provenance(&j);
    rc_json_key(&j, "speed_mps"); rc_json_number(&j, speed);
    rc_json_key(&j, "modes");
    rc_json_begin_array(&j, false);
    for (int i = 0; i < md->n; i++) rc_results_json_mode(&j, &md->mode[i], true);
    rc_json_end_array(&j);
    rc_json_end_object(&j);
    rc_json_finish(&j);
}

static void write_modes_table(const rc_vehicle *v, const rc_trim *t, const rc_modes *md)
{
    printf("%s: modes at %.4g m/s (trim wheelbase %.4f m)\n\n", v->name, t->speed, t->wheelbase);
    printf("  %-18s %12s %12s   %s\n", "mode", "freq [Hz]", "damping [%]", "eigenvalue [1/s]");
    for (int i = 0; i < md->n; i++) {
        const rc_mode *m = &md->mode[i];
        if (m->overdamped)
            printf("  %-18s %12s %12s   %.4g (time constant %.3g s)\n", m->name, "overdamped", "",
                   m->eigen_re, -1.0 / m->eigen_re);
        else
            printf("  %-18s %12.2f %12.1f   %.4g +/- %.4gi\n", m->name, m->frequency_hz,
                   fabs(m->damping_ratio) < 5e-4 ? 0.0 : 100 * m->damping_ratio, m->eigen_re, m->eigen_im);
    }
}

int rc_cli_modes(int argc, char **argv)
{
    linear_run l;
    int rc = start(argc, argv, "modes", 1, &l);
    if (rc) return rc == RC_CLI_HELP ? RC_EXIT_OK : rc;
    rc_modes md;
    rc_status st = rc_modes_compute(l.m, &l.t, &l.lin, &md);
    if (st != RC_OK) {
        fprintf(stderr, "ridecomfort: error: %s: %s at %g m/s\n", l.v.name, rc_status_str(st), l.o.speed);
        for (int i = 0; st == RC_ERR_UNSTABLE && i < md.n; i++)
            if (md.mode[i].eigen_re > 0)
                fprintf(stderr, "  mode '%s': eigenvalue %.4g%+.4gi 1/s\n", md.mode[i].name,
                        md.mode[i].eigen_re, md.mode[i].eigen_im);
        rc_model_destroy(l.m);
        return RC_EXIT_NUMERIC;
    }
    if (l.o.json) write_modes_json(&l.v, l.o.speed, &md);
    else write_modes_table(&l.v, &l.t, &md);
    rc_model_destroy(l.m);
    return RC_EXIT_OK;
}

static void coord_object(rc_json *j, const double *x)
{
    rc_json_begin_object(j);
    for (int k = 0; k < RC_NQ; k++) { rc_json_key(j, rc_coord_name(k)); rc_json_number(j, x[k]); }
    rc_json_end_object(j);
}

static void pair(rc_json *j, const char *key, const double x[2])
{
    rc_json_key(j, key);
    rc_json_begin_array(j, true);
    rc_json_number(j, x[0]);
    rc_json_number(j, x[1]);
    rc_json_end_array(j);
}

/* The trim and the linear matrices as JSON on stdout. */
static void write_linear_json(const rc_vehicle *v, const rc_trim *t, const rc_linear *lin)
{
    rc_json j;
    rc_json_init(&j, stdout);
    rc_json_begin_object(&j);
    rc_json_key(&j, "vehicle"); rc_json_string(&j, v->name);
    rc_results_json_provenance(&j);
    rc_json_key(&j, "speed_mps"); rc_json_number(&j, t->speed);
    rc_json_key(&j, "wheelbase_m"); rc_json_number(&j, t->wheelbase);
    rc_json_key(&j, "coordinates");
    rc_json_begin_array(&j, true);
    for (int k = 0; k < RC_NQ; k++) rc_json_string(&j, rc_coord_name(k));
    rc_json_end_array(&j);
    rc_json_key(&j, "coordinate_units");
    rc_json_begin_array(&j, true);
    for (int k = 0; k < RC_NQ; k++)
        rc_json_string(&j, (k == RC_Q_X || k == RC_Q_Z || k == RC_Q_FORK) ? "m" : "rad");
    rc_json_end_array(&j);
    rc_json_key(&j, "cyclic");
    rc_json_begin_array(&j, true);
    for (int k = 0; k < RC_NQ; k++) rc_json_bool(&j, rc_coord_is_cyclic(k));
    rc_json_end_array(&j);
    rc_json_key(&j, "trim"); coord_object(&j, t->state.q);
    rc_json_key(&j, "trim_rates"); coord_object(&j, t->state.qd);
    rc_json_key(&j, "trim_forces");
    rc_json_begin_object(&j);
    rc_json_key(&j, "drive_torque_Nm"); rc_json_number(&j, t->state.drive_torque);
    pair(&j, "tyre_load_N", t->forces.tyre_load);
    pair(&j, "tyre_deflection_m", t->forces.tyre_deflection);
    pair(&j, "tyre_longitudinal_N", t->forces.tyre_long);
    pair(&j, "suspension_travel_m", t->forces.travel);
    pair(&j, "spring_force_N", t->forces.spring_force);
    rc_json_key(&j, "drag_N"); rc_json_number(&j, t->forces.drag);
    rc_json_key(&j, "lift_N"); rc_json_number(&j, t->forces.lift);
    rc_json_key(&j, "max_residual"); rc_json_number(&j, t->residual);
    rc_json_end_object(&j);
    rc_json_key(&j, "M"); rc_json_matrix(&j, lin->M, RC_NQ, RC_NQ);
    rc_json_key(&j, "C"); rc_json_matrix(&j, lin->C, RC_NQ, RC_NQ);
    rc_json_key(&j, "K"); rc_json_matrix(&j, lin->K, RC_NQ, RC_NQ);
    rc_json_key(&j, "C_road"); rc_json_matrix(&j, lin->C_road, RC_NQ, 2);
    rc_json_key(&j, "K_road"); rc_json_matrix(&j, lin->K_road, RC_NQ, 2);
    rc_json_key(&j, "outputs");
    rc_json_begin_array(&j, false);
    for (int r = 0; r < lin->n_out; r++) {
        rc_json_begin_object(&j);
        rc_json_key(&j, "name"); rc_json_string(&j, lin->out_name[r]);
        rc_json_key(&j, "row");
        rc_json_begin_array(&j, true);
        for (int k = 0; k < RC_NQ; k++) rc_json_number(&j, lin->D[r * RC_NQ + k]);
        rc_json_end_array(&j);
        rc_json_end_object(&j);
    }
    rc_json_end_array(&j);
    rc_json_end_object(&j);
    rc_json_finish(&j);
}

int rc_cli_linearize(int argc, char **argv)
{
    linear_run l;
    int rc = start(argc, argv, "linearize", 0, &l);
    if (rc) return rc == RC_CLI_HELP ? RC_EXIT_OK : rc;
    write_linear_json(&l.v, &l.t, &l.lin);
    rc_model_destroy(l.m);
    return RC_EXIT_OK;
}
