/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `ridecomfort simulate`: a time-domain journey of the non-linear model over a
 * synthesised road (paper section 4.5): DIR/simulation.json, time_history.csv,
 * psd.csv, speed_histogram.csv. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#include "json.h"
#include "output.h"
#include "ridecomfort/ride.h"
#include "sim_figures.h"

/* The work estimate: simulated seconds over all roads, each with its 3 s
 * lead-in; about 0.9-1.3 s of CPU per simulated minute (README, benchmark),
 * so the limit is about a minute of CPU. --duration itself is at most 36000. */
#define RC_SIM_WORK_LIMIT 3600.0
#define RC_SIM_WORK_TEXT "3600"

#define CSV_DECIMATE 2 /* time_history.csv keeps every 2nd sample: 200 Hz of the 400 Hz record */

typedef struct {
    const char *vehicle, *mission, *dir, *road;
    double duration, seed;
    bool allow_large;
} sim_args;

static int parse(int argc, char **argv, sim_args *a)
{
    memset(a, 0, sizeof *a); /* duration 0: not given (60 s, or a replayed log's length) */
    a->seed = 1;
    const rc_cli_option opts[] = {
        { .name = "mission", .type = RC_OPT_STRING, .to.str = &a->mission, .metavar = "M.yaml",
          .help = "mission file (speed density and road)" },
        { .name = "output", .short_name = 'o', .type = RC_OPT_STRING, .to.str = &a->dir, .metavar = "DIR",
          .help = "output directory (created)" },
        { .name = "duration", .type = RC_OPT_NUMBER, .to.num = &a->duration, .metavar = "T", .unit = "s",
          .def = "60", .help = "journey analysed (after a 3 s lead-in at the lowest speed); a timed speed log "
          "(speed.time_column or speed.sample_rate) is replayed, for its own length by default", .min = 4, .max = 36000 },
        { .name = "seed", .type = RC_OPT_NUMBER, .to.num = &a->seed, .metavar = "N", .def = "1",
          .help = "seed of the road's random phases (MT19937, 0 to 4294967295)", .min = -1, .max = 4294967295.0 },
        { .name = "allow-large", .type = RC_OPT_FLAG, .to.flag = &a->allow_large,
          .help = "allow more than " RC_SIM_WORK_TEXT " simulated seconds in all (lead-ins and every road counted)" },
        { .name = "road", .type = RC_OPT_STRING, .to.str = &a->road, .metavar = "CLASS[,CLASS]",
          .help = "road class instead of the mission's (very_good ... very_poor, ISO 8608 A-H); several, "
          "comma-separated (e.g. very_good,average: the paper's Fig. 11), each ridden with the same speed "
          "history and seed" },
    };
    const rc_cli_command c = {
        "simulate", "VEHICLE.yaml --mission M.yaml -o DIR [OPTIONS]",
        "Integrate the non-linear model in time over a synthesised road with a speed history\n"
        "following the mission's density; Welch PSDs, ISO 2631-1 time-domain indices and the\n"
        "frequency-domain mission result beside them.",
        opts, RC_CLI_COUNT(opts), 1, 1, NULL,
    };
    int rc = rc_cli_parse(&c, argc, argv, &a->vehicle);
    if (rc) return rc;
    if (!a->mission || !a->dir) {
        fprintf(stderr, "ridecomfort simulate: error: expected a vehicle, --mission and -o DIR (see --help)\n");
        return RC_EXIT_INPUT;
    }
    if (a->seed != floor(a->seed) || a->seed < 0) {
        fprintf(stderr, "ridecomfort simulate: error: --seed: expected a whole number 0 to 4294967295, found %g\n", a->seed);
        return RC_EXIT_INPUT;
    }
    return RC_EXIT_OK;
}

static void pair(rc_json *j, const char *key, const double v[2])
{
    rc_json_key(j, key);
    rc_json_begin_object(j);
    rc_json_key(j, "front"); rc_json_number(j, v[0]);
    rc_json_key(j, "rear"); rc_json_number(j, v[1]);
    rc_json_end_object(j);
}

static void vector(rc_json *j, const char *key, const double *v, int n)
{
    rc_json_key(j, key);
    rc_json_begin_array(j, true);
    for (int i = 0; i < n; i++) rc_json_number(j, v[i]);
    rc_json_end_array(j);
}

