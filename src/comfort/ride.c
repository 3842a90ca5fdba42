/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A simulated journey: road, speed history, time integration, and the saddle's
 * PSDs and ISO 2631-1 indices from the time history. */
#include "ridecomfort/ride.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_cdf.h>

#define ANALYSIS_DF 0.05 /* Hz, the frequency-domain analysis grid (rc_analysis_defaults) */

rc_ride_options rc_ride_defaults(void)
{
    rc_ride_options o;
    memset(&o, 0, sizeof o);
    o.duration = 60;
    o.lead_in = 3;
    o.a_max = 2;
    o.sweeps = 1;
    o.seed = 1;
    o.segment_s = 4;
    o.sample_rate = 400;
    o.hist_bins = 30;
    o.frequency_domain = true;
    o.road = rc_road_synth_defaults();
    return o;
}

void rc_ride_result_destroy(rc_ride_result *r)
{
    if (!r) return;
    rc_sim_result_destroy(r->sim);
    free(r->welch);
    free(r->fd_psd);
    free(r->hist_edges);
    free(r->hist_density);
    free(r->mission_density);
    rc_results_destroy(r->fd);
    rc_road_profile_destroy(r->profile);
    rc_speed_history_destroy(r->history);
    free(r);
}

/* Distance covered by the reference speed history (m). */
static double history_distance(const rc_speed_history *h)
{
    double s = 0;
    for (int i = 1; i < h->n; i++) s += 0.5 * (h->v[i] + h->v[i - 1]) * (h->t[i] - h->t[i - 1]);
    return s;
}

