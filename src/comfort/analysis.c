/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The analysis pipeline: trim and linearise at the needed speeds, FRFs on a
 * grid, correlated FRFs and speed PSDs, mission means, indices. */
#include <complex.h>
#include "ridecomfort/analysis.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

rc_analysis_options rc_analysis_defaults(void)
{
    rc_analysis_options o;
    memset(&o, 0, sizeof o);
    o.grid.n = 401;
    o.grid.df = 0.05;
    o.frf_speed = 20;
    o.n_speeds = 3;
    o.speeds[0] = 5;
    o.speeds[1] = 20;
    o.speeds[2] = 35;
    o.nyquist_freq = 13.2;
    o.nyquist_speed = 20;
    o.relin_nodes = 24;
    return o;
}

/* Speed nodes of mission m summed over the grid: the trapezoid of the counts
 * at the first and last frequency (the count grows linearly with f). */
static double mission_nodes(const rc_mission *m, rc_grid g, double p, double *v, double *w)
{
    double f1 = g.df, f2 = (g.n - 1) * g.df;
    double n1 = rc_speed_nodes(m, f1, p, v, w), n2 = rc_speed_nodes(m, f2, p, v, w);
    return 0.5 * (n1 + n2) * (g.n - 1);
}

rc_status rc_analysis_work(const rc_mission *missions, int n_missions, const rc_analysis_options *opt,
                           double designs, double wheelbase_m, rc_work *out)
{
    memset(out, 0, sizeof *out);
    double *v = malloc(RC_MAX_SPEED_NODES * sizeof *v), *w = malloc(RC_MAX_SPEED_NODES * sizeof *w);
    if (!v || !w) { free(v); free(w); return RC_ERR_NOMEM; }
    double nf = opt->grid.n, no = RC_FRF_MAX_OUT;
    double e = nf * (1 + opt->n_speeds + (opt->relinearize ? opt->relin_nodes * n_missions : 0));
    for (int k = 0; k < n_missions; k++) e += mission_nodes(&missions[k], opt->grid, wheelbase_m + 0.5, v, w);
    e += designs * nf * (1 + n_missions);
    free(v);
    free(w);
    out->evaluations = e;
    /* H (n_f x n_out x 2 complex) once and per mission linearisation; per mission
     * three n_f x n_out arrays and the weights; per speed two n_f x n_out arrays */
    double per_mission = nf * no * 2 * 16 + 3 * nf * no * 8 + nf * (8 + 16 + 16 * 9);
    out->bytes = nf * no * 2 * 16 + n_missions * per_mission + opt->n_speeds * 2 * nf * no * 8;
    return RC_OK;
}

/* What failed in the modes: the speed, and for an unstable vehicle the
 * growing mode (the status text itself is the caller's). */
static void modes_why(const rc_modes *md, rc_status st, double speed, char *why, size_t n)
{
    snprintf(why, n, "at %g m/s", speed);
    for (int i = 0; st == RC_ERR_UNSTABLE && i < md->n; i++)
        if (md->mode[i].eigen_re > 0) {
            snprintf(why, n, "at %g m/s mode '%s' has eigenvalue %.4g%+.4gi 1/s (positive real part)", speed,
                     md->mode[i].name, md->mode[i].eigen_re, md->mode[i].eigen_im);
            break;
        }
}

/* Trim and linearise at a speed; names the speed on failure. */
static rc_status linear_at(const rc_model *m, double speed, const rc_state *guess, rc_trim *t,
                           rc_linear *lin, char *why, size_t n)
{
    rc_status st = rc_trim_solve_from(m, speed, guess, t);
    if (st != RC_OK) {
        snprintf(why, n, "%s", t->message);
        return st;
    }
    return rc_linearize(m, t, RC_LINEARIZE_STEP, lin);
}

static rc_status frf_grid(const rc_linear *lin, rc_grid g, double complex *H, char *why, size_t n,
                          double speed)
{
    rc_frf *f;
    rc_status st = rc_frf_create(lin, &f);
    if (st != RC_OK) {
        snprintf(why, n, "at %g m/s", speed);
        return st;
    }
    int no = rc_frf_n_outputs(f);
    for (int i = 0; i < g.n; i++) rc_frf_eval(f, i * g.df, &H[(size_t)i * no * 2]);
    rc_frf_destroy(f);
    return RC_OK;
}