static void saddle_psd(rc_json *j, const char *key, const double *x, const double *z, int n)
{
    rc_json_key(j, key);
    rc_json_begin_object(j);
    vector(j, "saddle_x", x, n);
    vector(j, "saddle_z", z, n);
    rc_json_end_object(j);
}

/* The keys of one road's run (simulation.json, at the top level for the
 * first road and in `roads` for every road). */
static void write_run(rc_json *j, const rc_mission *ms, const rc_ride_result *r, const rc_ride_options *o)
{
    rc_json_key(j, "road");
    rc_json_begin_object(j);
    rc_json_key(j, "class"); rc_json_string(j, ms->road.name);
    rc_json_key(j, "S0"); rc_json_number(j, rc_road_reference_level(&ms->road));
    rc_json_key(j, "S0_unit"); rc_json_string(j, "m^3 = m^2/(cycle/m), G at 1/(2 pi) cycle/m");
    rc_json_key(j, "shortest_wavelength_m"); rc_json_number(j, o->road.lambda_min);
    rc_json_key(j, "profile_length_m"); rc_json_number(j, r->profile->length);
    rc_json_key(j, "profile_variance_m2"); rc_json_number(j, r->profile->variance);
    rc_json_end_object(j);
    rc_json_key(j, "welch");
    rc_json_begin_object(j);
    rc_json_key(j, "window"); rc_json_string(j, "Hann");
    rc_json_key(j, "segment_s"); rc_json_number(j, o->segment_s);
    rc_json_key(j, "overlap"); rc_json_number(j, 0.5);
    rc_json_key(j, "segments"); rc_json_number(j, r->segments);
    rc_json_end_object(j);
    double *fr = malloc(sizeof(double) * (size_t)r->n_f);
    for (int i = 0; fr && i < r->n_f; i++) fr[i] = i * r->df;
    if (fr) vector(j, "frequency_hz", fr, r->n_f);
    free(fr);
    saddle_psd(j, "welch_psd", &r->welch[r->saddle_x * r->n_f], &r->welch[r->saddle_z * r->n_f], r->n_f);
    saddle_psd(j, "frequency_domain_psd", r->fd_psd, r->fd_psd + r->n_f, r->n_f);
    rc_json_key(j, "psd_unit"); rc_json_string(j, "(m/s^2)^2/Hz, one-sided");
    rc_json_key(j, "I_time"); rc_json_number(j, r->I_time);
    rc_json_key(j, "I_frequency"); rc_json_number(j, r->I_frequency);
    rc_json_key(j, "rms_x_time"); rc_json_number(j, r->rms_x);
    rc_json_key(j, "rms_z_time"); rc_json_number(j, r->rms_z);
    rc_json_key(j, "vdv_time"); rc_json_number(j, r->vdv_time);
    rc_json_key(j, "vdv_estimated"); rc_json_number(j, r->vdv_estimated);
    rc_json_key(j, "index_unit"); rc_json_string(j, "I and rms m/s^2, VDV m/s^1.75");
    pair(j, "peak_travel_m", r->travel_max);
    pair(j, "min_travel_m", r->travel_min);
    pair(j, "tyre_off_road_fraction", r->off_road);
    rc_json_key(j, "either_tyre_off_road_fraction"); rc_json_number(j, r->off_road_any);
    pair(j, "adhesion_index_time", r->adhesion_time);
    rc_json_key(j, "speed_histogram");
    rc_json_begin_object(j);
    vector(j, "edges_mps", r->hist_edges, r->hist_n + 1);
    vector(j, "density", r->hist_density, r->hist_n);
    rc_json_end_object(j);
    vector(j, "speed_density", r->mission_density, r->hist_n);
    rc_json_key(j, "speed_ks_distance"); rc_json_number(j, r->ks_distance);
    rc_json_key(j, "max_reference_acceleration_mps2"); rc_json_number(j, r->accel_max);
    rc_json_key(j, "integrator");
    rc_json_begin_object(j);
    rc_json_key(j, "stepper"); rc_json_string(j, "rkf45");
    rc_json_key(j, "steps"); rc_json_number(j, (double)r->sim->steps);
    rc_json_key(j, "failed_steps"); rc_json_number(j, (double)r->sim->failed_steps);
    rc_json_end_object(j);
}

