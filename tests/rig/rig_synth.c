/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rig_synth: a synthetic two-poster rig test of a vehicle file, written as
 * UFF dataset 58 (ASCII) with measurement noise and a coherence record per
 * FRF, plus the test description that maps its channels.
 *
 *   rig_synth VEHICLE.yaml OUT [--speed V] [--fmin F] [--fmax F] [--df D]
 *             [--averages N] [--seed S] [--magphase] [--uneven] [--no-coherence] [--exact]
 *             [--dip F0,F1,G2]
 *
 * writes OUT.uff and OUT.yaml. The FRFs are the model's at speed V (default
 * 20 m/s: the test description then says `speed: V`, a rig whose pads roll
 * the wheels), from every comfort output (node k+1 for comfort point k, X
 * direction 1, Z direction 3) and both dynamic tyre loads (nodes 201, 202,
 * force) to the front (node 101) and rear (node 102) pad displacement. Each
 * channel gets a coherence gamma^2(f) = 0.98 - 0.5 exp(-f / 0.6 Hz) (little
 * pad motion at low frequency) and the random error of an H1 estimate from
 * N averages (Bendat & Piersol, Random Data, 4th ed., eq. 9.90): relative
 * standard deviation e = sqrt(1 - gamma^2) / (|gamma| sqrt(2 N)) in
 * magnitude and e rad in phase, Gaussian, from GSL's MT19937 with the seed.
 * Default 0.1-25 Hz every 0.1 Hz, N = 40, seed 1; --exact leaves the noise out.
 * --dip lowers every channel's coherence to at most G2 from F0 to F1 Hz (a
 * band where the rig excites poorly; the noise grows with it). */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "ridecomfort/ridecomfort.h"
#include "ridecomfort/frf.h"

typedef struct {
    double speed, fmin, fmax, df;
    int averages;
    unsigned long seed;
    int magphase, uneven, coherence, exact;
    double dip[3];   /* F0, F1 (Hz), G2: coherence at most G2 on [F0, F1]; F1 < F0: none */
} synth_options;

static double coherence_at(const synth_options *o, double f)
{
    double g2 = 0.98 - 0.5 * exp(-f / 0.6);
    return f >= o->dip[0] && f <= o->dip[1] && g2 > o->dip[2] ? o->dip[2] : g2;
}

static void record6(FILE *o, int ftype, int id, int rnode, int rdir, int fnode, int fdir)
{
    fprintf(o, "%5d%10d%5d%10d %-10s%10d%4d %-10s%10d%4d\n", ftype, id, 1, 0, "NONE", rnode, rdir, "NONE", fnode, fdir);
}

static void axis(FILE *o, int type, const char *label, const char *units)
{
    fprintf(o, "%10d%5d%5d%5d %-20s %-20s\n", type, 0, 0, 0, label, units);
}

/* One dataset 58: complex double (type 6) FRF or real double (type 4) coherence. */
static void dataset(FILE *o, const synth_options *so, int n, const double *f, const double complex *y, const double *c,
                    int ftype, int id, int rnode, int rdir, int fnode, int fdir, bool load, const char *what)
{
    bool coh = c != NULL;
    fprintf(o, "%6d\n%6d\n%s\nrig_synth (ridecomfort tests)\n01-JAN-26 00:00:00\nNONE\nNONE\n", -1, 58, what);
    record6(o, ftype, id, rnode, rdir, fnode, fdir);
    fprintf(o, "%10d%10d%10d%13.5E%13.5E%13.5E\n", coh ? 4 : 6, n, so->uneven ? 0 : 1, so->uneven ? 0.0 : f[0],
            so->uneven ? 0.0 : so->df, 0.0);
    axis(o, 18, "Frequency", "Hz");
    if (coh) axis(o, 0, "Coherence", "");
    else if (load) axis(o, 13, "Force", "N");
    else axis(o, 12, "Acceleration", "m/s^2");
    if (coh) axis(o, 0, "NONE", "");
    else axis(o, 8, "Displacement", "m");
    axis(o, 0, "NONE", "NONE");
    int col = 0;
    for (int i = 0; i < n; i++) {
        double v[2] = { 0, 0 };
        int nv = coh ? 1 : 2;
        if (coh) v[0] = c[i];
        else if (so->magphase) { v[0] = cabs(y[i]); v[1] = carg(y[i]) * 180 / M_PI; }
        else { v[0] = creal(y[i]); v[1] = cimag(y[i]); }
        if (so->uneven) {
            /* Format(E13.5,2E20.12) per point (complex) or 2(E13.5,E20.12) (real) */
            fprintf(o, "%13.5E", f[i]);
            for (int k = 0; k < nv; k++) fprintf(o, "%20.12E", v[k]);
            if (!coh || (++col % 2) == 0 || i == n - 1) fputc('\n', o);
        } else {
            for (int k = 0; k < nv; k++) {
                fprintf(o, "%20.12E", v[k]);
                if (++col % 4 == 0) fputc('\n', o);
            }
        }
    }
    if (!so->uneven && col % 4) fputc('\n', o);
    fprintf(o, "%6d\n", -1);
}

