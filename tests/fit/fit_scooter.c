/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Fit of the reference scooter to Cossalter et al. (2006) (issue 10).
 *
 *   fit_scooter check VEHICLE.yaml [SOURCE_DIR] [--trends=1111]
 *       measure every target (targets.c) and print measured against paper;
 *       exit 0 when Table 1, Fig. 2, Fig. 4, Table 3 and the Fig. 12 trends
 *       marked '1' are met ('-': reported only), 1 otherwise.
 *   fit_scooter fit VEHICLE.yaml [SOURCE_DIR] [EVALS] [FIG12_WEIGHT] [OUT.yaml]
 *       GSL Nelder-Mead (nmsimplex2, restarted) over the parameters the paper
 *       does not give, each mapped into its stated range by
 *       x = lo + (hi - lo)(1 + sin u)/2, from the values in VEHICLE.yaml;
 *       prints the objective's progress, the fitted values (to paste into the
 *       vehicle file) and the target table; OUT.yaml: the fitted values as a
 *       vehicle file extending VEHICLE.yaml (give VEHICLE.yaml as an absolute
 *       path or one relative to OUT.yaml's folder).
 *   fit_scooter search VEHICLE.yaml SOURCE_DIR SEED STARTS EVALS_PER_START
 *                      POLISH_EVALS FIG12_WEIGHT SIGMA OUT.yaml
 *       multi-start: STARTS local fits in a fixed order (start 0 from the
 *       file, the others drawn by GSL's mt19937 seeded with SEED), each of
 *       EVALS_PER_START evaluations, then the best polished (run_search).
 *   fit_scooter reproduce START.yaml SOURCE_DIR EVALS FIG12_WEIGHT SHIPPED.yaml
 *       `fit` from START.yaml, then every fitted value against SHIPPED.yaml's
 *       (compare_shipped gives the tolerances); exit 1 on any difference.
 *
 * Reproducibility: nothing here is random but the seeded starts of `search`;
 * a local fit stops on a fixed number of evaluations or on a simplex size of
 * 1e-4 (in u) and restarts until a round gains less than 1e-4 (1 + J), so the
 * same binary on the same inputs gives bit-identical values. How
 * vehicles/scooter150.yaml was produced, and the test that reruns its last
 * stage, are in tests/fit/meson.build and README.md.
 *
 * The paper gives the suspension settings (17650 / 16000 N/m, 750 / 1350
 * N s/m) and the results; everything in `params` below is fitted within the
 * range and source noted beside it. The objective sums squared residuals
 * scaled by the tolerances of issue 10, a steeper penalty once a residual
 * passes 80 % of its tolerance, one-sided penalties for the FRF magnitude
 * limits and for the Fig. 12 trends (margins of 1 % of I0), and plausibility
 * penalties (dry mass, spring and damper installed lengths). Deterministic:
 * the same inputs give the same result. Run it niced: it is CPU-bound. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_multimin.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "ridecomfort/study.h"
#include "targets.h"

/* A fitted parameter: a vehicle-file key path of the design-study engine
 * (study.h), or the rider's centre of mass relative to the saddle. */
enum { PATH, RIDER_DX, RIDER_DZ };

typedef struct {
    const char *path;
    int kind;
    double lo, hi;
    const char *source;
} param;

static const param params[] = {
    { "geometry.caster_angle", PATH, 0.40, 0.52, "scooter rake 23-30 deg (Cossalter, Motorcycle Dynamics, 2006, ch. 1)" },
    { "geometry.fork_offset", PATH, 0.020, 0.060, "trail 0.08-0.12 m with a 14 in wheel (same)" },
    { "geometry.swingarm_pivot[0]", PATH, 0.25, 0.45, "engine-unit pivot under the floorboard, 0.25-0.45 m ahead of the rear axle" },
    { "geometry.swingarm_pivot[1]", PATH, 0.30, 0.50, "pivot height of scooter engine units" },
    { "bodies.frame.mass", PATH, 60, 100, "108-130 kg kerb mass of 150 cc scooters less engine unit and wheels" },
    { "bodies.frame.center_of_mass[0]", PATH, 0.45, 0.80, "between the axles: body and floorboard" },
    { "bodies.frame.center_of_mass[1]", PATH, 0.45, 0.75, "body mass centre height" },
    { "bodies.frame.pitch_inertia", PATH, 5, 25, "m (0.3-0.5 m)^2 for 60-100 kg" },
    { "bodies.rider.center_of_mass[0]", RIDER_DX, -0.12, 0.08, "minus saddle x: seated upright, trunk over or just behind the hip" },
    { "bodies.rider.center_of_mass[1]", RIDER_DZ, 0.22, 0.34, "minus saddle z: seated centre of mass above the seat" },
    { "bodies.rider.pitch_inertia", PATH, 7, 14, "seated adult about its centre of mass (de Leva 1996 segment data)" },
    { "bodies.swingarm.mass", PATH, 20, 32, "engine, CVT and rear brake of 125-150 cc units" },
    { "bodies.swingarm.center_of_mass[0]", PATH, 0.00, 0.25, "between axle and pivot" },
    { "bodies.swingarm.center_of_mass[1]", PATH, 0.22, 0.35, "near axle height" },
    { "bodies.swingarm.pitch_inertia", PATH, 0.3, 3, "m (0.1-0.3 m)^2" },
    { "bodies.fork.mass", PATH, 2.5, 5, "sliders, calliper and mudguard" },
    { "wheels.front.mass", PATH, 5, 9, "14 in rim, tyre and disc" },
    { "wheels.rear.mass", PATH, 7, 11, "13 in rim and tyre (the hub is in the engine unit)" },
    { "suspension.front.preload", PATH, 0, 300, "fork spring preload" },
    { "suspension.rear.preload", PATH, 0, 600, "rear spring preload" },
    { "suspension.rear.upper_mount[0]", PATH, -0.30, 0.15, "spring top on the frame" },
    { "suspension.rear.upper_mount[1]", PATH, 0.45, 0.85, "" },
    { "suspension.rear.lower_mount[0]", PATH, -0.15, 0.10, "spring bottom on the engine unit near the axle" },
    { "suspension.rear.lower_mount[1]", PATH, 0.15, 0.40, "" },
    { "suspension.rear.damper_upper_mount[0]", PATH, -0.30, 0.15, "damper top on the frame" },
    { "suspension.rear.damper_upper_mount[1]", PATH, 0.45, 0.85, "" },
    { "suspension.rear.damper_lower_mount[0]", PATH, -0.15, 0.10, "damper bottom on the engine unit" },
    { "suspension.rear.damper_lower_mount[1]", PATH, 0.15, 0.40, "" },
    { "tyres.front.radial_stiffness", PATH, 80e3, 200e3, "scooter tyres 100/80-14 .. 120/70-13 at 2 bar" },
    { "tyres.front.radial_damping", PATH, 0, 300, "tyre structural damping" },
    { "tyres.rear.radial_stiffness", PATH, 80e3, 200e3, "same" },
    { "tyres.rear.radial_damping", PATH, 0, 300, "same" },
    { "comfort_points.saddle.position[0]", PATH, 0.50, 0.85, "rider's hip point on 150 cc scooters, 40-65 % of the wheelbase" },
    { "comfort_points.saddle.position[1]", PATH, 0.65, 0.82, "saddle height 0.75-0.80 m less the seat foam" },
};
#define NP ((int)(sizeof params / sizeof *params))
#define SADDLE_X (NP - 2) /* comfort_points.saddle.position, the last two */
#define SADDLE_Z (NP - 1)

typedef struct {
    rc_vehicle_source *src;
    double x[NP];      /* current values (rider ones relative to the saddle) */
    rc_targets_ctx ctx;
    double fig12_weight;
    long evals;
    double best;
} fit_state;

static double map(const param *p, double u) { return p->lo + (p->hi - p->lo) * 0.5 * (1 + sin(u)); }

/* the vehicle for values x: the file with every parameter as an override */
static rc_status build(const fit_state *s, const double *x, rc_vehicle *v)
{
    rc_override ov[NP];
    for (int i = 0; i < NP; i++) {
        double val = x[i];
        if (params[i].kind == RIDER_DX) val += x[SADDLE_X];
        if (params[i].kind == RIDER_DZ) val += x[SADDLE_Z];
        ov[i] = (rc_override){ params[i].path, val, "fit", 0, 0 };
    }
    rc_diag_list d = { 0 };
    rc_status st = rc_vehicle_source_apply(s->src, ov, NP, v, &d);
    rc_diag_list_clear(&d);
    return st;
}

/* absolute value of parameter i (the rider's relative to the saddle) */
static double absolute(const double *x, int i)
{
    return x[i] + (params[i].kind == RIDER_DX ? x[SADDLE_X] : params[i].kind == RIDER_DZ ? x[SADDLE_Z] : 0);
}

static double sq(double x) { return x * x; }
static double hinge(double x) { return x > 0 ? x * x : 0; }
/* a windowed target: centred square plus a steep wall past 80 % of the tolerance */
static double windowed(double err, double tol) { return sq(err / tol) + 20 * hinge(fabs(err / tol) - 0.8); }

static double plausibility(const rc_vehicle *v)
{
    double dry = v->frame.mass + v->swingarm.mass + v->fork.mass + v->front_wheel.mass + v->rear_wheel.mass;
    double pen = hinge((105 - dry) / 5) + hinge((dry - 135) / 5); /* 150 cc kerb mass 110-130 kg */
    double ls = hypot(v->rear.upper_mount.x - v->rear.lower_mount.x, v->rear.upper_mount.z - v->rear.lower_mount.z);
    double ld = hypot(v->rear.damper_upper_mount.x - v->rear.damper_lower_mount.x,
                      v->rear.damper_upper_mount.z - v->rear.damper_lower_mount.z);
    /* scooter shocks 0.28-0.40 m eye to eye */
    pen += hinge((0.25 - ls) / 0.02) + hinge((ls - 0.45) / 0.02) + hinge((0.25 - ld) / 0.02) + hinge((ld - 0.45) / 0.02);
    return 10 * pen;
}

static double objective(const fit_state *s, const rc_measured *o)
{
    double J = 0;
    for (int k = 0; k < 4; k++) {
        J += windowed((o->mode_hz[k] - rc_paper_mode_hz[k]) / rc_paper_mode_hz[k], RC_TOL_MODE_HZ);
        J += windowed(o->mode_zeta[k] - rc_paper_mode_zeta[k], RC_TOL_MODE_ZETA);
    }
    for (int k = 0; k < 2; k++)
        J += isnan(o->hzf_peak[k]) ? 100 : windowed(o->hzf_peak[k] - rc_paper_hzf_peaks[k], RC_TOL_PEAK_HZ);
    J += 10 * hinge((0.15 - o->hxr_fall) / 0.05) + 10 * hinge((0.15 - o->hxr_rise) / 0.05);
    J += 10 * hinge((o->max_frf - 780) / 40) + 10 * hinge((o->max_corr - 1350) / 60);
    for (int k = 0; k < 4; k++) J += windowed((o->I0[k] - rc_paper_I0[k]) / rc_paper_I0[k], RC_TOL_I0);
    double r[4] = { o->I0[2] / o->I0[1], o->I0[3] / o->I0[1], o->Q0[2] / o->Q0[1], o->Q0[3] / o->Q0[1] };
    double rp[4] = { rc_paper_I0[2] / rc_paper_I0[1], rc_paper_I0[3] / rc_paper_I0[1],
                     rc_paper_Q0[2] / rc_paper_Q0[1], rc_paper_Q0[3] / rc_paper_Q0[1] };
    for (int k = 0; k < 4; k++) J += windowed((r[k] - rp[k]) / rp[k], RC_TOL_RATIO);
    for (int k = 0; k < 4; k++) J += s->fig12_weight * hinge((0.01 - o->trend[k]) / 0.005);
    /* the missions need a trim off the stops at 5 and 35 m/s: travel 5-95 % of the stroke */
    for (int sp = 0; sp < 2; sp++)
        for (int k = 0; k < 2; k++) {
            double tr = o->travel[sp][k];
            J += isnan(tr) ? 100 : 10 * (hinge((RC_MIN_TRAVEL - tr) / 0.02) + hinge((tr - 1 + RC_MIN_TRAVEL) / 0.02));
        }
    return J;
}

static double value_at(fit_state *s, const double *x)
{
    rc_vehicle v;
    rc_measured o;
    s->evals++;
    if (build(s, x, &v) != RC_OK) return 1e6;
    double J = rc_targets_measure(&s->ctx, &v, &o) != RC_OK ? 1e6 : objective(s, &o) + plausibility(&v);
    return isfinite(J) ? J : 1e6;
}

static double f_eval(const gsl_vector *u, void *vs)
{
    fit_state *s = vs;
    double x[NP];
    for (int i = 0; i < NP; i++) x[i] = map(&params[i], gsl_vector_get(u, i));
    double J = value_at(s, x);
    if (!isfinite(J)) J = 1e6;
    if (J < s->best) s->best = J;
    return J;
}

/* u (unbounded) for the values x: x = lo + (hi - lo)(1 + sin u)/2 inverted */
static void to_u(const double *x, gsl_vector *u)
{
    for (int i = 0; i < NP; i++) {
        const param *p = &params[i];
        double t = 2 * (x[i] - p->lo) / (p->hi - p->lo) - 1;
        if (t < -1 || t > 1) {
            fprintf(stderr, "%s = %g is outside its range [%g, %g]\n", p->path, x[i], p->lo, p->hi);
            t = fmax(-1, fmin(1, t));
        }
        gsl_vector_set(u, i, asin(t));
    }
}

/* Nelder-Mead (nmsimplex2) from u, in place, for at most `budget` more
 * evaluations; restarted with steps 0.4 and 0.15 alternately until a round
 * gains less than 1e-4 (1 + J) or the budget is spent; returns J at u. */
static double local_fit(fit_state *s, gsl_vector *u, long budget, bool verbose)
{
    gsl_vector *step = gsl_vector_alloc(NP);
    gsl_multimin_function fn = { f_eval, NP, s };
    long stop = s->evals + budget;
    double end = f_eval(u, s);
    for (int round = 0; s->evals < stop; round++) {
        gsl_vector_set_all(step, round % 2 ? 0.15 : 0.4);
        gsl_multimin_fminimizer *mz = gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, NP);
        gsl_multimin_fminimizer_set(mz, &fn, u, step);
        double start = end;
        int it = 0;
        for (; s->evals < stop; it++) {
            if (gsl_multimin_fminimizer_iterate(mz)) break;
            if (gsl_multimin_fminimizer_size(mz) < 1e-4) break;
            if (verbose && it % 500 == 0) fprintf(stderr, "round %d, %ld evaluations: J = %.6g\n", round, s->evals, mz->fval);
        }
        if (it > 0 && mz->fval < start) { /* fval is set by iterate only */
            gsl_vector_memcpy(u, gsl_multimin_fminimizer_x(mz));
            end = mz->fval;
        }
        gsl_multimin_fminimizer_free(mz);
        if (verbose) fprintf(stderr, "round %d done: J %.6g -> %.6g (%ld evaluations)\n", round, start, end, s->evals);
        if (round > 0 && start - end < 1e-4 * (1 + end)) break;
    }
    gsl_vector_free(step);
    return end;
}

static void print_values(const fit_state *s)
{
    printf("# fitted values (%ld evaluations); as --set overrides:\n", s->evals);
    for (int i = 0; i < NP; i++) {
        double val = absolute(s->x, i);
        printf("%s=%.4g   # %.4g in [%g, %g]%s %s\n", params[i].path, val, s->x[i], params[i].lo, params[i].hi,
               params[i].kind == PATH ? "" : " (relative to the saddle)", params[i].source);
    }
}

static int run_fit(fit_state *s, long max_evals)
{
    gsl_vector *u = gsl_vector_alloc(NP);
    to_u(s->x, u);
    local_fit(s, u, max_evals, true);
    for (int i = 0; i < NP; i++) s->x[i] = map(&params[i], gsl_vector_get(u, i));
    gsl_vector_free(u);
    print_values(s);
    return 0;
}

/* Multi-start: start 0 is the file's values; start j > 0 draws every u_i
 * from the seeded generator (GSL mt19937, SEED): the file's u_i plus a normal
 * deviate of standard deviation SIGMA, or (SIGMA 0) uniformly over the whole
 * range. Starts run
 * in order, each a local fit of `per_start` evaluations; the best (lowest J,
 * the earlier on a tie) is then polished with `polish` evaluations. */
static int run_search(fit_state *s, unsigned long seed, int starts, long per_start, long polish, double sigma)
{
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, seed);
    gsl_vector *u0 = gsl_vector_alloc(NP), *u = gsl_vector_alloc(NP), *best = gsl_vector_alloc(NP);
    to_u(s->x, u0);
    double bestJ = INFINITY;
    int bestj = -1;
    for (int j = 0; j < starts; j++) {
        for (int i = 0; i < NP; i++) {
            double a = j == 0 ? gsl_vector_get(u0, i)
                       : sigma > 0 ? gsl_vector_get(u0, i) + gsl_ran_gaussian(r, sigma) : asin(2 * gsl_rng_uniform(r) - 1);
            gsl_vector_set(u, i, a);
        }
        double J = local_fit(s, u, per_start, false);
        fprintf(stderr, "start %d: J = %.6g (%ld evaluations)\n", j, J, s->evals);
        if (J < bestJ) {
            bestJ = J;
            bestj = j;
            gsl_vector_memcpy(best, u);
        }
    }
    fprintf(stderr, "best start %d, J = %.6g; polishing\n", bestj, bestJ);
    local_fit(s, best, polish, true);
    for (int i = 0; i < NP; i++) s->x[i] = map(&params[i], gsl_vector_get(best, i));
    gsl_vector_free(u0);
    gsl_vector_free(u);
    gsl_vector_free(best);
    gsl_rng_free(r);
    print_values(s);
    return 0;
}