#define MAX_ROADS 4 /* --road CLASS[,CLASS...] */

/* The runs of one command: the same mission, speed history and seed on each road. */
typedef struct {
    int n;
    rc_mission ms[MAX_ROADS];
    rc_ride_result *r[MAX_ROADS];
} sim_runs;

static void write_json(FILE *f, const rc_vehicle *v, const sim_runs *s, const rc_ride_options *o)
{
    rc_json j;
    rc_json_init(&j, f);
    rc_json_begin_object(&j);
    rc_json_key(&j, "vehicle"); rc_json_string(&j, v->name);
    rc_json_key(&j, "mission"); rc_json_string(&j, s->ms[0].name);
    rc_json_key(&j, "seed"); rc_json_number(&j, (double)o->seed);
    rc_json_key(&j, "duration_s"); rc_json_number(&j, o->duration);
    rc_json_key(&j, "speed_source"); rc_json_string(&j, o->replay ? "log replay" : "density sweep");
    rc_json_key(&j, "lead_in_s"); rc_json_number(&j, o->lead_in);
    rc_json_key(&j, "sample_rate_hz"); rc_json_number(&j, s->r[0]->sim->sample_rate);
    write_run(&j, &s->ms[0], s->r[0], o);
    rc_json_key(&j, "roads");
    rc_json_begin_array(&j, false);
    for (int k = 0; k < s->n; k++) {
        rc_json_begin_object(&j);
        write_run(&j, &s->ms[k], s->r[k], o);
        rc_json_end_object(&j);
    }
    rc_json_end_array(&j);
    rc_json_end_object(&j);
    rc_json_finish(&j);
}

static void write_history(FILE *f, const rc_ride_result *r)
{
    const rc_sim_result *s = r->sim;
    fprintf(f, "time [s],speed [m/s],speed_ref [m/s]");
    for (int o = 0; o < s->n_out; o++) fprintf(f, ",%s [m/s^2]", s->out_name[o]);
    fprintf(f, ",pitch_rate [rad/s],front_load [N],rear_load [N],front_travel [m],rear_travel [m],"
               "front_road [m],rear_road [m],drive_torque [N m]\n");
    for (int i = 0; i < s->n; i += CSV_DECIMATE) {
        fprintf(f, "%.4f,%.6g,%.6g", i / s->sample_rate, s->speed[i], s->speed_ref[i]);
        for (int o = 0; o < s->n_out; o++) fprintf(f, ",%.6g", s->acc[(size_t)o * s->n + i]);
        fprintf(f, ",%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", s->pitch_rate[i], s->tyre_load[i],
                s->tyre_load[s->n + i], s->travel[i], s->travel[s->n + i], s->road[i], s->road[s->n + i],
                s->drive_torque[i]);
    }
}

static void write_psd(FILE *f, const rc_ride_result *r)
{
    fprintf(f, "frequency [Hz],welch_saddle_x [(m/s^2)^2/Hz],welch_saddle_z [(m/s^2)^2/Hz],"
               "linear_saddle_x [(m/s^2)^2/Hz],linear_saddle_z [(m/s^2)^2/Hz]\n");
    for (int i = 0; i < r->n_f; i++)
        fprintf(f, "%.4f,%.6g,%.6g,%.6g,%.6g\n", i * r->df, r->welch[r->saddle_x * r->n_f + i],
                r->welch[r->saddle_z * r->n_f + i], r->fd_psd[i], r->fd_psd[r->n_f + i]);
}

static void write_hist(FILE *f, const rc_ride_result *r)
{
    fprintf(f, "speed_low [m/s],speed_high [m/s],simulated [1/(m/s)],mission [1/(m/s)]\n");
    for (int i = 0; i < r->hist_n; i++)
        fprintf(f, "%.6g,%.6g,%.6g,%.6g\n", r->hist_edges[i], r->hist_edges[i + 1], r->hist_density[i],
                r->mission_density[i]);
}

/* File name of road k: the first road's as given, the others' with
 * "-<class>" before the extension. */
static void road_file(char *out, size_t n, const char *base, const char *ext, const sim_runs *s, int k)
{
    if (k == 0) snprintf(out, n, "%s%s", base, ext);
    else snprintf(out, n, "%s-%s%s", base, s->ms[k].road.name, ext);
}