/* Column k (0 front, 1 rear) of output o from an n_f × n_out × 2 array. */
static void column(const double complex *H, int nf, int no, int o, int k, double complex *out)
{
    for (int i = 0; i < nf; i++) out[i] = H[((size_t)i * no + o) * 2 + k];
}

static rc_weighting point_weighting(const rc_mission *ms, const char *out_name)
{
    size_t l = strlen(out_name);
    bool z = l > 2 && out_name[l - 1] == 'z';
    if (!strncmp(out_name, "handlebar", 9)) return ms->weight_hand;
    if (!strncmp(out_name, "footpeg", 7)) return RC_WK; /* ISO 2631-1 Table 1: feet, all axes */
    return z ? ms->weight_z : ms->weight_x;
}

void rc_results_destroy(rc_results *r)
{
    if (!r) return;
    for (int i = 0; i < r->n_missions; i++) {
        rc_mission_result *mr = &r->missions[i];
        free(mr->point_rms);
        free(mr->wa);
        free(mr->w);
        free(mr->psd_mean);
        free(mr->psd_nowb);
        free(mr->psd_weighted);
    }
    free(r->missions);
    free(r->coherence);
    free(r->low_coherence);
    free(r->H);
    free(r->corr_mag);
    free(r->road_psd);
    free(r->acc_psd);
    free(r);
}

/* Saddle PSDs of one mission by quadrature over fixed speed nodes, with the
 * FRF linearised either at each node or at the mission mean speed; the
 * difference of the two isolates the effect of re-linearising. */
static rc_status relinearized(const rc_model *m, const rc_results *r, const rc_analysis_options *opt,
                              rc_mission_result *mr, const double complex *Hmean,
                              const rc_trim *tmean, char *why, size_t n)
{
    rc_mission fixed = mr->mission;
    fixed.quad_panels = opt->relin_nodes / 8 > 0 ? opt->relin_nodes / 8 : 1;
    int nf = r->n_f, no = r->n_out;
    rc_grid grid = { nf, r->df };
    double *v = malloc(RC_MAX_SPEED_NODES * sizeof *v), *w = malloc(RC_MAX_SPEED_NODES * sizeof *w);
    double complex *H = malloc((size_t)nf * no * 2 * sizeof *H);
    double complex *hf = malloc((size_t)nf * sizeof *hf), *hr = malloc((size_t)nf * sizeof *hr);
    double *g = malloc((size_t)nf * sizeof *g), *acc = calloc(4 * (size_t)nf, sizeof *acc);
    rc_status st = (v && w && H && hf && hr && g && acc) ? RC_OK : RC_ERR_NOMEM;
    int nn = st == RC_OK ? rc_speed_nodes(&fixed, 0, 0, v, w) : 0;
    for (int j = 0; j < nn && st == RC_OK; j++) {
        rc_trim t;
        rc_linear lin;
        st = linear_at(m, v[j], &tmean->state, &t, &lin, why, n);
        if (st == RC_OK) st = frf_grid(&lin, grid, H, why, n, v[j]);
        for (int a = 0; a < 2 && st == RC_OK; a++) {
            int o = a ? r->saddle_z : r->saddle_x;
            const double complex *src[2] = { H, Hmean };
            double p[2] = { t.wheelbase, tmean->wheelbase };
            for (int which = 0; which < 2; which++) {
                column(src[which], nf, no, o, 0, hf);
                column(src[which], nf, no, o, 1, hr);
                rc_speed_psd(nf, r->df, hf, hr, p[which], v[j], &mr->mission.road, g);
                for (int i = 0; i < nf; i++) acc[(2 * which + a) * nf + i] += w[j] * g[i];
            }
        }
    }
    if (st == RC_OK) {
        rc_indices a = rc_indices_compute(&mr->mission, nf, r->df, acc, acc + nf);
        rc_indices b = rc_indices_compute(&mr->mission, nf, r->df, acc + 2 * nf, acc + 3 * nf);
        mr->relinearized = true;
        mr->relin_I0 = a.index_I0;
        mr->relin_Q0 = a.index_Q0;
        mr->fixed_I0 = b.index_I0;
        mr->fixed_Q0 = b.index_Q0;
    }
    free(v); free(w); free(H); free(hf); free(hr); free(g); free(acc);
    return st;
}

/* Measured FRFs: the share of mr's I^2 from the frequencies where a saddle
 * channel of the axis has a low coherence (the mean PSD kept only there). */