/* the fitted values as a vehicle file extending `base`: nested mappings from
 * the key paths, each point's [0] and [1] (consecutive in params) as [x, z] */
static int write_vehicle(const char *path, const char *base, const double *x)
{
    FILE *fp = fopen(path, "w");
    if (!fp) return -1;
    fprintf(fp, "# fit_scooter: the fitted values over %s\nextends: %s\n", base, base);
    char prev[4][64] = { "", "", "", "" };
    for (int i = 0; i < NP; i++) {
        char key[128], part[4][64];
        snprintf(key, sizeof key, "%s", params[i].path);
        char *br = strchr(key, '[');
        if (br) *br = 0;
        int n = 0;
        for (char *t = strtok(key, "."); t && n < 4; t = strtok(NULL, ".")) snprintf(part[n++], 64, "%s", t);
        int same = 0;
        while (same < n - 1 && !strcmp(part[same], prev[same])) same++;
        for (int k = same; k < n - 1; k++) fprintf(fp, "%*s%s:\n", 2 * k, "", part[k]);
        if (br) {
            fprintf(fp, "%*s%s: [%.17g, %.17g]\n", 2 * (n - 1), "", part[n - 1], absolute(x, i), absolute(x, i + 1));
            i++;
        } else {
            fprintf(fp, "%*s%s: %.17g\n", 2 * (n - 1), "", part[n - 1], absolute(x, i));
        }
        for (int k = 0; k < 4; k++) snprintf(prev[k], 64, "%s", k < n ? part[k] : "");
    }
    return fclose(fp) == 0 ? 0 : -1;
}

