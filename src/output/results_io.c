/* SPDX-License-Identifier: GPL-3.0-or-later */
/* results.json and the CSV files of an analysis. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "json.h"
#include "output.h"
#include "rc_version.h"
#include "results_io.h"

static const char *unit_of(const rc_results *r, int o)
{
    return o < r->n_acc ? "(m/s^2)/m" : "N/m";
}

static void json_array(rc_json *j, const double *x, int n)
{
    rc_json_begin_array(j, true);
    for (int i = 0; i < n; i++) rc_json_number(j, x[i]);
    rc_json_end_array(j);
}

static void json_outputs_psd(rc_json *j, const rc_results *r, const double *psd)
{
    rc_json_begin_object(j);
    for (int o = 0; o < r->n_out; o++) {
        rc_json_key(j, r->out_name[o]);
        json_array(j, &psd[(size_t)o * r->n_f], r->n_f);
    }
    rc_json_end_object(j);
}

static void write_speed(rc_json *j, const rc_speed_density *d)
{
    rc_json_begin_object(j);
    rc_json_key(j, "distribution"); rc_json_string(j, d->kind == RC_SPEED_HISTOGRAM ? "histogram" : "beta");
    rc_json_key(j, "min_mps"); rc_json_number(j, d->vmin);
    rc_json_key(j, "max_mps"); rc_json_number(j, d->vmax);
    if (d->kind == RC_SPEED_BETA) {
        rc_json_key(j, "a"); rc_json_number(j, d->a);
        rc_json_key(j, "b"); rc_json_number(j, d->b);
    } else {
        rc_json_key(j, "edges_mps"); json_array(j, d->edges, d->n_bins + 1);
        rc_json_key(j, "density_per_mps"); json_array(j, d->density, d->n_bins);
    }
    rc_json_key(j, "mean_mps"); rc_json_number(j, rc_speed_mean(d));
    rc_json_key(j, "std_mps"); rc_json_number(j, rc_speed_std(d));
    rc_json_end_object(j);
}

/* The rig test behind measured FRFs: band, coherence on the grid, flags. */
static void write_measured(rc_json *j, const rc_results *r, double *buf)
{
    int nf = r->n_f;
    rc_json_key(j, "measured");
    rc_json_begin_object(j);
    rc_json_key(j, "test"); rc_json_string(j, r->source_name);
    rc_json_key(j, "band_hz");
    rc_json_begin_array(j, true);
    rc_json_number(j, r->band[0]);
    rc_json_number(j, r->band[1]);
    rc_json_end_array(j);
    rc_json_key(j, "below_band"); rc_json_string(j, "H(f) = H(f1) (f/f1)^2, the quasi-static limit");
    rc_json_key(j, "coherence_min"); rc_json_number(j, r->coherence_min);
    rc_json_key(j, "low_coherence_hz");
    rc_json_begin_array(j, true);
    for (int i = 0; i < nf; i++)
        if (r->low_coherence[i]) rc_json_number(j, i * r->df);
    rc_json_end_array(j);
    rc_json_key(j, "coherence");
    rc_json_begin_object(j);
    static const char *const pads[2] = { "front", "rear" };
    for (int o = 0; o < r->n_out; o++) {
        rc_json_key(j, r->out_name[o]);
        rc_json_begin_object(j);
        for (int k = 0; k < 2; k++) {
            for (int i = 0; i < nf; i++) buf[i] = r->coherence[((size_t)i * r->n_out + o) * 2 + k];
            rc_json_key(j, pads[k]);
            json_array(j, buf, nf);
        }
        rc_json_end_object(j);
    }
    rc_json_end_object(j);
    rc_json_end_object(j);
}

void rc_results_json_provenance(rc_json *j)
{
    rc_json_key(j, "tool"); rc_json_string(j, "ridecomfort " RC_VERSION);
    rc_json_key(j, "schema_version"); rc_json_number(j, RC_RESULTS_SCHEMA_VERSION);
}

static void json_pair(rc_json *j, const char *key, double a, double b)
{
    rc_json_key(j, key);
    rc_json_begin_array(j, true);
    rc_json_number(j, a);
    rc_json_number(j, b);
    rc_json_end_array(j);
}

