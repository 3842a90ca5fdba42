/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A first program against libridecomfort: load a vehicle, compute its modes
 * at 20 m/s, and one mission's comfort index I0.
 *
 *   cc modes_i0.c $(pkg-config --cflags --libs ridecomfort) -o modes_i0
 *   ./modes_i0 [VEHICLE.yaml [MISSION.yaml]]
 *
 * Without arguments it uses the shipped scooter and urban mission from the
 * data directory (rc_data_dir()). */
#include <stdio.h>
#include <stdlib.h>

#include <ridecomfort/ridecomfort.h>

static int print_diags(rc_diag_list *d)
{
    for (size_t i = 0; i < d->n; i++) {
        char *s = rc_diag_format(d, i);
        fprintf(stderr, "%s\n", s ? s : "out of memory");
        free(s);
    }
    rc_diag_list_clear(d);
    return 2;
}

static int print_modes(const rc_model *m, double speed)
{
    rc_trim t;
    rc_linear lin;
    rc_modes md;
    rc_status st = rc_trim_solve(m, speed, &t);
    if (!st) st = rc_linearize(m, &t, RC_LINEARIZE_STEP, &lin);
    if (!st) st = rc_modes_compute(m, &t, &lin, &md);
    if (st) {
        fprintf(stderr, "error: %s\n", rc_status_str(st));
        return 1;
    }
    for (int i = 0; i < md.n; i++)
        if (!md.mode[i].overdamped)
            printf("mode %.6f Hz damping %.6f %s\n", md.mode[i].frequency_hz, md.mode[i].damping_ratio,
                   md.mode[i].name);
    return 0;
}

int main(int argc, char **argv)
{
    char vehicle_path[4096], mission_path[4096];
    snprintf(vehicle_path, sizeof vehicle_path, "%s", argc > 1 ? argv[1] : "");
    snprintf(mission_path, sizeof mission_path, "%s", argc > 2 ? argv[2] : "");
    if (argc <= 1) snprintf(vehicle_path, sizeof vehicle_path, "%s/vehicles/scooter150.yaml", rc_data_dir());
    if (argc <= 2) snprintf(mission_path, sizeof mission_path, "%s/vehicles/missions/urban.yaml", rc_data_dir());
    printf("ridecomfort %s\n", RC_VERSION_STRING);

    rc_vehicle v;
    rc_mission mission;
    rc_diag_list d = { 0 };
    if (rc_config_load_vehicle(vehicle_path, &v, &d)) return print_diags(&d);
    if (rc_config_load_mission(mission_path, &mission, &d)) return print_diags(&d);

    rc_model *m = NULL;
    if (rc_model_create(&v, &m)) return 1;
    int rc = print_modes(m, 20.0);

    rc_analysis_options opt = rc_analysis_defaults();
    rc_results *r = NULL;
    char why[256] = "";
    rc_status st = rc ? RC_OK : rc_analyze(m, &mission, 1, &opt, &r, why, sizeof why);
    if (st) {
        fprintf(stderr, "error: %s: %s\n", rc_status_str(st), why);
        rc = 1;
    } else if (!rc) {
        printf("mission %s I0 %.9g\n", r->missions[0].mission.name, r->missions[0].idx.index_I0);
    }
    rc_results_destroy(r);
    rc_model_destroy(m);
    return rc;
}
