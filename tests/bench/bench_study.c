/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Benchmark of the design-study engine on the reference scooter and the four
 * paper missions: each stage's microseconds per design, designs per second
 * of the engine on one and on two threads, the ratio to plain loops over the
 * single-design APIs (rc_analyze, rc_design_indices), and the wall time of a
 * whole `ridecomfort sweep` of 21 x 21 front and rear dampings; and the engine
 * over 21 x 21 front and rear spring stiffnesses, where every design is re-trimmed,
 * and over 21 wheelbases x 21 rear dampings, whose mission weights come from the
 * lattice of series (study.c).
 * Usage: bench_study [SOURCE_DIR [SECONDS [RIDECOMFORT]]] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <cblas.h>

#include "ridecomfort/ridecomfort.h"
#include "ridecomfort/analysis.h"
#include "ridecomfort/frf.h"
#include "frf_batch.h"
#include "linearize_private.h"
#include "modes_private.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* CPU time of this thread: the machine may be shared, and the stages are
 * single-threaded; wall time is reported where threads matter. */
static double cpu(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static rc_mission ms[4];
static rc_vehicle base;

/* Design k of a damping sweep around the reference. */
static rc_vehicle design(int k)
{
    rc_vehicle v = base;
    v.front.damping = 500 + 25 * (k % 21);
    v.rear.damping = 900 + 45 * ((k / 21) % 21);
    return v;
}

/* The engine's stages one after the other, timed separately. */
/* A chunk of the engine's grid consumed (its first value summed). */
static double chunk_sum;
static void chunk_sink(void *ctx, int i0, int m, const double *Hc)
{
    (void)i0;
    (void)m;
    *(double *)ctx += Hc[1];
}

static void stages(double seconds, rc_grid grid)
{
    double t[10] = { 0 };
    int n = 0;
    double complex_buf[RC_FRF_MAX_OUT * 2 * 2];
    (void)complex_buf;
    double _Complex *H = malloc((size_t)grid.n * 8 * sizeof *H);
    double speeds[4] = { 20, 20, 0, 0 };
    for (int k = 0; k < 4; k++) speeds[k] = rc_speed_mean(&ms[k].speed);
    double t_end = cpu() + seconds;
    while (cpu() < t_end) {
        rc_vehicle v = design(n);
        rc_model *m;
        rc_model_create(&v, &m);
        double a = cpu();
        rc_trim t0, tm[3];
        rc_trim_solve_from(m, 20, NULL, &t0);
        double sp[3] = { speeds[0], speeds[2], speeds[3] };
        for (int j = 0; j < 3; j++) rc_trim_solve_from(m, sp[j], &t0.state, &tm[j]);
        double b = cpu();
        rc_linear l0, lm[3];
        rc_linearize_noncyclic(m, &t0, RC_LINEARIZE_STEP, &l0); /* as the engine */
        for (int j = 0; j < 3; j++) rc_linearize_noncyclic(m, &tm[j], RC_LINEARIZE_STEP, &lm[j]);
        double c = cpu();
        rc_modes md;
        rc_modes_table_fast(m, &t0, &l0, NULL, &md); /* as the engine: no shapes, no names */
        double d = cpu();
        rc_frf *f[3];
        rc_status sf[3];
        const rc_linear *lp[3] = { &lm[0], &lm[1], &lm[2] };
        if (n % 2) rc_frf_create_fast_n(3, lp, NULL, f, sf); /* the engine's FRFs, their QRs interleaved */
        else
            for (int j = 0; j < 3; j++) rc_frf_create_fast(&lm[j], &f[j]); /* the same bits one by one */
        double e = cpu();
        t[n % 2 ? 9 : 3] += e - d;
        int sel[4] = { 0, 1, lm[0].n_out, lm[0].n_out + 1 };
        for (int j = 0; j < 3; j++)
            for (int i = 0; i < grid.n; i++) rc_frf_eval_outputs(f[j], i * grid.df, 4, sel, &H[(size_t)i * 8]);
        double g = cpu();
        for (int j = 0; j < 3; j++) rc_frf_eval_grid_chunks(f[j], grid.n, grid.df, 4, sel, chunk_sink, &chunk_sum);
        double h = cpu();
        t[5] += h - g;
        for (int j = 0; j < 3; j++) {
            rc_frf *fl;
            rc_frf_create(&lm[j], &fl); /* LAPACK dgeev, as rc_analyze */
            rc_frf_destroy(fl);
        }
        double h2 = cpu();
        t[7] += h2 - h;
        rc_modes_compute(m, &t0, &l0, &md); /* LAPACK dgeev, as rc_analyze */
        double h3 = cpu();
        t[8] += h3 - h2;
        rc_linearize_rates(m, &t0, RC_LINEARIZE_STEP, &l0);
        for (int j = 0; j < 3; j++) rc_linearize_rates(m, &tm[j], RC_LINEARIZE_STEP, &lm[j]);
        t[6] += cpu() - h3;
        for (int j = 0; j < 3; j++) rc_frf_destroy(f[j]);
        rc_model_destroy(m);
        t[0] += b - a; t[1] += c - b; t[2] += d - c; t[4] += g - e;
        n++;
    }
    printf("stages, CPU us per design (%d designs): trim x4 %.1f, linearise x4 (no cyclic positions, as the engine) %.1f, "
           "modes (compact QR, the engine's table) %.1f, FRF set-up x3 (state space, compact QR, residues) %.1f, "
           "FRF on %d points x3: per point %.1f, over the grid in chunks (as the engine) %.1f\n",
           n, 1e6 * t[0] / n, 1e6 * t[1] / n, 1e6 * t[2] / n, 1e6 * t[9] / (n / 2), grid.n, 1e6 * t[4] / n, 1e6 * t[5] / n);
    printf("  FRF set-up x3 (as the engine: rc_frf_create_fast_n, the QRs interleaved; every other design) above; "
           "3 x rc_frf_create_fast instead (the others): %.1f\n", 1e6 * t[3] / ((n + 1) / 2));
    printf("  FRF set-up x3 with LAPACK dgeev (as rc_analyze) instead of the engine's compact QR: %.1f; modes with dgeev: %.1f\n",
           1e6 * t[7] / n, 1e6 * t[8] / n);
    printf("  a damping-only design skips the trims and re-linearises the rate terms only: x4 %.1f\n", 1e6 * t[6] / n);
    printf("  so a damping-only design's stages: rates + modes + FRF set-up + grid = %.1f us\n",
           1e6 * ((t[6] + t[2] + t[5]) / n + t[9] / (n / 2)));
    free(H);
}

static int row_sink(void *user, long i, const rc_study_result *r)
{
    double *sum = user;
    (void)i;
    *sum += r->mission[2].index_I0;
    return 0;
}

/* Designs per second of passes over the 441 designs of a grid on `jobs`
 * threads for about `seconds` of wall time: over all passes (CPU time of
 * this thread and wall time) and in the fastest pass (a shared host only
 * ever slows a pass down). */
typedef struct {
    double cpu, wall, best_cpu, best_wall;
} pass_rates;

static pass_rates grid_rates(rc_study_grid *g, int jobs, double seconds, double *sum)
{
    long n = 0;
    double t0 = now(), c0 = cpu(), bw = 1e30, bc = 1e30;
    while (now() - t0 < seconds) {
        double a = now(), b = cpu();
        rc_study_grid_run(g, 0, 441, jobs, row_sink, NULL, sum);
        bw = fmin(bw, now() - a);
        bc = fmin(bc, cpu() - b);
        n += 441;
    }
    return (pass_rates){ n / (cpu() - c0), n / (now() - t0), 441 / bc, 441 / bw };
}

/* The 21 x 21 grid of two parameters' values a and b, or NULL. */
static rc_study_grid *grid21(const rc_study *st, const rc_vehicle_source *vs, const char *pa, const double *a,
                             const char *pb, const double *b)
{
    rc_study_axis ax[2] = { { pa, 21, a, "bench", 0, 0 }, { pb, 21, b, "bench", 0, 0 } };
    rc_diag_list d = { 0 };
    rc_study_grid *g;
    rc_status s = rc_study_grid_create(st, vs, ax, 2, false, &g, &d);
    rc_diag_list_clear(&d);
    return s == RC_OK ? g : NULL;
}

int main(int argc, char **argv)
{
    const char *src = argc > 1 ? argv[1] : RC_SOURCE_DIR;
    double seconds = argc > 2 ? atof(argv[2]) : 2;
    const char *cli = argc > 3 ? argv[3] : RC_CLI;
    openblas_set_num_threads(1);
    char path[1024];
    rc_diag_list d = { 0 };
    snprintf(path, sizeof path, "%s/vehicles/scooter150.yaml", src);
    rc_vehicle_source *vs;
    if (rc_vehicle_source_load(path, &vs, &d) != RC_OK || rc_config_load_vehicle(path, &base, &d) != RC_OK) return 1;
    static const char *const names[4] = { "uniform", "mean-speed", "main-road", "urban" };
    for (int k = 0; k < 4; k++) {
        snprintf(path, sizeof path, "%s/vehicles/missions/%s.yaml", src, names[k]);
        if (rc_config_load_mission(path, &ms[k], &d) != RC_OK) return 1;
    }
    rc_study_options so = rc_study_defaults();
    rc_study *st;
    char why[300];
    double t_setup = now();
    if (rc_study_create(vs, ms, 4, &so, &st, why, sizeof why) != RC_OK) { fprintf(stderr, "%s\n", why); return 1; }
    t_setup = now() - t_setup;
    double fd[21], rd[21];
    for (int i = 0; i < 21; i++) { fd[i] = 500 + 25 * i; rd[i] = 900 + 45 * i; }
    double sk[21], wb[21];
    for (int i = 0; i < 21; i++) { sk[i] = 8000 + 1100 * i; wb[i] = 1.2 + 0.01 * i; }
    rc_study_grid *g = grid21(st, vs, "suspension.front.damping", fd, "suspension.rear.damping", rd);
    rc_study_grid *gk = grid21(st, vs, "suspension.front.stiffness", sk, "suspension.rear.stiffness", sk);
    rc_study_grid *gw = grid21(st, vs, "geometry.wheelbase", wb, "suspension.rear.damping", rd);
    if (!g || !gk || !gw) return 1;

    stages(seconds / 2, so.grid);

    /* the engine over the 441 designs, repeated, on 1 and 2 threads */
    double sum = 0;
    pass_rates r1 = grid_rates(g, 1, seconds, &sum), r2 = grid_rates(g, 2, seconds, &sum);
    /* designs that need new trims: 21x21 front and rear spring stiffness, 8-30 kN/m */
    pass_rates rk = grid_rates(gk, 1, seconds / 2, &sum);
    /* wheelbases 1.20-1.40 m: the first pass makes the lattice's mission series */
    double cw = cpu();
    rc_study_grid_run(gw, 0, 441, 1, row_sink, NULL, &sum);
    double first_wb = cpu() - cw;
    pass_rates rw = grid_rates(gw, 1, seconds / 2, &sum);
    /* plain loops over the single-design APIs */
    rc_analysis_options ao = rc_analysis_defaults();
    ao.n_speeds = 0;
    int na = 0;
    double t0 = cpu();
    while (cpu() - t0 < seconds / 2) {
        rc_vehicle v = design(na++);
        rc_model *m;
        rc_results *r;
        rc_model_create(&v, &m);
        if (rc_analyze(m, ms, 4, &ao, &r, why, sizeof why) == RC_OK) rc_results_destroy(r);
        rc_model_destroy(m);
    }
    double rate_analyze = na / (cpu() - t0);
    rc_trim tb;
    rc_model *mb;
    rc_model_create(&base, &mb);
    rc_trim_solve(mb, 20, &tb);
    rc_model_destroy(mb);
    rc_design_workspace *ws;
    rc_design_workspace_create(ms, 4, so.grid, tb.wheelbase, &ws);
    int ni = 0;
    t0 = cpu();
    while (cpu() - t0 < seconds / 2) {
        rc_vehicle v = design(ni++);
        rc_model *m;
        rc_indices idx[4];
        rc_model_create(&v, &m);
        rc_design_indices(ws, m, &tb.state, idx);
        rc_model_destroy(m);
    }
    double rate_indices = ni / (cpu() - t0);
    rc_design_workspace_destroy(ws);

    printf("study set-up (mission weights, base trim): %.1f ms\n", 1e3 * t_setup);
    printf("engine, 21x21 dampings x 4 missions (trim, linearise, modes, FRFs, indices, adhesion):\n");
    printf("  1 thread: %.0f designs/s of CPU time (%.1f us per design), %.0f designs/s wall; fastest pass %.0f "
           "designs/s of CPU time (%.1f us)\n", r1.cpu, 1e6 / r1.cpu, r1.wall, r1.best_cpu, 1e6 / r1.best_cpu);
    printf("  2 threads: %.0f designs/s wall (%.2fx the 1-thread wall rate); fastest pass %.0f designs/s wall "
           "(%.2fx the fastest 1-thread pass)\n", r2.wall, r2.wall / r1.wall, r2.best_wall, r2.best_wall / r1.best_wall);
    printf("engine, 21x21 front and rear spring stiffness 8-30 kN/m (every design re-trimmed), 1 thread: "
           "%.0f designs/s of CPU time (%.1f us per design); fastest pass %.0f (%.1f us)\n", rk.cpu, 1e6 / rk.cpu,
           rk.best_cpu, 1e6 / rk.best_cpu);
    printf("engine, 21 wheelbases 1.20-1.40 m x 21 rear dampings (re-trimmed, mission weights from series about a "
           "lattice of wheelbases), 1 thread: first pass %.1f ms (the series made), then %.0f designs/s of CPU time "
           "(%.1f us per design); fastest pass %.0f (%.1f us)\n", 1e3 * first_wb, rw.cpu, 1e6 / rw.cpu, rw.best_cpu,
           1e6 / rw.best_cpu);
    printf("plain loop over rc_analyze (FRF at 20 m/s, modes, 4 missions): %.1f designs/s CPU; engine %.0fx\n",
           rate_analyze, r1.cpu / rate_analyze);
    printf("plain loop over rc_design_indices (I0, Q0 only): %.0f designs/s CPU; engine %.2fx\n", rate_indices,
           r1.cpu / rate_indices);
    /* the whole command, process start included */
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "rm -rf /tmp/rc-bench-sweep && %s sweep %s/vehicles/scooter150.yaml "
             "--set suspension.front.damping=500:1000:21 --set suspension.rear.damping=900:1800:21 -o /tmp/rc-bench-sweep -q",
             cli, src);
    double best = 1e9;
    for (int r = 0; r < 3; r++) {
        double a = now();
        if (system(cmd) != 0) { fprintf(stderr, "sweep command failed\n"); return 1; }
        double w = now() - a;
        if (w < best) best = w;
    }
    if (system("rm -rf /tmp/rc-bench-sweep") != 0) return 1;
    printf("ridecomfort sweep 21x21 dampings, 4 missions, figures, all cores: %.3f s wall (best of 3)\n", best);
    printf("checksum: %.6g\n", sum);
    rc_study_grid_destroy(g);
    rc_study_grid_destroy(gk);
    rc_study_grid_destroy(gw);
    rc_study_destroy(st);
    rc_vehicle_source_destroy(vs);
    return 0;
}