static rc_status low_coherence_share(const rc_results *r, rc_mission_result *mr)
{
    int nf = r->n_f;
    mr->low_coherence_share = 0;
    if (!r->measured || !r->coherence || !(mr->idx.index_I > 0)) return RC_OK;
    double *g = malloc(2 * (size_t)nf * sizeof *g);
    if (!g) return RC_ERR_NOMEM;
    int sel[2] = { r->saddle_x, r->saddle_z };
    for (int a = 0; a < 2; a++)
        for (int i = 0; i < nf; i++) {
            const double *c = &r->coherence[((size_t)i * r->n_out + sel[a]) * 2];
            bool low = c[0] < r->coherence_min || c[1] < r->coherence_min;
            g[(size_t)a * nf + i] = low ? mr->psd_mean[(size_t)sel[a] * nf + i] : 0;
        }
    rc_indices low = rc_indices_compute(&mr->mission, nf, r->df, g, g + nf);
    mr->low_coherence_share = (low.index_I * low.index_I) / (mr->idx.index_I * mr->idx.index_I);
    free(g);
    return RC_OK;
}

/* Everything of one mission from the FRF H at its linearisation; the
 * adhesion index needs the tyre loads and their static values. */
static rc_status mission_eval(const rc_results *r, rc_mission_result *mr, const double complex *H,
                              const double static_load[2])
{
    int nf = r->n_f, no = r->n_out;
    rc_grid grid = { nf, r->df };
    mr->point_rms = calloc((size_t)r->n_acc, sizeof *mr->point_rms);
    mr->wa = malloc((size_t)nf * sizeof *mr->wa);
    mr->w = malloc((size_t)nf * sizeof *mr->w);
    mr->psd_mean = malloc((size_t)nf * no * sizeof *mr->psd_mean);
    mr->psd_nowb = malloc((size_t)nf * no * sizeof *mr->psd_nowb);
    mr->psd_weighted = malloc(2 * (size_t)nf * sizeof *mr->psd_weighted);
    double complex *hf = malloc((size_t)nf * sizeof *hf), *hr = malloc((size_t)nf * sizeof *hr);
    rc_mission_weights *mw = NULL;
    rc_status st = RC_ERR_NOMEM;
    if (mr->point_rms && mr->wa && mr->w && mr->psd_mean && mr->psd_nowb && mr->psd_weighted && hf && hr)
        st = rc_mission_weights_create(&mr->mission, grid, mr->wheelbase, &mw);
    if (st == RC_OK) st = rc_mission_weights_eval(mw, mr->wheelbase, mr->wa, mr->w);
    if (st == RC_OK) {
        for (int o = 0; o < no; o++) {
            column(H, nf, no, o, 0, hf);
            column(H, nf, no, o, 1, hr);
            rc_mean_psd(nf, hf, hr, mr->wa, mr->w, &mr->psd_mean[(size_t)o * nf], &mr->psd_nowb[(size_t)o * nf]);
        }
        const rc_mission *ms = &mr->mission;
        const double *gx = &mr->psd_mean[(size_t)r->saddle_x * nf], *gz = &mr->psd_mean[(size_t)r->saddle_z * nf];
        for (int i = 0; i < nf; i++) {
            double wx = rc_weighting_mag(ms->weight_x, i * r->df), wz = rc_weighting_mag(ms->weight_z, i * r->df);
            mr->psd_weighted[i] = ms->kx * ms->kx * wx * wx * gx[i];
            mr->psd_weighted[nf + i] = ms->kz * ms->kz * wz * wz * gz[i];
        }
        mr->idx = rc_indices_compute(ms, nf, r->df, gx, gz);
        mr->band = rc_comfort_band(mr->idx.index_I);
        mr->vdv = ms->duration > 0 ? rc_estimated_vdv(mr->idx.index_I, ms->duration) : -1;
        for (int o = 0; o < r->n_acc; o++)
            mr->point_rms[o] = rc_weighted_rms(nf, r->df, &mr->psd_mean[(size_t)o * nf],
                                               point_weighting(ms, r->out_name[o]), ms->freq_max);
        double fmax = (nf - 1) * r->df;
        for (int k = 0; k < 2; k++) {
            mr->static_load[k] = static_load[k];
            mr->adhesion[k] = NAN;
            if (!r->tyre_loads || !(static_load[k] > 0)) continue;
            double rms = rc_weighted_rms(nf, r->df, &mr->psd_mean[(size_t)(r->n_acc + k) * nf], RC_W_NONE, fmax);
            mr->adhesion[k] = rms / static_load[k];
        }
    }
    if (st == RC_OK) st = low_coherence_share(r, mr);
    rc_mission_weights_destroy(mw);
    free(hf);
    free(hr);
    return st;
}