/* DIR/figures: Fig. 11 with every road (the paper's: very good and average),
 * a time-history excerpt per road (the 10 s after the lead-in), the speed
 * histogram against the density (first road). */
static int write_figures(const char *dir, const sim_runs *s, const char *date)
{
    char fd[4200], iso[40];
    snprintf(fd, sizeof fd, "%s/figures", dir);
    snprintf(iso, sizeof iso, "%sT00:00:00Z", date);
    if (rc_out_mkdirs(fd)) return -1;
    char lab[MAX_ROADS][80];
    const char *labels[MAX_ROADS];
    const rc_ride_result *runs[MAX_ROADS];
    for (int k = 0; k < s->n; k++) {
        snprintf(lab[k], sizeof lab[k], "%s road", s->ms[k].road.name);
        for (char *c = lab[k]; *c; c++)
            if (*c == '_') *c = ' '; /* very_good -> very good */
        labels[k] = lab[k];
        runs[k] = s->r[k];
    }
    rc_figure *f[MAX_ROADS + 2] = { rc_simfig_psd("fig11-simulated-psd", 540, s->n, runs, labels),
                                    rc_simfig_speed("speed-histogram", 540, s->r[0]) };
    for (int k = 0; k < s->n; k++) {
        char name[120];
        road_file(name, sizeof name, "time-history", "", s, k);
        double t0 = s->r[k]->first / s->r[k]->sim->sample_rate;
        f[2 + k] = rc_simfig_history(name, 540, s->r[k], t0, t0 + 10);
    }
    int bad = 0;
    for (int k = 0; k < s->n + 2; k++) {
        if (!f[k]) { bad = -1; continue; }
        rc_figure_set_date(f[k], iso);
        if (rc_figure_write(f[k], fd, 150)) bad = -1;
        rc_figure_destroy(f[k]);
    }
    return bad;
}

typedef void (*writer)(FILE *, const rc_ride_result *);

static int write_all(const char *dir, const rc_vehicle *v, const sim_runs *s, const rc_ride_options *o)
{
    if (rc_out_mkdirs(dir)) return -1;
    static const char *const names[] = { "time_history", "psd", "speed_histogram" };
    const writer w[] = { write_history, write_psd, write_hist };
    for (int r = 0; r < s->n; r++)
        for (int k = 0; k < 3; k++) {
            char name[120];
            road_file(name, sizeof name, names[k], ".csv", s, r);
            rc_outfile of;
            if (rc_out_open(&of, dir, name)) return -1;
            w[k](of.f, s->r[r]);
            if (rc_out_commit(&of)) return -1;
        }
    rc_outfile of;
    if (rc_out_open(&of, dir, "simulation.json")) return -1;
    write_json(of.f, v, s, o);
    return rc_out_commit(&of);
}

static int run(const sim_args *a, const rc_vehicle *v, const rc_mission *ms, const rc_speed_log *log);

int rc_cli_simulate(int argc, char **argv)
{
    sim_args a;
    int rc = parse(argc, argv, &a);
    if (rc) return rc == RC_CLI_HELP ? RC_EXIT_OK : rc;
    rc_vehicle v;
    if ((rc = rc_cli_load_vehicle(a.vehicle, &v))) return rc;
    rc_mission ms;
    rc_speed_log log;
    rc_diag_list d = { 0 };
    rc = rc_cli_load_failed(a.mission, rc_config_load_mission_log(a.mission, &ms, &log, &d), &d);
    rc_diag_list_clear(&d);
    if (rc) return rc;
    rc = run(&a, &v, &ms, &log);
    rc_speed_log_free(&log);
    return rc;
}

/* --road: one class or a comma-separated list of up to MAX_ROADS; none: the mission's. */
static int parse_roads(const char *list, const rc_mission *ms, sim_runs *s)
{
    s->n = 0;
    if (!list) { s->ms[s->n++] = *ms; return RC_EXIT_OK; }
    const char *p = list;
    for (;;) {
        size_t l = strcspn(p, ",");
        char name[64];
        snprintf(name, sizeof name, "%.*s", (int)(l < sizeof name ? l : sizeof name - 1), p);
        s->ms[s->n] = *ms;
        if (s->n == MAX_ROADS || l >= sizeof name || rc_road_from_class(name, &s->ms[s->n].road) != RC_OK) {
            fprintf(stderr, "ridecomfort simulate: error: --road: expected up to %d of very_good, good, average, "
                            "poor, very_poor or ISO 8608 A-H, separated by commas, found %s\n", MAX_ROADS, list);
            return RC_EXIT_INPUT;
        }
        s->n++;
        if (!p[l]) return RC_EXIT_OK;
        p += l + 1;
    }
}

