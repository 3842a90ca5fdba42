/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Benchmark of the design-sweep chain on the reference scooter: trim,
 * linearise, FRF and the four paper missions' I0 and Q0 per design, on one
 * thread. Prints designs per second and microseconds per frequency point.
 * Usage: bench [SOURCE_DIR] [SECONDS] */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <cblas.h>
#include <malloc.h>

#include "ridecomfort/ridecomfort.h"
#include "ridecomfort/analysis.h"
#include "ridecomfort/report.h"
#include "ridecomfort/anim.h"
#include "ridecomfort/ride.h"
#include <unistd.h>

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* Time-domain journey (issue 12): 60 s of the mission on the very good and the
 * average road, simulated seconds per wall-clock and per CPU second (one
 * thread; target: 60 s of journey in at most 2 s), frequency-domain analysis
 * of the mission excluded. */
static int bench_simulation(const rc_vehicle *v, const rc_mission *mission)
{
    rc_model *m;
    if (rc_model_create(v, &m) != RC_OK) return 1;
    const char *roads[] = { "very_good", "average" };
    for (int k = 0; k < 2; k++) {
        rc_mission ms = *mission;
        rc_road_from_class(roads[k], &ms.road);
        rc_ride_options o = rc_ride_defaults();
        o.frequency_domain = false;
        rc_ride_result *r;
        char why[256];
        double t0 = now();
        clock_t c0 = clock();
        if (rc_ride(m, &ms, &o, &r, why, sizeof why) != RC_OK) { fprintf(stderr, "simulate: %s\n", why); return 1; }
        double wall = now() - t0, cpu = (double)(clock() - c0) / CLOCKS_PER_SEC;
        double sim = o.duration + o.lead_in;
        printf("simulate %s, %s road: %.0f s (with the %.0f s lead-in) in %.2f s wall, %.2f s CPU: "
               "%.0f simulated s per wall s, %.0f per CPU s; %ld steps, %ld rejected, %ld evaluations\n",
               ms.name, roads[k], sim, o.lead_in, wall, cpu, sim / wall, sim / cpu, r->sim->steps,
               r->sim->failed_steps, r->sim->evaluations);
        rc_ride_result_destroy(r);
    }
    rc_model_destroy(m);
    return 0;
}