/* The grid, the linearisation behind the FRF, and the modes. */
static void write_header(rc_json *j, const rc_vehicle *v, const rc_results *r, double *buf)
{
    rc_json_key(j, "vehicle"); rc_json_string(j, v->name);
    rc_results_json_provenance(j);
    rc_json_key(j, "frequency_hz");
    for (int i = 0; i < r->n_f; i++) buf[i] = i * r->df;
    json_array(j, buf, r->n_f);
    rc_json_key(j, "frf_speed_mps"); rc_json_number(j, r->trim.speed);
    rc_json_key(j, "wheelbase_m"); rc_json_number(j, r->trim.wheelbase);
    rc_json_key(j, "frf_source"); rc_json_string(j, r->measured ? "measured" : "model");
    if (r->measured) write_measured(j, r, buf);
    rc_json_key(j, "modes");
    rc_json_begin_array(j, false);
    for (int i = 0; i < r->modes.n; i++) rc_results_json_mode(j, &r->modes.mode[i], false);
    rc_json_end_array(j);
}

/* frf_units and frf: {output: {front: {re, im}, rear: {re, im}}}. */
static void write_frf(rc_json *j, const rc_results *r, double *buf)
{
    int nf = r->n_f;
    rc_json_key(j, "frf_units");
    rc_json_begin_object(j);
    for (int o = 0; o < r->n_out; o++) { rc_json_key(j, r->out_name[o]); rc_json_string(j, unit_of(r, o)); }
    rc_json_end_object(j);
    rc_json_key(j, "frf");
    rc_json_begin_object(j);
    static const char *const inputs[2] = { "front", "rear" };
    for (int o = 0; o < r->n_out; o++) {
        rc_json_key(j, r->out_name[o]);
        rc_json_begin_object(j);
        for (int k = 0; k < 2; k++) {
            rc_json_key(j, inputs[k]);
            rc_json_begin_object(j);
            for (int part = 0; part < 2; part++) {
                for (int i = 0; i < nf; i++) {
                    double complex h = r->H[((size_t)i * r->n_out + o) * 2 + k];
                    buf[i] = part ? cimag(h) : creal(h);
                }
                rc_json_key(j, part ? "im" : "re");
                json_array(j, buf, nf);
            }
            rc_json_end_object(j);
        }
        rc_json_end_object(j);
    }
    rc_json_end_object(j);
}

/* {output: [[per speed] ...]} of an array laid out [speed][acc output][f]. */
static void write_per_speed(rc_json *j, const rc_results *r, const char *key, const double *data)
{
    rc_json_key(j, key);
    rc_json_begin_object(j);
    for (int o = 0; o < r->n_acc; o++) {
        rc_json_key(j, r->out_name[o]);
        rc_json_begin_array(j, false);
        for (int s = 0; s < r->n_speeds; s++) json_array(j, &data[((size_t)s * r->n_acc + o) * r->n_f], r->n_f);
        rc_json_end_array(j);
    }
    rc_json_end_object(j);
}

static void write_road_psd(rc_json *j, const rc_results *r)
{
    rc_json_key(j, "road_psd");
    rc_json_begin_object(j);
    rc_json_key(j, "road"); rc_json_string(j, r->speed_road.name);
    rc_json_key(j, "S0_m3"); rc_json_number(j, r->speed_road.S0);
    rc_json_key(j, "n0_cycle_per_m"); rc_json_number(j, r->speed_road.n0);
    rc_json_key(j, "psd_m2_per_hz");
    rc_json_begin_array(j, false);
    for (int s = 0; s < r->n_speeds; s++) json_array(j, &r->road_psd[(size_t)s * r->n_f], r->n_f);
    rc_json_end_array(j);
    rc_json_end_object(j);
}