/* One FRF on the grid and what goes with it, at one speed. */
typedef struct {
    double speed;
    rc_trim trim;              /* model only */
    rc_linear lin;             /* model only */
    double wheelbase;          /* m */
    double static_load[2];     /* N */
    double complex *H;         /* n_f × n_out × 2 */
} frf_at;

/* A measured FRF on the grid, with the coherence (NULL: not wanted). */
static rc_status measured_grid(const rc_rig_test *t, rc_grid g, double complex *H, double *coh, char *why, size_t n)
{
    for (int i = 0; i < g.n; i++)
        for (int o = 0; o < t->n_out; o++)
            for (int k = 0; k < 2; k++) {
                double c, f = i * g.df;
                size_t q = ((size_t)i * t->n_out + o) * 2 + k;
                if (!rc_rig_interp(t, o, k, f, &H[q], &c)) {
                    snprintf(why, n, "the measured band %g-%g Hz of %s does not cover the analysis grid up to %g Hz "
                             "(measured FRFs are not extrapolated: lower --fmax)", t->freq[0], t->freq[t->n_f - 1],
                             t->name, (g.n - 1) * g.df);
                    return RC_ERR_INPUT;
                }
                if (coh) coh[q] = c;
            }
    return RC_OK;
}

/* The FRF of the source at `speed` (a measurement: the same at every speed). */
static rc_status source_frf(const rc_frf_source *src, double speed, const rc_state *guess, rc_grid g, int n_out,
                            frf_at *e, char *why, size_t n)
{
    e->speed = speed;
    e->H = malloc((size_t)g.n * n_out * 2 * sizeof *e->H);
    if (!e->H) return RC_ERR_NOMEM;
    if (src->measured) {
        e->wheelbase = src->measured->wheelbase;
        e->static_load[0] = src->measured->static_load[0];
        e->static_load[1] = src->measured->static_load[1];
        return measured_grid(src->measured, g, e->H, NULL, why, n);
    }
    rc_status st = linear_at(src->model, speed, guess, &e->trim, &e->lin, why, n);
    if (st == RC_OK) st = frf_grid(&e->lin, g, e->H, why, n, speed);
    e->wheelbase = e->trim.wheelbase;
    e->static_load[0] = e->lin.static_load[0];
    e->static_load[1] = e->lin.static_load[1];
    return st;
}

static void name_outputs(rc_results *r, const rc_frf_source *src)
{
    const rc_rig_test *t = src->measured;
    r->n_acc = t ? t->n_acc : r->lin.n_out;
    r->n_out = t ? t->n_out : r->n_acc + 2;
    r->tyre_loads = t ? t->tyre_loads : true;
    r->saddle_x = r->saddle_z = -1;
    for (int o = 0; o < r->n_out; o++) {
        const char *name = t ? t->out_name[o] : o < r->n_acc ? r->lin.out_name[o] : o == r->n_acc ? "front_tyre_load" : "rear_tyre_load";
        snprintf(r->out_name[o], RC_OUT_NAME, "%s", name);
        if (!strcmp(name, "saddle_x")) r->saddle_x = o;
        if (!strcmp(name, "saddle_z")) r->saddle_z = o;
    }
}

/* The FRF at frf_speed with its modes (model) or the measured FRF with its
 * coherence and the frequencies flagged below coherence_min. */