/* `reproduce`: the fitted values (absolute) against those of the shipped
 * file; each must agree within 5e-4 of its value (the shipped file rounds to
 * 4 significant digits) plus 1e-3 of its range (room for another compiler or
 * libm taking a slightly different Nelder-Mead path). */
static bool compare_shipped(const fit_state *s, const char *shipped)
{
    rc_vehicle_source *ref;
    rc_diag_list d = { 0 };
    if (rc_vehicle_source_load(shipped, &ref, &d) != RC_OK) {
        rc_diag_list_clear(&d);
        fprintf(stderr, "cannot load %s\n", shipped);
        return false;
    }
    bool all = true;
    printf("%-40s %12s %12s %10s\n", "parameter", "refitted", "shipped", "tolerance");
    for (int i = 0; i < NP; i++) {
        double want = NAN, got = absolute(s->x, i);
        bool have = rc_vehicle_source_value(ref, params[i].path, &want);
        double tol = 5e-4 * fabs(want) + 1e-3 * (params[i].hi - params[i].lo);
        bool ok = have && fabs(got - want) <= tol;
        all = all && ok;
        printf("%-40s %12.6g %12.6g %10.3g %s\n", params[i].path, got, want, tol, ok ? "ok" : "FAIL");
    }
    rc_vehicle_source_destroy(ref);
    return all;
}