/* checked before any work: every road rides the whole journey */
static int check_work(const sim_args *a, int n_roads)
{
    double lead_in = rc_ride_defaults().lead_in, work = n_roads * (a->duration + lead_in);
    rc_cli_info("work estimate: %g simulated seconds (limit %g)", work, RC_SIM_WORK_LIMIT);
    if (a->allow_large || work <= RC_SIM_WORK_LIMIT) return RC_EXIT_OK;
    fprintf(stderr, "ridecomfort simulate: error: expected at most %g simulated seconds (%d road%s x (duration + "
            "%g s lead-in)), found %g: use a shorter --duration, fewer roads, or --allow-large\n",
            RC_SIM_WORK_LIMIT, n_roads, n_roads == 1 ? "" : "s", lead_in, work);
    return RC_EXIT_INPUT;
}

static int ride_all(const rc_model *m, const sim_args *a, const rc_vehicle *v, const rc_ride_options *o, sim_runs *s)
{
    for (int k = 0; k < s->n; k++) {
        char why[300];
        rc_cli_info("simulating %g s of %s on the %s road%s", a->duration, s->ms[k].name, s->ms[k].road.name,
                    o->replay ? ", replaying its speed log" : "");
        rc_status st = rc_ride(m, &s->ms[k], o, &s->r[k], why, sizeof why);
        if (st != RC_OK) {
            fprintf(stderr, "ridecomfort: error: %s: %s: %s\n", v->name, rc_status_str(st), why);
            if (st == RC_ERR_NO_TRIM) rc_cli_trim_hint(a->vehicle, v, rc_speed_mean(&s->ms[k].speed));
            return rc_cli_exit_status(st);
        }
        const rc_ride_result *r = s->r[k];
        rc_cli_note("%s, %s road: I time %.4g, frequency %.4g m/s^2; tyre off the road %.2f %% of the time "
                    "(front %.2f %%)", s->ms[k].name, s->ms[k].road.name, r->I_time, r->I_frequency,
                    100 * r->off_road_any, 100 * r->off_road[0]);
    }
    return RC_EXIT_OK;
}

static int run(const sim_args *pa, const rc_vehicle *v, const rc_mission *ms, const rc_speed_log *log)
{
    sim_args a = *pa;
    if (!(a.duration > 0)) a.duration = log->n ? fmin(fmax(log->t[log->n - 1], 4), 36000) : 60;
    sim_runs s;
    memset(&s, 0, sizeof s);
    int rc = parse_roads(a.road, ms, &s);
    if (!rc) rc = check_work(&a, s.n);
    if (rc) return rc;
    rc_model *m;
    if (rc_model_create(v, &m) != RC_OK) return RC_EXIT_FAIL;
    rc_ride_options o = rc_ride_defaults();
    o.duration = a.duration;
    o.seed = (uint64_t)a.seed;
    o.replay = log->n ? log : NULL;
    rc = ride_all(m, &a, v, &o, &s);
    char date[16];
    if (!rc) rc = rc_cli_date("simulate", NULL, NULL, a.vehicle, date);
    /* all or nothing: DIR is the previous result or the whole new one */
    rc_outdir *od = NULL;
    if (!rc) rc = rc_cli_outdir_begin(a.dir, &od);
    if (!rc) {
        const char *tmp = rc_outdir_path(od);
        int bad = write_all(tmp, v, &s, &o);
        if (!bad) bad = write_figures(tmp, &s, date);
        if (bad) fprintf(stderr, "ridecomfort: error: cannot write results in %s\n", a.dir);
        rc = rc_cli_outdir_end(od, bad ? RC_EXIT_FAIL : RC_EXIT_OK);
    }
    for (int k = 0; k < s.n; k++) rc_ride_result_destroy(s.r[k]);
    rc_model_destroy(m);
    return rc;
}