/* Nyquist: the vectors at the marked frequency and speed. */
static void write_nyquist(rc_json *j, const rc_results *r)
{
    const double complex *Hn = r->nyquist_H;
    rc_json_key(j, "nyquist");
    rc_json_begin_object(j);
    rc_json_key(j, "frequency_hz"); rc_json_number(j, r->nyquist_freq);
    rc_json_key(j, "speed_mps"); rc_json_number(j, r->nyquist_speed);
    double complex rot = cexp(-I * 2 * M_PI * r->nyquist_freq * r->trim.wheelbase / r->nyquist_speed);
    for (int o = 0; o < r->n_acc; o++) {
        double complex hf = Hn[o * 2], hr = Hn[o * 2 + 1], vec[4] = { hf, hr, hr * rot, hf + hr * rot };
        static const char *const names[4] = { "front", "rear", "rear_rotated", "sum" };
        rc_json_key(j, r->out_name[o]);
        rc_json_begin_object(j);
        for (int k = 0; k < 4; k++) json_pair(j, names[k], creal(vec[k]), cimag(vec[k]));
        rc_json_end_object(j);
    }
    rc_json_end_object(j);
}

static void write_mission_road(rc_json *j, const rc_road *road)
{
    rc_json_key(j, "road");
    rc_json_begin_object(j);
    rc_json_key(j, "name"); rc_json_string(j, road->name);
    rc_json_key(j, "psd_unit"); rc_json_string(j, "m^3 = m^2/(cycle/m)");
    rc_json_key(j, "S0_m3"); rc_json_number(j, road->S0);
    rc_json_key(j, "n0_cycle_per_m"); rc_json_number(j, road->n0);
    rc_json_key(j, "n1"); rc_json_number(j, road->n1);
    rc_json_key(j, "n2"); rc_json_number(j, road->n2);
    rc_json_key(j, "index_normalisation");
    rc_json_string(j, "I0 = I / sqrt(G(Omega0)), Q0 = Q / sqrt(G(Omega0)), Omega0 = 1/(2 pi) cycle/m");
    rc_json_key(j, "level_at_omega0_m3"); rc_json_number(j, rc_road_reference_level(road));
    rc_json_end_object(j);
}

static void write_mission_weighting(rc_json *j, const rc_mission *ms)
{
    rc_json_key(j, "weighting");
    rc_json_begin_object(j);
    rc_json_key(j, "x"); rc_json_string(j, rc_weighting_name(ms->weight_x));
    rc_json_key(j, "z"); rc_json_string(j, rc_weighting_name(ms->weight_z));
    rc_json_key(j, "hand"); rc_json_string(j, rc_weighting_name(ms->weight_hand));
    rc_json_key(j, "kx"); rc_json_number(j, ms->kx);
    rc_json_key(j, "kz"); rc_json_number(j, ms->kz);
    rc_json_end_object(j);
}

/* Whether the linear assumptions hold (analysis.h, rc_validity): the flag,
 * the quantities checked and the reasons it fails. */
static void write_validity(rc_json *j, const rc_validity *v)
{
    rc_json_key(j, "validity");
    rc_json_begin_object(j);
    rc_json_key(j, "linear_valid"); rc_json_bool(j, v->valid);
    rc_json_key(j, "thresholds");
    rc_json_string(j, "adhesion index > 0.5 (lift-off > 2.3 % of the time, Gaussian); 2 x rms travel > margin to the "
                      "nearer stop; unweighted saddle z rms > g/2");
    json_pair(j, "lift_off_fraction_gaussian", v->lift_fraction[0], v->lift_fraction[1]);
    rc_json_key(j, "saddle_z_rms_mps2"); rc_json_number(j, v->accel_rms_z);
    if (v->checked) {
        json_pair(j, "travel_rms_m", v->travel_rms[0], v->travel_rms[1]);
        json_pair(j, "travel_static_m", v->travel_static[0], v->travel_static[1]);
        json_pair(j, "travel_margin_m", v->travel_margin[0], v->travel_margin[1]);
    }
    rc_json_key(j, "reasons");
    rc_json_begin_array(j, false);
    for (int i = 0; i < v->n_reasons; i++) rc_json_string(j, v->reasons[i]);
    rc_json_end_array(j);
    rc_json_end_object(j);
}