/* the starting values: the file's, rider ones relative to the saddle */
static bool start_values(fit_state *s)
{
    for (int i = 0; i < NP; i++)
        if (!rc_vehicle_source_value(s->src, params[i].path, &s->x[i])) {
            fprintf(stderr, "the vehicle file does not give %s\n", params[i].path);
            return false;
        }
    for (int i = 0; i < NP; i++) {
        if (params[i].kind == RIDER_DX) s->x[i] -= s->x[SADDLE_X];
        if (params[i].kind == RIDER_DZ) s->x[i] -= s->x[SADDLE_Z];
    }
    return true;
}

int main(int argc, char **argv)
{
    bool search = argc > 1 && !strcmp(argv[1], "search"), repro = argc > 1 && !strcmp(argv[1], "reproduce");
    if (argc < 3 || (strcmp(argv[1], "check") && strcmp(argv[1], "fit") && !search && !repro) || (search && argc < 11) ||
        (repro && argc < 7)) {
        fprintf(stderr, "usage: fit_scooter fit VEHICLE.yaml [SOURCE_DIR] [EVALS] [FIG12_WEIGHT] [OUT.yaml]\n"
                        "       fit_scooter search VEHICLE.yaml SOURCE_DIR SEED STARTS EVALS_PER_START POLISH_EVALS "
                        "FIG12_WEIGHT SIGMA OUT.yaml\n"
                        "       fit_scooter reproduce START.yaml SOURCE_DIR EVALS FIG12_WEIGHT SHIPPED.yaml\n"
                        "       fit_scooter check VEHICLE.yaml [SOURCE_DIR] [--trends=1111]\n");
        return 2;
    }
    const char *src = argc > 3 ? argv[3] : RC_SOURCE_DIR;
    static fit_state s;
    rc_diag_list d = { 0 };
    rc_vehicle v;
    if (rc_vehicle_source_load(argv[2], &s.src, &d) != RC_OK || !start_values(&s) || build(&s, s.x, &v) != RC_OK) {
        fprintf(stderr, "cannot load %s\n", argv[2]);
        return 2;
    }
    s.fig12_weight = search ? atof(argv[8]) : argc > 5 ? atof(argv[5]) : 10;
    s.best = INFINITY;
    if (rc_targets_setup(&s.ctx, src, &v) != RC_OK) {
        fprintf(stderr, "cannot set up the targets for %s\n", argv[2]);
        return 2;
    }
    int rc = 0;
    if (!strcmp(argv[1], "fit")) {
        rc = run_fit(&s, argc > 4 ? atol(argv[4]) : 20000);
        if (argc > 6 && write_vehicle(argv[6], argv[2], s.x) != 0) {
            fprintf(stderr, "cannot write %s\n", argv[6]);
            rc = 1;
        }
    } else if (repro) {
        run_fit(&s, atol(argv[4]));
        if (!compare_shipped(&s, argv[6])) rc = 1;
    } else if (search) {
        rc = run_search(&s, strtoul(argv[4], NULL, 10), atoi(argv[5]), atol(argv[6]), atol(argv[7]), atof(argv[9]));
        if (write_vehicle(argv[10], argv[2], s.x) != 0) {
            fprintf(stderr, "cannot write %s\n", argv[10]);
            rc = 1;
        }
    }
    fflush(stdout);
    rc_measured o;
    if (build(&s, s.x, &v) != RC_OK || rc_targets_measure(&s.ctx, &v, &o) != RC_OK) {
        fprintf(stderr, "%s: no trim, unstable or no modes\n", argv[2]);
        rc = 1;
    } else {
        unsigned trends;
        bool all = rc_targets_report(stdout, &o, &trends);
        /* check --trends=1-11: '1' = Fig. 12 trend k must hold, '-' = reported only */
        const char *req = !search && !repro && argc > 4 && !strncmp(argv[4], "--trends=", 9) ? argv[4] + 9 : "1111";
        for (int k = 0; k < 4 && req[k]; k++)
            if (req[k] == '1' && !(trends & (1u << k))) all = false;
        printf("objective %.6g, plausibility %.6g\n", objective(&s, &o), plausibility(&v));
        printf("Fig. 12 main-road I0: ref %.2f; front damping 500/1000: %.2f/%.2f; rear damping 1000/1800: %.2f/%.2f; "
               "front stiffness 10 kN/m: %.2f; rear stiffness", o.I0_ref_main, o.I0_cf[0], o.I0_cf[1], o.I0_cr[0],
               o.I0_cr[1], o.I0_kf10);
        for (int i = 0; i < RC_FIG12_NKR; i++) printf(" %.0f: %.2f", rc_fig12_kr[i] / 1000, o.I0_kr[i]);
        printf("\nmodes: bounce %.3f Hz %.1f %%, pitch %.3f Hz %.1f %%, rear hop %.3f Hz %.1f %%, front hop %.3f Hz %.1f %%; "
               "|H_x,r| peak %.3f Hz, steepest fall %.3g /Hz\n", o.mode_hz[0], 100 * o.mode_zeta[0], o.mode_hz[1],
               100 * o.mode_zeta[1], o.mode_hz[2], 100 * o.mode_zeta[2], o.mode_hz[3], 100 * o.mode_zeta[3],
               o.hxr_peak_hz, o.hxr_fall);
        if (!strcmp(argv[1], "check") && !all) rc = 1;
    }
    rc_targets_teardown(&s.ctx);
    rc_vehicle_source_destroy(s.src);
    return rc;
}