int main(int argc, char **argv)
{
    const char *src = argc > 1 ? argv[1] : RC_SOURCE_DIR;
    double seconds = argc > 2 ? atof(argv[2]) : 3;
    openblas_set_num_threads(1);
    mallopt(M_MMAP_THRESHOLD, 64 << 20); /* as the CLI: frames stay in the heap */
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    char path[1024];
    rc_vehicle v;
    rc_diag_list d = { 0 };
    snprintf(path, sizeof path, "%s/vehicles/scooter150.yaml", src);
    if (rc_config_load_vehicle(path, &v, &d) != RC_OK) { fprintf(stderr, "cannot load %s\n", path); return 1; }
    static const char *const names[4] = { "uniform", "mean-speed", "main-road", "urban" };
    rc_mission ms[4];
    for (int k = 0; k < 4; k++) {
        snprintf(path, sizeof path, "%s/vehicles/missions/%s.yaml", src, names[k]);
        if (rc_config_load_mission(path, &ms[k], &d) != RC_OK) { fprintf(stderr, "cannot load %s\n", path); return 1; }
    }
    rc_analysis_options opt = rc_analysis_defaults();
    rc_model *m;
    rc_model_create(&v, &m);
    rc_trim t0;
    if (rc_trim_solve(m, 20, &t0) != RC_OK) { fprintf(stderr, "no trim\n"); return 1; }
    double t_setup = now();
    rc_design_workspace *ws;
    if (rc_design_workspace_create(ms, 4, opt.grid, t0.wheelbase, &ws) != RC_OK) return 1;
    t_setup = now() - t_setup;
    rc_model_destroy(m);

    /* a sweep over front damping and stiffness around the reference setting */
    int designs = 0;
    double t_start = now(), I0sum = 0;
    while (now() - t_start < seconds) {
        rc_vehicle vd = v;
        vd.front.damping = 500 + 10 * (designs % 50);
        vd.front.stiffness = 12000 + 200 * ((designs / 50) % 40);
        rc_model *md;
        rc_model_create(&vd, &md);
        rc_indices idx[4];
        rc_status st = rc_design_indices(ws, md, &t0.state, idx);
        rc_model_destroy(md);
        if (st != RC_OK) { fprintf(stderr, "design %d: %s\n", designs, rc_status_str(st)); return 1; }
        I0sum += idx[2].index_I0;
        designs++;
    }
    double elapsed = now() - t_start;

    /* the FRF alone: modal evaluation per frequency point */
    rc_model_create(&v, &m);
    rc_linear lin;
    rc_linearize(m, &t0, RC_LINEARIZE_STEP, &lin);
    rc_frf *f;
    rc_frf_create(&lin, &f);
    double _Complex H[RC_FRF_MAX_OUT * 2];
    int points = 0;
    double t1 = now();
    while (now() - t1 < 0.5)
        for (int i = 0; i < 1000; i++, points++) rc_frf_eval(f, 0.01 * (i + 1), H);
    double per_point = (now() - t1) / points;
    t1 = now();
    int direct = 0;
    while (now() - t1 < 0.5)
        for (int i = 0; i < 1000; i++, direct++) rc_frf_direct(&lin, 0.01 * (i + 1), H);
    double per_direct = (now() - t1) / direct;
    int n_out = rc_frf_n_outputs(f);
    rc_frf_destroy(f);
    rc_model_destroy(m);
    rc_design_workspace_destroy(ws);

    /* the whole report (analysis of the four missions, 10 figures with a
     * sensitivity map of 2 x 121 designs, two layout passes, all files) */
    static rc_template tpl;
    snprintf(path, sizeof path, "%s/templates/design-review.yaml", src);
    if (rc_config_load_template(path, &tpl, &d) != RC_OK) { fprintf(stderr, "cannot load %s\n", path); return 1; }
    char dir[] = "/tmp/rc-bench-XXXXXX";
    if (!mkdtemp(dir)) return 1;
    double t_rep = now();
    rc_model_create(&v, &m);
    rc_analysis_options ro = rc_analysis_defaults();
    rc_results *res;
    char why[300];
    if (rc_analyze(m, ms, 4, &ro, &res, why, sizeof why) != RC_OK) { fprintf(stderr, "%s\n", why); return 1; }
    rc_report_input in = { &v, "vehicles/scooter150.yaml", m, &tpl, res, "2026-12-13", 150, false, NULL, NULL, NULL, 0 };
    if (rc_report_write(&in, dir, why, sizeof why) != RC_OK) { fprintf(stderr, "%s\n", why); return 1; }
    t_rep = now() - t_rep;
    rc_results_destroy(res);
    rc_model_destroy(m);
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    if (system(cmd) != 0) return 1;

    /* animations: the four oscillating modes, 48 frames each at 800x450, GIF */
    double t_anim = -1;
    {
        rc_model_create(&v, &m);
        rc_trim ta;
        rc_trim_solve(m, 20, &ta);
        rc_linear la;
        rc_linearize(m, &ta, RC_LINEARIZE_STEP, &la);
        rc_modes md;
        rc_modes_compute(m, &ta, &la, &md);
        rc_anim_options ao = rc_anim_defaults();
        ao.width = 800;
        ao.height = 450;
        ao.frames = 48;
        char adir[] = "/tmp/rc-bench-anim-XXXXXX";
        if (!mkdtemp(adir)) return 1;
        double t_a0 = now();
        rc_renderer *ren;
        if (rc_renderer_create(m, 800, 450, &ren, why, sizeof why) == RC_OK) {
            int done = 0;
            for (int i = 0; i < md.n && done < 4; i++)
                if (!md.mode[i].overdamped && rc_anim_mode(ren, m, &ta, &md.mode[i], &ao, adir, NULL, why, sizeof why) == RC_OK) done++;
            rc_renderer_destroy(ren);
            if (done == 4) t_anim = now() - t_a0;
        }
        snprintf(cmd, sizeof cmd, "rm -rf %s", adir);
        if (system(cmd) != 0) return 1;
        rc_model_destroy(m);
    }

    printf("designs: %d in %.2f s: %.0f designs/s (one thread; trim, linearise, FRF on %d points, 4 missions' I0 and Q0)\n",
           designs, elapsed, designs / elapsed, opt.grid.n);
    printf("per design: %.1f us\n", 1e6 * elapsed / designs);
    printf("FRF, modal form: %.3f us per frequency point (%d outputs x 2 inputs)\n", 1e6 * per_point, n_out);
    printf("FRF, direct zgesv: %.3f us per frequency point\n", 1e6 * per_direct);
    printf("mission weights setup (once per sweep): %.1f ms\n", 1e3 * t_setup);
    printf("report (design-review template, without animations): %.2f s\n", t_rep);
    if (t_anim >= 0) printf("animations: 4 modes x 48 frames at 800x450 (GIF): %.2f s\n", t_anim);
    else printf("animations: not available (%s)\n", why);
    printf("checksum: mean main-road I0 %.6g\n", I0sum / designs);
    for (int k = 0; k < 4; k++)
        if (!strcmp(ms[k].name, "mean-speed")) return bench_simulation(&v, &ms[k]);
    return 0;
}