static rc_status reference_frf(const rc_frf_source *src, const rc_analysis_options *opt, rc_results *r, char *why, size_t n)
{
    const rc_rig_test *t = src->measured;
    rc_status st = RC_OK;
    if (!t) {
        st = linear_at(src->model, opt->frf_speed, NULL, &r->trim, &r->lin, why, n);
        if (st == RC_OK) {
            st = rc_modes_compute(src->model, &r->trim, &r->lin, &r->modes);
            if (st != RC_OK) modes_why(&r->modes, st, opt->frf_speed, why, n);
        }
        if (st != RC_OK) return st;
    } else {
        r->measured = true;
        r->trim.speed = t->speed;
        r->trim.wheelbase = t->wheelbase;
        r->coherence_min = t->coherence_min;
        r->band[0] = t->freq[0];
        r->band[1] = t->freq[t->n_f - 1];
        snprintf(r->source_name, sizeof r->source_name, "%s", t->name);
        if (opt->relinearize) {
            /* a rig test is one FRF at one pad speed: there is no model to linearise at the quadrature's speeds */
            snprintf(why, n, "--relinearize needs a vehicle model, not measured FRFs: it linearises the model again at "
                     "every speed node of each mission, and %s is one measurement at one pad speed (%g m/s); fit a model "
                     "to it (ridecomfort fit) and analyze fitted.yaml with --relinearize", t->name, t->speed);
            return RC_ERR_INPUT;
        }
    }
    name_outputs(r, src);
    size_t cells = (size_t)r->n_f * r->n_out * 2;
    r->H = malloc(cells * sizeof *r->H);
    if (!r->H) return RC_ERR_NOMEM;
    if (!t) {
        st = frf_grid(&r->lin, opt->grid, r->H, why, n, opt->frf_speed);
        rc_frf *f = NULL;
        if (st == RC_OK) st = rc_frf_create(&r->lin, &f);
        if (st == RC_OK) rc_frf_eval(f, opt->nyquist_freq, r->nyquist_H);
        rc_frf_destroy(f);
        return st;
    }
    r->coherence = malloc(cells * sizeof *r->coherence);
    r->low_coherence = calloc((size_t)r->n_f, 1);
    if (!r->coherence || !r->low_coherence) return RC_ERR_NOMEM;
    st = measured_grid(t, opt->grid, r->H, r->coherence, why, n);
    for (int o = 0; o < r->n_out && st == RC_OK; o++)
        for (int k = 0; k < 2; k++) {
            double c;
            if (!rc_rig_interp(t, o, k, opt->nyquist_freq, &r->nyquist_H[o * 2 + k], &c)) {
                snprintf(why, n, "the Nyquist frequency %g Hz is outside the measured band %g-%g Hz", opt->nyquist_freq,
                         t->freq[0], t->freq[t->n_f - 1]);
                st = RC_ERR_INPUT;
            }
        }
    for (int i = 0; i < r->n_f && st == RC_OK; i++) {
        int sel[2] = { r->saddle_x, r->saddle_z };
        for (int a = 0; a < 2; a++)
            for (int k = 0; k < 2; k++)
                if (sel[a] >= 0 && r->coherence[((size_t)i * r->n_out + sel[a]) * 2 + k] < t->coherence_min) r->low_coherence[i] = 1;
        r->n_low_coherence += r->low_coherence[i];
    }
    return st;
}

/* Correlated FRFs and PSDs at single speeds (FRF at frf_speed, as the paper). */
static rc_status single_speeds(rc_results *r, const rc_mission *missions, int n_missions, const rc_analysis_options *opt)
{
    const int nf = r->n_f;
    r->n_speeds = opt->n_speeds;
    memcpy(r->speeds, opt->speeds, sizeof r->speeds);
    r->speed_road = n_missions > 0 ? missions[0].road : rc_mission_defaults().road;
    r->nyquist_freq = opt->nyquist_freq;
    r->nyquist_speed = opt->nyquist_speed;
    size_t ns = (size_t)r->n_speeds;
    r->corr_mag = malloc(ns * r->n_acc * nf * sizeof *r->corr_mag);
    r->road_psd = malloc(ns * nf * sizeof *r->road_psd);
    r->acc_psd = malloc(ns * r->n_acc * nf * sizeof *r->acc_psd);
    if (!r->corr_mag || !r->road_psd || !r->acc_psd) return RC_ERR_NOMEM;
    for (int s = 0; s < r->n_speeds; s++) {
        double V = r->speeds[s], p = r->trim.wheelbase;
        for (int i = 0; i < nf; i++) r->road_psd[s * nf + i] = rc_road_psd_hz(&r->speed_road, i * r->df, V);
        for (int o = 0; o < r->n_acc; o++)
            for (int i = 0; i < nf; i++) {
                double f = i * r->df;
                double complex h = r->H[((size_t)i * r->n_out + o) * 2]
                                 + r->H[((size_t)i * r->n_out + o) * 2 + 1] * cexp(-I * 2 * M_PI * f * p / V);
                size_t k = ((size_t)s * r->n_acc + o) * nf + i;
                r->corr_mag[k] = cabs(h);
                r->acc_psd[k] = r->corr_mag[k] * r->corr_mag[k] * r->road_psd[s * nf + i];
            }
    }
    return RC_OK;
}