static int parse(int argc, char **argv, synth_options *o, const char **veh, const char **out)
{
    *o = (synth_options){ 20, 0.1, 25, 0.1, 40, 1, 0, 0, 1, 0, { 1, 0, 1 } };
    *veh = *out = NULL;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "--speed") && v) { o->speed = atof(v); i++; }
        else if (!strcmp(a, "--fmin") && v) { o->fmin = atof(v); i++; }
        else if (!strcmp(a, "--fmax") && v) { o->fmax = atof(v); i++; }
        else if (!strcmp(a, "--df") && v) { o->df = atof(v); i++; }
        else if (!strcmp(a, "--averages") && v) { o->averages = atoi(v); i++; }
        else if (!strcmp(a, "--seed") && v) { o->seed = strtoul(v, NULL, 10); i++; }
        else if (!strcmp(a, "--magphase")) o->magphase = 1;
        else if (!strcmp(a, "--uneven")) o->uneven = 1;
        else if (!strcmp(a, "--no-coherence")) o->coherence = 0;
        else if (!strcmp(a, "--exact")) o->exact = 1;
        else if (!strcmp(a, "--dip") && v) {
            if (sscanf(v, "%lf,%lf,%lf", &o->dip[0], &o->dip[1], &o->dip[2]) != 3 || !(o->dip[2] > 0 && o->dip[2] <= 1)) {
                fprintf(stderr, "rig_synth: --dip F0,F1,G2 with 0 < G2 <= 1\n");
                return 2;
            }
            i++;
        }
        else if (a[0] != '-' && !*veh) *veh = a;
        else if (a[0] != '-' && !*out) *out = a;
        else { fprintf(stderr, "rig_synth: unknown argument '%s'\n", a); return 2; }
    }
    if (!*veh || !*out || !(o->speed > 0) || !(o->fmin > 0) || !(o->fmax > o->fmin) || !(o->df > 0) || o->averages < 1) {
        fprintf(stderr, "usage: rig_synth VEHICLE.yaml OUT [--speed V] [--fmin F] [--fmax F] [--df D] [--averages N] "
                "[--seed S] [--magphase] [--uneven] [--no-coherence] [--exact] [--dip F0,F1,G2]\n");
        return 2;
    }
    return 0;
}

/* The frequency axis: even steps, or (uneven) steps growing 1 % a point from df/2. */
static int axis_points(const synth_options *o, double *f, int cap)
{
    int n = 0;
    double x = o->fmin, step = o->df / 2;
    while (x <= o->fmax * (1 + 1e-12) && n < cap) {
        f[n++] = x;
        if (o->uneven) { x += step; step *= 1.01; }
        else x = o->fmin + n * o->df;
    }
    return n;
}