/* The indices, comfort band, VDV and adhesion of one mission. */
static void write_mission_indices(rc_json *j, const rc_results *r, const rc_mission_result *mr)
{
    const rc_mission *ms = &mr->mission;
    rc_json_key(j, "I"); rc_json_number(j, mr->idx.index_I);
    rc_json_key(j, "I0"); rc_json_number(j, mr->idx.index_I0);
    rc_json_key(j, "Q"); rc_json_number(j, mr->idx.index_Q);
    rc_json_key(j, "Q0"); rc_json_number(j, mr->idx.index_Q0);
    rc_json_key(j, "weighted_rms_x_mps2"); rc_json_number(j, mr->idx.rms_x);
    rc_json_key(j, "weighted_rms_z_mps2"); rc_json_number(j, mr->idx.rms_z);
    rc_json_key(j, "comfort_band"); rc_json_string(j, mr->band);
    rc_json_key(j, "duration_s");
    rc_json_number(j, ms->duration > 0 ? ms->duration : NAN);
    rc_json_key(j, "vdv_estimated_ms175");
    rc_json_number(j, mr->vdv >= 0 ? mr->vdv : NAN);
    rc_json_key(j, "adhesion_index");
    rc_json_begin_object(j);
    rc_json_key(j, "front"); rc_json_number(j, mr->adhesion[0]);
    rc_json_key(j, "rear"); rc_json_number(j, mr->adhesion[1]);
    rc_json_end_object(j);
    json_pair(j, "static_tyre_load_N", mr->static_load[0], mr->static_load[1]);
    if (r->measured) { rc_json_key(j, "low_coherence_share_of_I2"); rc_json_number(j, mr->low_coherence_share); }
    write_validity(j, &mr->validity);
    rc_json_key(j, "point_weighted_rms_mps2");
    rc_json_begin_object(j);
    for (int o = 0; o < r->n_acc; o++) { rc_json_key(j, r->out_name[o]); rc_json_number(j, mr->point_rms[o]); }
    rc_json_end_object(j);
}

/* Mean PSDs and the mission weights of one mission. */
static void write_mission_spectra(rc_json *j, const rc_results *r, const rc_mission_result *mr, double *buf)
{
    int nf = r->n_f;
    rc_json_key(j, "psd_mean"); json_outputs_psd(j, r, mr->psd_mean);
    rc_json_key(j, "psd_mean_no_wheelbase_filtering"); json_outputs_psd(j, r, mr->psd_nowb);
    rc_json_key(j, "psd_weighted_mean");
    rc_json_begin_object(j);
    rc_json_key(j, "saddle_x"); json_array(j, mr->psd_weighted, nf);
    rc_json_key(j, "saddle_z"); json_array(j, mr->psd_weighted + nf, nf);
    rc_json_end_object(j);
    rc_json_key(j, "weights_per_hz");
    rc_json_begin_object(j);
    rc_json_key(j, "wa"); json_array(j, mr->wa, nf);
    for (int i = 0; i < nf; i++) buf[i] = creal(mr->w[i]);
    rc_json_key(j, "wr"); json_array(j, buf, nf);
    for (int i = 0; i < nf; i++) buf[i] = cimag(mr->w[i]);
    rc_json_key(j, "wi"); json_array(j, buf, nf);
    rc_json_end_object(j);
}

static void write_relinearized(rc_json *j, const rc_mission_result *mr)
{
    rc_json_key(j, "relinearized");
    rc_json_begin_object(j);
    rc_json_key(j, "I0"); rc_json_number(j, mr->relin_I0);
    rc_json_key(j, "Q0"); rc_json_number(j, mr->relin_Q0);
    rc_json_key(j, "I0_same_nodes_mean_speed_frf"); rc_json_number(j, mr->fixed_I0);
    rc_json_key(j, "Q0_same_nodes_mean_speed_frf"); rc_json_number(j, mr->fixed_Q0);
    rc_json_key(j, "I0_relative_change"); rc_json_number(j, mr->relin_I0 / mr->fixed_I0 - 1);
    rc_json_key(j, "Q0_relative_change"); rc_json_number(j, mr->relin_Q0 / mr->fixed_Q0 - 1);
    rc_json_end_object(j);
}