rc_status rc_analyze_source(const rc_frf_source *src, const rc_mission *missions, int n_missions,
                            const rc_analysis_options *opt, rc_results **out, char *why, size_t n)
{
    *out = NULL;
    why[0] = 0;
    rc_results *r = calloc(1, sizeof *r);
    if (!r) return RC_ERR_NOMEM;
    r->n_f = opt->grid.n;
    r->df = opt->grid.df;
    frf_at *cache = calloc((size_t)n_missions + 1, sizeof *cache);
    int n_cache = 0;
    rc_status st = cache ? reference_frf(src, opt, r, why, n) : RC_ERR_NOMEM;
    if (st == RC_OK && (r->saddle_x < 0 || r->saddle_z < 0)) {
        snprintf(why, n, "the vehicle has no saddle comfort point");
        st = RC_ERR_SINGULAR;
    }
    if (st == RC_OK) st = single_speeds(r, missions, n_missions, opt);
    /* missions, each with the FRF linearised at its mean speed (a measurement: the measured FRF) */
    if (st == RC_OK) {
        r->missions = calloc((size_t)n_missions, sizeof *r->missions);
        if (!r->missions && n_missions > 0) st = RC_ERR_NOMEM;
        else r->n_missions = n_missions;
    }
    for (int k = 0; k < n_missions && st == RC_OK; k++) {
        rc_mission_result *mr = &r->missions[k];
        mr->mission = missions[k];
        double V = src->measured ? src->measured->speed : rc_speed_mean(&missions[k].speed);
        int c = -1;
        for (int j = 0; j < n_cache; j++)
            if (cache[j].speed == V) c = j;
        if (c < 0) {
            c = n_cache++;
            st = source_frf(src, V, &r->trim.state, opt->grid, r->n_out, &cache[c], why, n);
            if (st != RC_OK) {
                char tmp[200];
                snprintf(tmp, sizeof tmp, "%s", why);
                snprintf(why, n, "mission %s: %s", missions[k].name, tmp);
                break;
            }
        }
        mr->speed_lin = V;
        mr->wheelbase = cache[c].wheelbase;
        st = mission_eval(r, mr, cache[c].H, cache[c].static_load);
        if (st == RC_OK)
            st = src->model ? rc_mission_validity(src->model, &cache[c].trim, &cache[c].lin, r, mr)
                            : rc_mission_validity(NULL, NULL, NULL, r, mr);
        if (st == RC_OK && opt->relinearize)
            st = relinearized(src->model, r, opt, mr, cache[c].H, &cache[c].trim, why, n);
    }
    for (int j = 0; j < n_cache; j++) free(cache[j].H);
    free(cache);
    if (st != RC_OK) {
        rc_results_destroy(r);
        return st;
    }
    *out = r;
    return RC_OK;
}

rc_status rc_analyze(const rc_model *m, const rc_mission *missions, int n_missions,
                     const rc_analysis_options *opt, rc_results **out, char *why, size_t n)
{
    rc_frf_source src = { m, NULL };
    return rc_analyze_source(&src, missions, n_missions, opt, out, why, n);
}

/* ---- the fast path of a design sweep ---- */

struct rc_design_workspace {
    int n_missions;
    rc_mission *missions;
    rc_mission_weights **weights;
    rc_grid grid;
    double *wa, *gx, *gz;
    double *w2;                 /* n_missions × 2 × n_f: |Wx|^2 and |Wz|^2 */
    double complex *w, *H, *hf, *hr;
};

void rc_design_workspace_destroy(rc_design_workspace *ws)
{
    if (!ws) return;
    for (int k = 0; k < ws->n_missions; k++) rc_mission_weights_destroy(ws->weights ? ws->weights[k] : NULL);
    free(ws->weights);
    free(ws->missions);
    free(ws->wa); free(ws->gx); free(ws->gz); free(ws->w2);
    free(ws->w); free(ws->H); free(ws->hf); free(ws->hr);
    free(ws);
}