static double mission_cdf(const rc_speed_density *d, double v)
{
    if (v <= d->vmin) return 0;
    if (v >= d->vmax) return 1;
    if (d->kind == RC_SPEED_HISTOGRAM) {
        double F = 0;
        for (int i = 0; i < d->n_bins; i++) {
            double a = d->edges[i], b = fmin(d->edges[i + 1], v);
            if (b > a) F += d->density[i] * (b - a);
        }
        return F;
    }
    return gsl_cdf_beta_P((v - d->vmin) / (d->vmax - d->vmin), d->a, d->b);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Speed histogram of the analysed samples, the mission's bin means and the KS distance. */
static rc_status speed_stats(rc_ride_result *r, const rc_speed_density *d, int bins)
{
    const rc_sim_result *s = r->sim;
    int n = s->n - r->first;
    r->hist_n = bins;
    r->hist_edges = calloc((size_t)bins + 1, sizeof(double));
    r->hist_density = calloc((size_t)bins, sizeof(double));
    r->mission_density = calloc((size_t)bins, sizeof(double));
    double *v = malloc(sizeof(double) * (size_t)n);
    if (!r->hist_edges || !r->hist_density || !r->mission_density || !v) { free(v); return RC_ERR_NOMEM; }
    double w = (d->vmax - d->vmin) / bins;
    for (int i = 0; i <= bins; i++) r->hist_edges[i] = d->vmin + i * w;
    for (int i = 0; i < bins; i++)
        r->mission_density[i] = (mission_cdf(d, r->hist_edges[i + 1]) - mission_cdf(d, r->hist_edges[i])) / w;
    for (int i = 0; i < n; i++) {
        v[i] = s->speed[r->first + i];
        int b = (int)floor((v[i] - d->vmin) / w);
        if (b >= 0 && b < bins) r->hist_density[b] += 1.0 / (n * w);
        else if (b == bins && v[i] <= d->vmax + 1e-9) r->hist_density[bins - 1] += 1.0 / (n * w);
    }
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    double ks = 0;
    for (int i = 0; i < n; i++) {
        double F = mission_cdf(d, v[i]);
        ks = fmax(ks, fmax(fabs(F - (double)i / n), fabs(F - (double)(i + 1) / n)));
    }
    r->ks_distance = ks;
    free(v);
    return RC_OK;
}

/* ISO 2631-1 weighted rms and VDV of one output over the analysed samples. */
static rc_status weighted(const rc_ride_result *r, int out, rc_weighting w, double k, double *rms, double *vdv)
{
    const rc_sim_result *s = r->sim;
    double *y = malloc(sizeof(double) * (size_t)s->n);
    if (!y) return RC_ERR_NOMEM;
    rc_iir f = rc_weighting_iir(w, s->sample_rate);
    rc_iir_filter(&f, &s->acc[(size_t)out * s->n], y, s->n);
    double s2 = 0, s4 = 0, dt = 1 / s->sample_rate;
    int n = s->n - r->first;
    for (int i = r->first; i < s->n; i++) {
        double a = k * y[i];
        s2 += a * a;
        s4 += a * a * a * a * dt;
    }
    *rms = sqrt(s2 / n);
    *vdv = pow(s4, 0.25);
    free(y);
    return RC_OK;
}

static void extremes(rc_ride_result *r)
{
    const rc_sim_result *s = r->sim;
    int n = s->n - r->first, any = 0;
    for (int w = 0; w < 2; w++) {
        const double *tr = &s->travel[(size_t)w * s->n], *ld = &s->tyre_load[(size_t)w * s->n];
        r->travel_max[w] = -INFINITY;
        r->travel_min[w] = INFINITY;
        r->tyre_load_min[w] = INFINITY;
        double sum = 0, sum2 = 0;
        int off = 0;
        for (int i = r->first; i < s->n; i++) {
            r->travel_max[w] = fmax(r->travel_max[w], tr[i]);
            r->travel_min[w] = fmin(r->travel_min[w], tr[i]);
            r->tyre_load_min[w] = fmin(r->tyre_load_min[w], ld[i]);
            off += ld[i] <= 0;
            sum += ld[i];
            sum2 += ld[i] * ld[i];
        }
        double mean = sum / n;
        r->off_road[w] = (double)off / n;
        r->adhesion_time[w] = sqrt(fmax(0, sum2 / n - mean * mean)) / mean;
    }
    for (int i = r->first; i < s->n; i++)
        any += s->tyre_load[i] <= 0 || s->tyre_load[s->n + i] <= 0;
    r->off_road_any = (double)any / n;
}

static rc_status spectra(rc_ride_result *r, const rc_mission *ms, int nseg)
{
    const rc_sim_result *s = r->sim;
    int nfull = nseg / 2 + 1;
    r->df = s->sample_rate / nseg;
    r->n_f = (int)floor(ms->freq_max / r->df + 1e-9) + 1;
    if (r->n_f > nfull) r->n_f = nfull;
    r->welch = calloc((size_t)s->n_out * (size_t)r->n_f, sizeof(double));
    double *tmp = malloc(sizeof(double) * (size_t)nfull);
    if (!r->welch || !tmp) { free(tmp); return RC_ERR_NOMEM; }
    for (int o = 0; o < s->n_out; o++) {
        r->segments = rc_welch(&s->acc[(size_t)o * s->n + r->first], s->n - r->first, s->sample_rate,
                               nseg, nseg / 2, tmp);
        if (r->segments < 0) { free(tmp); return RC_ERR_NOMEM; }
        memcpy(&r->welch[(size_t)o * r->n_f], tmp, sizeof(double) * (size_t)r->n_f);
    }
    free(tmp);
    return RC_OK;
}

/* The frequency-domain mission mean on the Welch grid (every k-th point of an
 * analysis grid of spacing df / k, k = round(df / 0.05)). */
static rc_status frequency_domain(rc_ride_result *r, const rc_model *m, const rc_mission *ms,
                                  char *why, size_t nw)
{
    rc_analysis_options ao = rc_analysis_defaults();
    int k = (int)fmax(1, floor(r->df / ANALYSIS_DF + 0.5));
    ao.grid.df = r->df / k;
    ao.grid.n = (r->n_f - 1) * k + 1;
    ao.n_speeds = 1;
    ao.speeds[0] = rc_speed_mean(&ms->speed);
    ao.frf_speed = ao.speeds[0];
    ao.nyquist_speed = ao.speeds[0];
    rc_status st = rc_analyze(m, ms, 1, &ao, &r->fd, why, nw);
    if (st != RC_OK) return st;
    const rc_mission_result *mr = &r->fd->missions[0];
    r->fd_psd = calloc(2 * (size_t)r->n_f, sizeof(double));
    if (!r->fd_psd) return RC_ERR_NOMEM;
    int n_fd = r->fd->n_f;
    for (int i = 0; i < r->n_f; i++) {
        r->fd_psd[i] = mr->psd_mean[(size_t)r->fd->saddle_x * n_fd + i * k];
        r->fd_psd[r->n_f + i] = mr->psd_mean[(size_t)r->fd->saddle_z * n_fd + i * k];
    }
    r->I_frequency = mr->idx.index_I;
    r->vdv_estimated = rc_estimated_vdv(mr->idx.index_I, r->sim->n > r->first ?
                                        (r->sim->n - 1 - r->first) / r->sim->sample_rate : 0);
    return RC_OK;
}

static rc_status prepare(rc_ride_result *r, const rc_mission *ms, const rc_ride_options *o, double wheelbase)
{
    rc_status st = o->replay ? rc_speed_history_replay(o->replay, o->duration, o->lead_in, o->a_max, &r->history)
                             : rc_speed_history_create(&ms->speed, o->duration, o->lead_in, o->a_max, o->sweeps,
                                                       &r->history);
    if (st != RC_OK) return st;
    for (int i = 1; i < r->history->n; i++) {
        double a = fabs(r->history->v[i] - r->history->v[i - 1]) / (r->history->t[i] - r->history->t[i - 1]);
        if (r->history->t[i] > r->history->t[i - 1]) r->accel_max = fmax(r->accel_max, a);
    }
    rc_road_synth_options ro = o->road;
    ro.seed = o->seed;
    ro.length = history_distance(r->history) + wheelbase + 100; /* 10 m behind, margin ahead */
    return rc_road_synthesize(&ms->road, &ro, &r->profile);
}

/* The profile faded in over the lead-in: zero up to a point just ahead of the
 * front contact at the start (the trim is on a flat road), then a C1
 * smoothstep to the full profile over `ramp` m, so the journey starts without
 * an elevation step under either wheel. */
typedef struct {
    const rc_road_profile *p;
    double s0, ramp;
} faded_road;

static void faded_eval(const void *ctx, double s, double *w, double *slope)
{
    const faded_road *f = ctx;
    double u = (s - f->s0) / f->ramp;
    if (u <= 0) { *w = 0; *slope = 0; return; }
    rc_road_profile_eval(f->p, s, w, slope);
    if (u >= 1) return;
    double g = u * u * (3 - 2 * u), dg = 6 * u * (1 - u) / f->ramp;
    *slope = g * *slope + dg * *w;
    *w *= g;
}

static int find_output(const rc_sim_result *s, const char *name)
{
    for (int i = 0; i < s->n_out; i++)
        if (!strcmp(s->out_name[i], name)) return i;
    return -1;
}

static rc_status run(rc_ride_result *r, const rc_model *m, const rc_mission *ms, const rc_ride_options *o,
                     char *why, size_t nw)
{
    const rc_vehicle *v = rc_model_vehicle(m);
    rc_status st = prepare(r, ms, o, v->wheelbase);
    if (st != RC_OK) {
        if (!r->history && o->replay)
            snprintf(why, nw, "mission %s: the speed log cannot be replayed (%d samples)", ms->name, o->replay->n);
        else if (!r->history)
            snprintf(why, nw, "mission %s: a sweep over %g-%g m/s at most %g m/s^2 needs more than %g s, found %g s",
                     ms->name, ms->speed.vmin, ms->speed.vmax, o->a_max,
                     (ms->speed.vmax - ms->speed.vmin) / o->a_max * o->sweeps, o->duration);
        else
            snprintf(why, nw, "mission %s: the road profile could not be synthesised", ms->name);
        return st;
    }
    rc_sim_options so = rc_sim_defaults();
    so.duration = o->lead_in + o->duration;
    so.sample_rate = o->sample_rate;
    /* the front contact starts at 10 m + wheelbase; the fade ends when the rear
     * contact has covered 60 % of the lead-in distance */
    double lead_dist = o->lead_in * ms->speed.vmin;
    faded_road fr = { r->profile, 10 + v->wheelbase + 0.5, fmax(1.0, 0.6 * lead_dist - v->wheelbase - 0.5) };
    so.road = faded_eval;
    so.road_ctx = &fr;
    so.road_start = 10;
    so.speed = rc_speed_history_eval;
    so.speed_ctx = r->history;
    so.linear_elements = o->linear_elements;
    st = rc_simulate(m, &so, &r->sim, why, nw);
    if (st != RC_OK) return st;
    r->first = (int)floor(o->lead_in * o->sample_rate + 0.5);
    r->saddle_x = find_output(r->sim, "saddle_x");
    r->saddle_z = find_output(r->sim, "saddle_z");
    int nseg = (int)floor(o->segment_s * o->sample_rate + 0.5);
    if (r->saddle_x < 0 || r->saddle_z < 0 || nseg < 8 || nseg > r->sim->n - r->first) {
        snprintf(why, nw, "a saddle and a Welch segment of at most the duration are needed");
        return RC_ERR_INPUT;
    }
    if ((st = spectra(r, ms, nseg)) != RC_OK) return st;
    if ((st = weighted(r, r->saddle_x, ms->weight_x, ms->kx, &r->rms_x, &r->vdv_x)) != RC_OK) return st;
    if ((st = weighted(r, r->saddle_z, ms->weight_z, ms->kz, &r->rms_z, &r->vdv_z)) != RC_OK) return st;
    r->I_time = hypot(r->rms_x, r->rms_z);
    r->vdv_time = pow(pow(r->vdv_x, 4) + pow(r->vdv_z, 4), 0.25);
    extremes(r);
    if ((st = speed_stats(r, &ms->speed, o->hist_bins)) != RC_OK) return st;
    if (o->frequency_domain) return frequency_domain(r, m, ms, why, nw);
    return RC_OK;
}

rc_status rc_ride(const rc_model *m, const rc_mission *ms, const rc_ride_options *o,
                  rc_ride_result **out, char *why, size_t nw)
{
    *out = NULL;
    if (nw) why[0] = 0;
    rc_ride_result *r = calloc(1, sizeof *r);
    if (!r) return RC_ERR_NOMEM;
    rc_status st = run(r, m, ms, o, why, nw);
    if (st != RC_OK) { rc_ride_result_destroy(r); return st; }
    *out = r;
    return RC_OK;
}