static void write_mission(rc_json *j, const rc_results *r, const rc_mission_result *mr, double *buf)
{
    const rc_mission *ms = &mr->mission;
    rc_json_begin_object(j);
    rc_json_key(j, "name"); rc_json_string(j, ms->name);
    rc_json_key(j, "speed"); write_speed(j, &ms->speed);
    write_mission_road(j, &ms->road);
    write_mission_weighting(j, ms);
    rc_json_key(j, "frequency_max_hz"); rc_json_number(j, ms->freq_max);
    rc_json_key(j, "linearization_speed_mps"); rc_json_number(j, mr->speed_lin);
    rc_json_key(j, "wheelbase_m"); rc_json_number(j, mr->wheelbase);
    write_mission_indices(j, r, mr);
    write_mission_spectra(j, r, mr, buf);
    if (mr->relinearized) write_relinearized(j, mr);
    rc_json_end_object(j);
}

int rc_results_write_json(FILE *f, const rc_vehicle *v, const rc_results *r)
{
    double *buf = malloc((size_t)r->n_f * sizeof *buf);
    if (!buf) return rc_out_nomem();
    rc_json j;
    rc_json_init(&j, f);
    rc_json_begin_object(&j);
    write_header(&j, v, r, buf);
    write_frf(&j, r, buf);
    rc_json_key(&j, "speeds_mps"); json_array(&j, r->speeds, r->n_speeds);
    write_per_speed(&j, r, "correlated_frf_magnitude", r->corr_mag);
    write_road_psd(&j, r);
    write_per_speed(&j, r, "acceleration_psd", r->acc_psd);
    write_nyquist(&j, r);
    rc_json_key(&j, "missions");
    rc_json_begin_array(&j, false);
    for (int k = 0; k < r->n_missions; k++) write_mission(&j, r, &r->missions[k], buf);
    rc_json_end_array(&j);
    rc_json_end_object(&j);
    rc_json_finish(&j);
    free(buf);
    return ferror(f) ? -1 : 0;
}

/* CSV writer: a header row and nf rows of numbers. */
typedef struct {
    int n_cols;
    const char *header[512];
    const double *col[512];
    double scale[512];
    char owned[512][96];
} csv_table;

static void csv_add(csv_table *t, const char *name, const double *col)
{
    if (t->n_cols >= 512) return;
    snprintf(t->owned[t->n_cols], sizeof t->owned[0], "%s", name);
    t->header[t->n_cols] = t->owned[t->n_cols];
    t->col[t->n_cols] = col;
    t->n_cols++;
}

static int csv_write(const char *dir, const char *name, const csv_table *t, int rows)
{
    rc_outfile o;
    if (rc_out_open(&o, dir, name)) return -1;
    for (int c = 0; c < t->n_cols; c++) fprintf(o.f, "%s%s", c ? "," : "", t->header[c]);
    fputc('\n', o.f);
    for (int i = 0; i < rows; i++) {
        for (int c = 0; c < t->n_cols; c++) fprintf(o.f, "%s%.10g", c ? "," : "", t->col[c][i] == 0 ? 0.0 : t->col[c][i]);
        fputc('\n', o.f);
    }
    return rc_out_commit(&o);
}