rc_status rc_design_workspace_create(const rc_mission *missions, int n_missions, rc_grid grid,
                                     double wheelbase, rc_design_workspace **out)
{
    *out = NULL;
    rc_design_workspace *ws = calloc(1, sizeof *ws);
    if (!ws) return RC_ERR_NOMEM;
    size_t nf = (size_t)grid.n;
    ws->grid = grid;
    ws->missions = malloc((size_t)n_missions * sizeof *ws->missions);
    ws->weights = calloc((size_t)n_missions, sizeof *ws->weights);
    ws->wa = malloc(nf * sizeof *ws->wa);
    ws->gx = malloc(nf * sizeof *ws->gx);
    ws->gz = malloc(nf * sizeof *ws->gz);
    ws->w = malloc(nf * sizeof *ws->w);
    ws->H = malloc(nf * RC_FRF_MAX_OUT * 2 * sizeof *ws->H);
    ws->hf = malloc(nf * sizeof *ws->hf);
    ws->hr = malloc(nf * sizeof *ws->hr);
    ws->w2 = malloc((size_t)n_missions * 2 * nf * sizeof *ws->w2);
    rc_status st = (ws->missions && ws->weights && ws->wa && ws->gx && ws->gz && ws->w && ws->H && ws->hf && ws->hr && ws->w2)
                 ? RC_OK : RC_ERR_NOMEM;
    for (int k = 0; k < n_missions && st == RC_OK; k++) {
        ws->missions[k] = missions[k];
        ws->n_missions = k + 1;
        st = rc_mission_weights_create(&missions[k], grid, wheelbase, &ws->weights[k]);
        for (size_t i = 0; i < nf; i++) {
            double wx = rc_weighting_mag(missions[k].weight_x, i * grid.df);
            double wz = rc_weighting_mag(missions[k].weight_z, i * grid.df);
            ws->w2[(2 * k) * nf + i] = wx * wx;
            ws->w2[(2 * k + 1) * nf + i] = wz * wz;
        }
    }
    if (st != RC_OK) { rc_design_workspace_destroy(ws); return st; }
    *out = ws;
    return RC_OK;
}

rc_status rc_design_indices(rc_design_workspace *ws, const rc_model *m, const rc_state *guess,
                            rc_indices *idx)
{
    const int nf = ws->grid.n;
    double done_speed[64];
    int n_done = 0;
    rc_trim t;
    rc_linear lin;
    int sel[2] = { -1, -1 };
    for (int k = 0; k < ws->n_missions; k++) {
        double V = rc_speed_mean(&ws->missions[k].speed);
        /* missions sharing a mean speed share the FRF (computed last) */
        if (!(n_done > 0 && done_speed[n_done - 1] == V)) {
            rc_status st = rc_trim_solve_from(m, V, guess, &t);
            if (st != RC_OK) return st;
            rc_linearize(m, &t, RC_LINEARIZE_STEP, &lin);
            for (int o = 0; o < lin.n_out; o++) {
                if (!strcmp(lin.out_name[o], "saddle_x")) sel[0] = o;
                if (!strcmp(lin.out_name[o], "saddle_z")) sel[1] = o;
            }
            if (sel[0] < 0 || sel[1] < 0) return RC_ERR_SINGULAR;
            rc_frf *f;
            if ((st = rc_frf_create(&lin, &f)) != RC_OK) return st;
            for (int i = 0; i < nf; i++) rc_frf_eval_outputs(f, i * ws->grid.df, 2, sel, &ws->H[(size_t)i * 4]);
            rc_frf_destroy(f);
            if (n_done < 64) done_speed[n_done++] = V;
        }
        rc_status st = rc_mission_weights_eval(ws->weights[k], t.wheelbase, ws->wa, ws->w);
        if (st != RC_OK) return st;
        column(ws->H, nf, 2, 0, 0, ws->hf);
        column(ws->H, nf, 2, 0, 1, ws->hr);
        rc_mean_psd(nf, ws->hf, ws->hr, ws->wa, ws->w, ws->gx, NULL);
        column(ws->H, nf, 2, 1, 0, ws->hf);
        column(ws->H, nf, 2, 1, 1, ws->hr);
        rc_mean_psd(nf, ws->hf, ws->hr, ws->wa, ws->w, ws->gz, NULL);
        size_t nfs = (size_t)nf;
        idx[k] = rc_indices_compute_w(&ws->missions[k], nf, ws->grid.df, &ws->w2[2 * k * nfs],
                                      &ws->w2[(2 * k + 1) * nfs], ws->gx, ws->gz);
    }
    return RC_OK;
}