int main(int argc, char **argv)
{
    synth_options so;
    const char *veh, *base;
    if (parse(argc, argv, &so, &veh, &base)) return 2;
    rc_vehicle v;
    rc_diag_list d = { 0 };
    if (rc_config_load_vehicle(veh, &v, &d) != RC_OK) {
        for (size_t i = 0; i < d.n; i++) fprintf(stderr, "%s\n", rc_diag_format(&d, i));
        return 2;
    }
    rc_model *m;
    rc_trim t;
    rc_linear lin;
    rc_frf *fr;
    if (rc_model_create(&v, &m) != RC_OK || rc_trim_solve(m, so.speed, &t) != RC_OK) { fprintf(stderr, "rig_synth: no trim\n"); return 3; }
    rc_linearize(m, &t, RC_LINEARIZE_STEP, &lin);
    if (rc_frf_create(&lin, &fr) != RC_OK) { fprintf(stderr, "rig_synth: no FRF\n"); return 3; }
    int no = rc_frf_n_outputs(fr), cap = 100000;
    double *f = malloc((size_t)cap * sizeof *f);
    int n = axis_points(&so, f, cap);
    double complex *H = malloc((size_t)n * no * 2 * sizeof *H), *y = malloc((size_t)n * sizeof *y);
    double *c = malloc((size_t)n * sizeof *c);
    for (int i = 0; i < n; i++) rc_frf_eval(fr, f[i], &H[(size_t)i * no * 2]);
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, so.seed);
    char path[4096];
    snprintf(path, sizeof path, "%s.uff", base);
    FILE *o = fopen(path, "w");
    if (!o) { perror(path); return 1; }
    int id = 1;
    for (int out = 0; out < no; out++) {
        bool load = out >= lin.n_out;
        int node = load ? 201 + (out - lin.n_out) : 1 + out / 2, dir = load ? 3 : out % 2 ? 3 : 1;
        const char *name = load ? (out == lin.n_out ? "front_tyre_load" : "rear_tyre_load") : lin.out_name[out];
        for (int pad = 0; pad < 2; pad++) {
            for (int i = 0; i < n; i++) {
                double g2 = coherence_at(&so, f[i]);
                double e = so.exact ? 0 : sqrt(1 - g2) / (sqrt(g2) * sqrt(2.0 * so.averages));
                double dm = gsl_ran_gaussian(rng, e), dp = gsl_ran_gaussian(rng, e);
                y[i] = H[((size_t)i * no + out) * 2 + pad] * (1 + dm) * cexp(I * dp);
                c[i] = g2;
            }
            char what[160];
            snprintf(what, sizeof what, "%s / %s pad displacement", name, pad ? "rear" : "front");
            dataset(o, &so, n, f, y, NULL, 4, id++, node, dir, 101 + pad, 3, load, what);
            if (so.coherence) dataset(o, &so, n, f, NULL, c, 6, id++, node, dir, 101 + pad, 3, load, what);
        }
    }
    fclose(o);
    snprintf(path, sizeof path, "%s.yaml", base);
    o = fopen(path, "w");
    if (!o) { perror(path); return 1; }
    const char *slash = strrchr(base, '/');
    fprintf(o, "# Synthetic rig test written by tests/rig/rig_synth from %s:\n"
               "# its model FRFs at %g m/s, %g-%g Hz, with the random error of %d averages.\n",
            veh, so.speed, so.fmin, so.fmax, so.averages);
    fprintf(o, "data: %s.uff\n", slash ? slash + 1 : base);
    if (so.magphase) fprintf(o, "ordinate: magnitude_phase\n");
    fprintf(o, "wheelbase: %.6f   # m, between the pads (the trim wheelbase)\n", lin.wheelbase);
    fprintf(o, "speed: %g   # m/s, the pads roll the wheels at this surface speed\n", so.speed);
    fprintf(o, "static_tyre_load: [%.3f, %.3f]   # N, front, rear (load cells at rest)\n", lin.static_load[0], lin.static_load[1]);
    fprintf(o, "inputs:\n  front: {node: 101, direction: Z}\n  rear: {node: 102, direction: Z}\noutputs:\n");
    for (int out = 0; out < lin.n_out; out++)
        fprintf(o, "  %s: {node: %d, direction: %c}\n", lin.out_name[out], 1 + out / 2, out % 2 ? 'Z' : 'X');
    fprintf(o, "  front_tyre_load: {node: 201}\n  rear_tyre_load: {node: 202}\n");
    fclose(o);
    gsl_rng_free(rng);
    free(f); free(H); free(y); free(c);
    rc_frf_destroy(fr);
    rc_model_destroy(m);
    return 0;
}