static void safe_name(const char *in, char *out, size_t n)
{
    size_t k = 0;
    for (const char *p = in; *p && k + 1 < n; p++)
        out[k++] = ((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') || *p == '-' || *p == '_') ? *p : '_';
    out[k] = 0;
}

/* What every CSV of rc_results_write_csv shares: the frequency column, a
 * scratch area of 8 * RC_FRF_MAX_OUT columns and the table being filled. */
typedef struct {
    const char *dir;
    const rc_results *r;
    const double *freq; /* n_f, Hz */
    double *tmp;        /* 8 * RC_FRF_MAX_OUT columns of n_f */
    csv_table *t;
    size_t nfs;
} csv_ctx;

/* An empty table whose first column is the frequency. */
static csv_table *csv_begin(const csv_ctx *c)
{
    memset(c->t, 0, sizeof *c->t);
    csv_add(c->t, "frequency_hz", c->freq);
    return c->t;
}

/* frf.csv: real and imaginary parts to each wheel; measured FRFs add their coherence. */
static int write_frf_csv(const csv_ctx *c)
{
    const rc_results *r = c->r;
    const int nf = r->n_f;
    csv_table *t = csv_begin(c);
    char h[128];
    int bad = 0;
    for (int o = 0; o < r->n_out; o++)
        for (int k = 0; k < 2; k++)
            for (int part = 0; part < 2; part++) {
                double *col = &c->tmp[((size_t)(o * 4 + k * 2 + part)) * c->nfs];
                for (int i = 0; i < nf; i++) {
                    double complex v = r->H[((size_t)i * r->n_out + o) * 2 + k];
                    col[i] = part ? cimag(v) : creal(v);
                }
                snprintf(h, sizeof h, "%s_%s_%s [%s]", r->out_name[o], k ? "rear" : "front", part ? "im" : "re", unit_of(r, o));
                csv_add(t, h, col);
            }
    double *coh = r->measured ? malloc(c->nfs * 2 * r->n_out * sizeof *coh) : NULL;
    for (int o = 0; o < r->n_out && coh; o++)
        for (int k = 0; k < 2; k++) {
            double *col = &coh[(size_t)(o * 2 + k) * c->nfs];
            for (int i = 0; i < nf; i++) col[i] = r->coherence[((size_t)i * r->n_out + o) * 2 + k];
            snprintf(h, sizeof h, "%s_%s_coherence", r->out_name[o], k ? "rear" : "front");
            csv_add(t, h, col);
        }
    if (r->measured && !coh) bad = rc_out_nomem();
    bad |= csv_write(c->dir, "frf.csv", t, nf);
    free(coh);
    return bad;
}

/* correlated_frf.csv, road_psd.csv and acceleration_psd.csv: one column per speed (and output). */
static int write_speed_csvs(const csv_ctx *c)
{
    const rc_results *r = c->r;
    char h[128];
    csv_table *t = csv_begin(c);
    for (int s = 0; s < r->n_speeds; s++)
        for (int o = 0; o < r->n_acc; o++) {
            snprintf(h, sizeof h, "%s_%gmps [(m/s^2)/m]", r->out_name[o], r->speeds[s]);
            csv_add(t, h, &r->corr_mag[((size_t)s * r->n_acc + o) * c->nfs]);
        }
    int bad = csv_write(c->dir, "correlated_frf.csv", t, r->n_f);
    t = csv_begin(c);
    for (int s = 0; s < r->n_speeds; s++) {
        snprintf(h, sizeof h, "road_%gmps [m^2/Hz]", r->speeds[s]);
        csv_add(t, h, &r->road_psd[(size_t)s * c->nfs]);
    }
    bad |= csv_write(c->dir, "road_psd.csv", t, r->n_f);
    t = csv_begin(c);
    for (int s = 0; s < r->n_speeds; s++)
        for (int o = 0; o < r->n_acc; o++) {
            snprintf(h, sizeof h, "%s_%gmps [(m/s^2)^2/Hz]", r->out_name[o], r->speeds[s]);
            csv_add(t, h, &r->acc_psd[((size_t)s * r->n_acc + o) * c->nfs]);
        }
    return bad | csv_write(c->dir, "acceleration_psd.csv", t, r->n_f);
}

/* nyquist.csv: loci at the Nyquist speed: front, rear, rotated rear, sum. */
static int write_nyquist_csv(const csv_ctx *c)
{
    static const char *const names[4] = { "front", "rear", "rear_rotated", "sum" };
    const rc_results *r = c->r;
    char h[128];
    csv_table *t = csv_begin(c);
    size_t col = 0;
    for (int o = 0; o < r->n_acc && col + 8 <= 8 * RC_FRF_MAX_OUT; o++)
        for (int k = 0; k < 4; k++)
            for (int part = 0; part < 2; part++, col++) {
                double *y = &c->tmp[col * c->nfs];
                for (int i = 0; i < r->n_f; i++) {
                    double complex hf = r->H[((size_t)i * r->n_out + o) * 2], hr = r->H[((size_t)i * r->n_out + o) * 2 + 1];
                    double complex rot = cexp(-I * 2 * M_PI * c->freq[i] * r->trim.wheelbase / r->nyquist_speed);
                    double complex v = k == 0 ? hf : k == 1 ? hr : k == 2 ? hr * rot : hf + hr * rot;
                    y[i] = part ? cimag(v) : creal(v);
                }
                snprintf(h, sizeof h, "%s_%s_%s [(m/s^2)/m]", r->out_name[o], names[k], part ? "im" : "re");
                csv_add(t, h, y);
            }
    return csv_write(c->dir, "nyquist.csv", t, r->n_f);
}

/* mission_<name>.csv (weights, mean PSDs, limits without wheelbase filtering,
 * weighted saddle PSDs) and speed_density_<name>.csv (301 points). */
static int write_mission_csvs(const csv_ctx *c, const rc_mission_result *mr)
{
    const rc_results *r = c->r;
    const int nf = r->n_f;
    char h[128], nm[80], file[128];
    safe_name(mr->mission.name, nm, sizeof nm);
    csv_table *t = csv_begin(c);
    csv_add(t, "wa [m^2/Hz]", mr->wa);
    double *wr = &c->tmp[0], *wi = &c->tmp[c->nfs];
    for (int i = 0; i < nf; i++) { wr[i] = creal(mr->w[i]); wi[i] = cimag(mr->w[i]); }
    csv_add(t, "wr [m^2/Hz]", wr);
    csv_add(t, "wi [m^2/Hz]", wi);
    for (int o = 0; o < r->n_out; o++) {
        snprintf(h, sizeof h, "%s_mean [%s]", r->out_name[o], o < r->n_acc ? "(m/s^2)^2/Hz" : "N^2/Hz");
        csv_add(t, h, &mr->psd_mean[(size_t)o * c->nfs]);
    }
    for (int o = 0; o < r->n_out; o++) {
        snprintf(h, sizeof h, "%s_no_wheelbase_filtering [%s]", r->out_name[o], o < r->n_acc ? "(m/s^2)^2/Hz" : "N^2/Hz");
        csv_add(t, h, &mr->psd_nowb[(size_t)o * c->nfs]);
    }
    csv_add(t, "saddle_x_weighted [(m/s^2)^2/Hz]", mr->psd_weighted);
    csv_add(t, "saddle_z_weighted [(m/s^2)^2/Hz]", mr->psd_weighted + nf);
    snprintf(file, sizeof file, "mission_%s.csv", nm);
    int bad = csv_write(c->dir, file, t, nf);
    double *vv = &c->tmp[2 * c->nfs], *pp = &c->tmp[2 * c->nfs + 301];
    const rc_speed_density *d = &mr->mission.speed;
    for (int i = 0; i <= 300; i++) {
        vv[i] = d->vmin + (d->vmax - d->vmin) * i / 300.0;
        pp[i] = rc_speed_pdf(d, vv[i]);
    }
    memset(t, 0, sizeof *t);
    csv_add(t, "speed_mps", vv);
    csv_add(t, "density [1/(m/s)]", pp);
    snprintf(file, sizeof file, "speed_density_%s.csv", nm);
    return bad | csv_write(c->dir, file, t, 301);
}

/* indices.csv: one row per mission (text columns; adhesion empty when not measured). */
static int write_indices_csv(const char *dir, const rc_results *r)
{
    rc_outfile of;
    if (rc_out_open(&of, dir, "indices.csv") != 0) return -1;
    fputs("mission,I [m/s^2],I0 [m/s^2/sqrt(m^3)],Q [m/s^2 Hz^-1/4],Q0,weighted_rms_x [m/s^2],weighted_rms_z [m/s^2],"
          "comfort_band,adhesion_front,adhesion_rear,linearization_speed [m/s]\n", of.f);
    for (int k = 0; k < r->n_missions; k++) {
        const rc_mission_result *mr = &r->missions[k];
        char adh[2][32];
        for (int w = 0; w < 2; w++)
            if (isfinite(mr->adhesion[w])) snprintf(adh[w], sizeof adh[w], "%.10g", mr->adhesion[w]);
            else adh[w][0] = 0;
        fprintf(of.f, "%s,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%s,%s,%s,%.10g\n", mr->mission.name,
                mr->idx.index_I, mr->idx.index_I0, mr->idx.index_Q, mr->idx.index_Q0, mr->idx.rms_x,
                mr->idx.rms_z, mr->band, adh[0], adh[1], mr->speed_lin);
    }
    return rc_out_commit(&of);
}

/* modes.csv: one row per mode. */
static int write_modes_csv(const char *dir, const rc_results *r)
{
    rc_outfile of;
    if (rc_out_open(&of, dir, "modes.csv") != 0) return -1;
    fputs("mode,frequency [Hz],damping_ratio,eigenvalue_re [1/s],eigenvalue_im [1/s],overdamped\n", of.f);
    for (int i = 0; i < r->modes.n; i++) {
        const rc_mode *m = &r->modes.mode[i];
        fprintf(of.f, "%s,%.10g,%.10g,%.10g,%.10g,%d\n", m->name, m->frequency_hz, m->damping_ratio,
                m->eigen_re, m->eigen_im, m->overdamped);
    }
    return rc_out_commit(&of);
}

int rc_results_write_csv(const char *dir, const rc_results *r)
{
    size_t nfs = (size_t)r->n_f;
    double *freq = malloc(nfs * sizeof *freq);
    double *tmp = malloc(nfs * 8 * RC_FRF_MAX_OUT * sizeof *tmp);
    csv_table *t = calloc(1, sizeof *t);
    if (!freq || !tmp || !t) { free(freq); free(tmp); free(t); return rc_out_nomem(); }
    for (int i = 0; i < r->n_f; i++) freq[i] = i * r->df;
    const csv_ctx c = { dir, r, freq, tmp, t, nfs };
    int bad = write_frf_csv(&c);
    bad |= write_speed_csvs(&c);
    bad |= write_nyquist_csv(&c);
    for (int k = 0; k < r->n_missions; k++) bad |= write_mission_csvs(&c, &r->missions[k]);
    free(t);
    free(freq);
    free(tmp);
    if (write_indices_csv(dir, r)) bad = -1;
    if (write_modes_csv(dir, r)) bad = -1;
    return bad ? -1 : 0;
}


void rc_results_json_mode(rc_json *j, const rc_mode *m, bool with_details)
{
    rc_json_begin_object(j);
    rc_json_key(j, "name"); rc_json_string(j, m->name);
    rc_json_key(j, "frequency_hz"); rc_json_number(j, m->frequency_hz);
    rc_json_key(j, "damping_ratio"); rc_json_number(j, m->damping_ratio);
    rc_json_key(j, "eigenvalue");
    rc_json_begin_array(j, true);
    rc_json_number(j, m->eigen_re);
    rc_json_number(j, m->eigen_im);
    rc_json_end_array(j);
    rc_json_key(j, "overdamped"); rc_json_bool(j, m->overdamped);
    if (with_details) {
        rc_json_key(j, "energy");
        rc_json_begin_object(j);
        rc_json_key(j, "heave"); rc_json_number(j, m->energy.heave);
        rc_json_key(j, "pitch"); rc_json_number(j, m->energy.pitch);
        rc_json_key(j, "front_unsprung"); rc_json_number(j, m->energy.front_unsprung);
        rc_json_key(j, "rear_unsprung"); rc_json_number(j, m->energy.rear_unsprung);
        rc_json_key(j, "longitudinal"); rc_json_number(j, m->energy.longitudinal);
        rc_json_end_object(j);
        rc_json_key(j, "shape");
        rc_json_begin_object(j);
        for (int k = 0; k < RC_NQ; k++) {
            rc_json_key(j, rc_coord_name(k));
            rc_json_begin_array(j, true);
            rc_json_number(j, m->shape_re[k]);
            rc_json_number(j, m->shape_im[k]);
            rc_json_end_array(j);
        }
        rc_json_end_object(j);
    }
    rc_json_end_object(j);
}
