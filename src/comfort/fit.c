/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Vehicle parameters fitted to a rig test.
 *
 * Residuals. For each measured point, output and pad:
 *   r = sqrt(w) [ ln|H_model / H_meas|,  arg(H_model / H_meas) ],
 *   w = gamma^2 / (1 - gamma^2)   (gamma^2 capped at 0.999; 1 without coherence).
 * The random error of an H1 estimate from n_d averages is relative: its
 * standard deviation is sqrt((1 - gamma^2) / (2 n_d gamma^2)) in ln|H| and
 * the same in phase (rad), whatever |H| (Bendat & Piersol, Random Data,
 * eq. 9.90 and 9.91). In log-magnitude and phase every residual therefore has
 * a variance set by the coherence alone, and w is its inverse up to the
 * unknown 1/(2 n_d): this is weighted least squares with the right weights,
 * the residual variance s^2 = chi^2 / (N - P) standing in for 1/(2 n_d).
 * Complex residuals H_model - H_meas would instead carry a variance
 * proportional to |H|^2: the resonance peaks would outweigh the rest by
 * orders of magnitude, outputs in different units (N/m against (m/s^2)/m)
 * would need arbitrary scales, and a peak slightly off in frequency gives a
 * huge complex residual but a bounded log one.
 *
 * Parameters are mapped to the bounds by p = lo + (hi - lo) / (1 + e^-u), so
 * the Levenberg-Marquardt steps in u never leave them; the Jacobian is taken
 * by forward differences in u. At the solution the covariance is
 * s^2 (J^T J)^-1 in p, from the SVD of J with columns scaled by |p|; its
 * condition number above cond_max, or a parameter within 0.1 % of the range
 * from a bound, is RC_ERR_NOT_IDENTIFIABLE. */
#include "ridecomfort/fit.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_blas.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_multifit_nlinear.h>

#include "ridecomfort/frf.h"
#include "ridecomfort/linearize.h"
#include "gsl_errors.h"

rc_fit_options rc_fit_defaults(void)
{
    rc_fit_options o;
    memset(&o, 0, sizeof o);
    o.speed = 1;
    o.max_iter = 100;
    o.cond_max = 1e5;
    return o;
}

void rc_fit_result_destroy(rc_fit_result *r)
{
    if (!r) return;
    free(r->freq);
    free(r->H_meas);
    free(r->H_start);
    free(r->H_fit);
    free(r->weight);
    free(r->coherence);
    free(r);
}

typedef struct {
    const rc_vehicle_source *src;
    const rc_fit_options *o;
    rc_fit_result *r;
    int sel[RC_FRF_MAX_OUT];    /* model output of each test output */
    double speed;
    rc_vehicle *v;              /* scratch: the vehicle with the overrides applied */
    rc_state guess;
    bool have_guess;
    rc_status st;               /* first failure inside a residual evaluation */
    char why[300];
} fit_ctx;

static double to_p(const rc_fit_param *q, double u) { return q->lo + (q->hi - q->lo) / (1 + exp(-u)); }
static double dp_du(const rc_fit_param *q, double u)
{
    double s = 1 / (1 + exp(-u));
    return (q->hi - q->lo) * s * (1 - s);
}

/* Model FRFs at the fitted points for parameters p: n_f × n_out × 2. */
static rc_status model_frf(fit_ctx *c, const double *p, double complex *H)
{
    rc_fit_result *r = c->r;
    rc_override ov[RC_FIT_MAX_PAR];
    for (int j = 0; j < r->n_par; j++) ov[j] = (rc_override){ r->par[j].path, p[j], "fit", 0, 0 };
    rc_diag_list d = { 0 };
    rc_status st = rc_vehicle_source_apply(c->src, ov, r->n_par, c->v, &d);
    if (st != RC_OK) {
        char *msg = d.n ? rc_diag_format(&d, 0) : NULL;
        snprintf(c->why, sizeof c->why, "%s", msg ? msg : "invalid parameter values");
        free(msg);
        rc_diag_list_clear(&d);
        return st;
    }
    rc_diag_list_clear(&d);
    rc_model *m = NULL;
    rc_trim t;
    rc_linear lin;
    rc_frf *f = NULL;
    st = rc_model_create(c->v, &m);
    if (st == RC_OK) st = rc_trim_solve_from(m, c->speed, c->have_guess ? &c->guess : NULL, &t);
    if (st == RC_OK) {
        c->guess = t.state;
        c->have_guess = true;
        st = rc_linearize(m, &t, RC_LINEARIZE_STEP, &lin);
    } else snprintf(c->why, sizeof c->why, "%s", t.message);
    if (st == RC_OK) st = rc_frf_create(&lin, &f);
    for (int i = 0; i < r->n_f && st == RC_OK; i++)
        rc_frf_eval_outputs(f, r->freq[i], r->n_out, c->sel, &H[(size_t)i * r->n_out * 2]);
    if (st != RC_OK && !c->why[0]) {
        snprintf(c->why, sizeof c->why, "%s with", rc_status_str(st));
        for (int j = 0; j < r->n_par; j++) {
            size_t l = strlen(c->why);
            snprintf(c->why + l, sizeof c->why - l, " %s = %g", r->par[j].path, p[j]);
        }
    }
    rc_frf_destroy(f);
    rc_model_destroy(m);
    return st;
}

/* Weighted log-magnitude and phase residuals of H against the measurement. */
static void residuals(const rc_fit_result *r, const double complex *H, double *res)
{
    size_t cells = (size_t)r->n_f * r->n_out * 2;
    for (size_t q = 0; q < cells; q++) {
        double sw = sqrt(r->weight[q]);
        double complex ratio = r->H_meas[q] != 0 && H[q] != 0 ? H[q] / r->H_meas[q] : 1;
        res[2 * q] = sw * log(cabs(ratio));
        res[2 * q + 1] = sw * carg(ratio);
    }
}

static int f_eval(const gsl_vector *u, void *params, gsl_vector *f)
{
    fit_ctx *c = params;
    rc_fit_result *r = c->r;
    double p[RC_FIT_MAX_PAR];
    for (int j = 0; j < r->n_par; j++) p[j] = to_p(&r->par[j], gsl_vector_get(u, (size_t)j));
    rc_status st = model_frf(c, p, r->H_fit);
    if (st != RC_OK) {
        if (c->st == RC_OK) c->st = st;
        return GSL_EDOM;
    }
    residuals(r, r->H_fit, f->data);
    return GSL_SUCCESS;
}

static int df_eval(const gsl_vector *u, void *params, gsl_matrix *J)
{
    size_t n = J->size1, np = J->size2;
    gsl_vector *f0 = gsl_vector_alloc(n), *f1 = gsl_vector_alloc(n), *v = gsl_vector_alloc(np);
    if (!f0 || !f1 || !v) { gsl_vector_free(f0); gsl_vector_free(f1); gsl_vector_free(v); return GSL_ENOMEM; }
    gsl_vector_memcpy(v, u);
    int e = f_eval(v, params, f0);
    const double h = 1e-4; /* in u: a relative change of about 2.5e-5 (hi - lo) in p */
    for (size_t j = 0; j < np && !e; j++) {
        gsl_vector_set(v, j, gsl_vector_get(u, j) + h);
        e = f_eval(v, params, f1);
        gsl_vector_set(v, j, gsl_vector_get(u, j));
        for (size_t i = 0; i < n && !e; i++) gsl_matrix_set(J, i, j, (f1->data[i] - f0->data[i]) / h);
    }
    gsl_vector_free(f0);
    gsl_vector_free(f1);
    gsl_vector_free(v);
    return e;
}

/* The test outputs the model has, the fitted points and their weights. */
static rc_status prepare(fit_ctx *c, const rc_rig_test *t, const rc_model *m0, rc_diag_list *diags)
{
    rc_fit_result *r = c->r;
    rc_trim t0;
    rc_linear lin;
    if (rc_trim_solve(m0, c->speed, &t0) != RC_OK) {
        snprintf(c->why, sizeof c->why, "the start vehicle: %s", t0.message);
        return RC_ERR_NO_TRIM;
    }
    rc_linearize(m0, &t0, RC_LINEARIZE_STEP, &lin);
    c->guess = t0.state;
    c->have_guess = true;
    rc_status st = RC_OK;
    r->n_out = t->n_out;
    for (int o = 0; o < t->n_out; o++) {
        snprintf(r->out_name[o], RC_RIG_NAME, "%s", t->out_name[o]);
        c->sel[o] = !strcmp(t->out_name[o], "front_tyre_load") ? lin.n_out : !strcmp(t->out_name[o], "rear_tyre_load") ? lin.n_out + 1 : -1;
        for (int k = 0; k < lin.n_out; k++)
            if (!strcmp(lin.out_name[k], t->out_name[o])) c->sel[o] = k;
        if (c->sel[o] < 0) {
            rc_diag_add(diags, t->data_file, 0, 0, "output %s: expected a comfort output of the vehicle, found none", t->out_name[o]);
            st = RC_ERR_INPUT;
        }
    }
    double lo = c->o->f_lo, hi = c->o->f_hi > 0 ? c->o->f_hi : INFINITY;
    int *idx = malloc((size_t)t->n_f * sizeof *idx);
    if (!idx) return RC_ERR_NOMEM;
    for (int i = 0; i < t->n_f; i++)
        if (t->freq[i] > 0 && t->freq[i] >= lo && t->freq[i] <= hi) idx[r->n_f++] = i;
    size_t cells = (size_t)r->n_f * r->n_out * 2;
    r->freq = malloc((size_t)r->n_f * sizeof *r->freq);
    r->H_meas = malloc(cells * sizeof *r->H_meas);
    r->H_start = malloc(cells * sizeof *r->H_start);
    r->H_fit = malloc(cells * sizeof *r->H_fit);
    r->weight = malloc(cells * sizeof *r->weight);
    r->coherence = malloc(cells * sizeof *r->coherence);
    r->coherence_min = t->coherence_min;
    if (!r->freq || !r->H_meas || !r->H_start || !r->H_fit || !r->weight || !r->coherence) st = RC_ERR_NOMEM;
    for (int a = 0; a < r->n_f && st == RC_OK; a++) {
        int i = idx[a];
        r->freq[a] = t->freq[i];
        for (int q = 0; q < r->n_out * 2; q++) {
            size_t dst = (size_t)a * r->n_out * 2 + q, from = (size_t)i * t->n_out * 2 + q;
            double g2 = fmin(t->coh[from], 0.999);
            r->H_meas[dst] = t->H[from];
            r->coherence[dst] = t->coh[from];
            /* a channel on its own axis is fitted at its measured points only (not where it was interpolated) */
            bool here = !t->measured || t->measured[from];
            r->weight[dst] = t->H[from] == 0 || !here ? 0 : t->has_coherence ? g2 / (1 - g2) : 1;
            r->n_res += r->weight[dst] > 0 ? 2 : 0;
        }
    }
    free(idx);
    if (st == RC_OK && r->n_res <= r->n_par) {
        snprintf(c->why, sizeof c->why, "%d residuals for %d parameters", r->n_res, r->n_par);
        st = RC_ERR_NOT_IDENTIFIABLE;
    }
    return st;
}

/* Covariance, intervals and correlations from the Jacobian in u at the solution. */
static rc_status statistics(fit_ctx *c, const gsl_matrix *Ju, const double *u, double chi2, char *why, size_t n)
{
    rc_fit_result *r = c->r;
    size_t N = Ju->size1, P = Ju->size2;
    gsl_matrix *A = gsl_matrix_alloc(N, P), *V = gsl_matrix_alloc(P, P);
    gsl_vector *S = gsl_vector_alloc(P), *work = gsl_vector_alloc(P);
    if (!A || !V || !S || !work) { gsl_matrix_free(A); gsl_matrix_free(V); gsl_vector_free(S); gsl_vector_free(work); return RC_ERR_NOMEM; }
    /* J in p, columns scaled by |p|: d r / d ln p */
    for (size_t j = 0; j < P; j++) {
        double scale = fabs(r->value[j]) / dp_du(&r->par[j], u[j]);
        for (size_t i = 0; i < N; i++) gsl_matrix_set(A, i, j, gsl_matrix_get(Ju, i, j) * scale);
    }
    gsl_linalg_SV_decomp(A, V, S, work);
    double smax = gsl_vector_get(S, 0), smin = gsl_vector_get(S, P - 1);
    r->cond = smin > 0 ? smax / smin : INFINITY;
    rc_status st = RC_OK;
    if (!(r->cond <= c->o->cond_max)) {
        /* the direction the data do not see: the last right singular vector */
        size_t a = 0, b = 0;
        for (size_t j = 0; j < P; j++)
            if (fabs(gsl_matrix_get(V, j, P - 1)) > fabs(gsl_matrix_get(V, a, P - 1))) a = j;
        b = a == 0 && P > 1 ? 1 : 0;
        for (size_t j = 0; j < P; j++)
            if (j != a && fabs(gsl_matrix_get(V, j, P - 1)) > fabs(gsl_matrix_get(V, b, P - 1))) b = j;
        if (P == 1 || fabs(gsl_matrix_get(V, a, P - 1)) > 0.95)
            snprintf(why, n, "singular Jacobian (condition number %.3g > %.3g): the FRFs hardly depend on %s; fix it",
                     r->cond, c->o->cond_max, r->par[a].path);
        else snprintf(why, n, "singular Jacobian (condition number %.3g > %.3g): %s and %s change the FRFs alike "
                      "; fix one of them", r->cond, c->o->cond_max, r->par[a].path, r->par[b].path);
        st = RC_ERR_NOT_IDENTIFIABLE;
    }
    /* degrees of freedom: the residuals with a weight (zero-weight rows carry no data) */
    size_t Nw = (size_t)r->n_res;
    double s2 = Nw > P ? chi2 / (double)(Nw - P) : 0, t975 = gsl_cdf_tdist_Pinv(0.975, (double)(Nw > P ? Nw - P : 1));
    double cov[RC_FIT_MAX_PAR * RC_FIT_MAX_PAR];
    for (size_t i = 0; i < P && st == RC_OK; i++)
        for (size_t j = 0; j < P; j++) {
            double sum = 0;
            for (size_t k = 0; k < P; k++) {
                double sk = gsl_vector_get(S, k);
                sum += gsl_matrix_get(V, i, k) * gsl_matrix_get(V, j, k) / (sk * sk);
            }
            cov[i * P + j] = s2 * sum * fabs(r->value[i]) * fabs(r->value[j]);
        }
    for (size_t i = 0; i < P && st == RC_OK; i++) {
        r->sigma[i] = sqrt(cov[i * P + i]);
        r->ci95[i] = t975 * r->sigma[i];
        for (size_t j = 0; j < P; j++)
            r->corr[i * P + j] = cov[i * P + j] / sqrt(cov[i * P + i] * cov[j * P + j]);
    }
    gsl_matrix_free(A);
    gsl_matrix_free(V);
    gsl_vector_free(S);
    gsl_vector_free(work);
    return st;
}

/* A parameter the FRFs do not see, or two acting alike, found before iterating:
 * the conditioning of the Jacobian at the start values. */
static rc_status start_check(fit_ctx *c, const double *u, char *why, size_t n)
{
    rc_fit_result *r = c->r;
    size_t N = (size_t)r->n_f * r->n_out * 4, P = (size_t)r->n_par;
    gsl_matrix *J = gsl_matrix_alloc(N, P);
    if (!J) return RC_ERR_NOMEM;
    gsl_vector_const_view uv = gsl_vector_const_view_array(u, P);
    rc_status st = df_eval(&uv.vector, c, J) ? (c->st != RC_OK ? c->st : RC_ERR_NOMEM) : RC_OK;
    if (st != RC_OK) snprintf(why, n, "at the start values: %s", c->why);
    memcpy(r->value, r->start, sizeof r->value);
    char msg[400];
    if (st == RC_OK) st = statistics(c, J, u, 0, msg, sizeof msg);
    if (st == RC_ERR_NOT_IDENTIFIABLE) snprintf(why, n, "at the start values: %s", msg);
    gsl_matrix_free(J);
    return st;
}

static double weighted_rms(const rc_fit_result *r, const double complex *H)
{
    size_t cells = (size_t)r->n_f * r->n_out * 2;
    double *res = malloc(2 * cells * sizeof *res), sum = 0;
    if (!res) return NAN;
    residuals(r, H, res);
    for (size_t q = 0; q < 2 * cells; q++) sum += res[q] * res[q];
    free(res);
    return sqrt(sum / (double)r->n_res);
}

/* Levenberg-Marquardt from u0; leaves the solution in u and chi^2. */
static rc_status solve(fit_ctx *c, double *u, double *chi2, gsl_matrix **J_out, char *why, size_t n)
{
    rc_fit_result *r = c->r;
    size_t N = (size_t)r->n_f * r->n_out * 4, P = (size_t)r->n_par;
    gsl_multifit_nlinear_fdf fdf = { f_eval, df_eval, NULL, N, P, c, 0, 0, 0 };
    gsl_multifit_nlinear_parameters fp = gsl_multifit_nlinear_default_parameters();
    fp.trs = gsl_multifit_nlinear_trs_lm;
    gsl_multifit_nlinear_workspace *w = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &fp, N, P);
    if (!w) return RC_ERR_NOMEM;
    gsl_vector_view x0 = gsl_vector_view_array(u, P);
    int info = 0, e = gsl_multifit_nlinear_init(&x0.vector, &fdf, w);
    if (!e) e = gsl_multifit_nlinear_driver((size_t)c->o->max_iter, 1e-10, 1e-10, 0, NULL, NULL, &info, w);
    rc_status st = RC_OK;
    if (c->st != RC_OK) {
        st = c->st;
        snprintf(why, n, "during the fit: %s", c->why);
    } else if (e && e != GSL_EMAXITER) {
        st = RC_ERR_NOT_IDENTIFIABLE;
        snprintf(why, n, "the iterations stopped (%s)", gsl_strerror(e));
    } else if (e == GSL_EMAXITER) {
        st = RC_ERR_NOT_IDENTIFIABLE;
        snprintf(why, n, "no convergence in %d iterations", c->o->max_iter);
    }
    if (st == RC_OK) {
        gsl_vector *x = gsl_multifit_nlinear_position(w), *f = gsl_multifit_nlinear_residual(w);
        memcpy(u, x->data, P * sizeof *u);
        gsl_blas_ddot(f, f, chi2);
        r->iterations = (int)gsl_multifit_nlinear_niter(w);
        *J_out = gsl_matrix_alloc(N, P);
        if (!*J_out) st = RC_ERR_NOMEM;
        else {
            gsl_vector_view uv = gsl_vector_view_array(u, P);
            if (df_eval(&uv.vector, c, *J_out)) st = c->st != RC_OK ? c->st : RC_ERR_NOMEM;
        }
    }
    gsl_multifit_nlinear_free(w);
    return st;
}

/* Start values from the vehicle file, strictly inside their bounds. */
static rc_status start_values(const rc_vehicle_source *src, rc_fit_result *r, rc_vehicle *v, rc_diag_list *diags)
{
    rc_status st = RC_OK;
    const char *file = rc_vehicle_source_path(src);
    for (int j = 0; j < r->n_par; j++) {
        const rc_fit_param *q = &r->par[j];
        if (!rc_vehicle_source_value(src, q->path, &r->start[j])) {
            /* the schema's own message (unknown key, did-you-mean) when there is one */
            rc_override ov = { q->path, 1, "--vary", 0, 0 };
            size_t before = diags->n;
            if (rc_vehicle_source_apply(src, &ov, 1, v, diags) == RC_OK || diags->n == before)
                rc_diag_add(diags, file, 0, 0, "--vary %s: expected a numeric key the vehicle file sets, found none "
                            "(write the start value in the file)", q->path);
            st = RC_ERR_INPUT;
        } else if (!(q->lo < r->start[j] && r->start[j] < q->hi)) {
            rc_diag_add(diags, file, 0, 0, "--vary %s=%g:%g: expected bounds around the file's value %g", q->path, q->lo,
                        q->hi, r->start[j]);
            st = RC_ERR_INPUT;
        }
    }
    return st;
}

rc_status rc_fit(const rc_vehicle_source *src, const rc_rig_test *t, const rc_fit_options *o,
                 rc_fit_result **out, rc_diag_list *diags, char *why, size_t n)
{
    *out = NULL;
    why[0] = 0;
    rc_fit_result *r = calloc(1, sizeof *r);
    if (!r) return RC_ERR_NOMEM;
    fit_ctx c = { .src = src, .o = o, .r = r, .speed = t->speed > 0 ? t->speed : o->speed };
    c.v = malloc(sizeof *c.v);
    if (!c.v) { free(r); return RC_ERR_NOMEM; }
    r->speed = c.speed;
    r->n_par = o->n_par;
    memcpy(r->par, o->par, sizeof r->par);
    rc_status st = start_values(src, r, c.v, diags);
    rc_model *m0 = NULL;
    if (st == RC_OK) st = rc_vehicle_source_apply(src, NULL, 0, c.v, diags);
    if (st == RC_OK) st = rc_model_create(c.v, &m0);
    if (st == RC_OK) st = prepare(&c, t, m0, diags);
    rc_model_destroy(m0);
    if (st == RC_OK) st = model_frf(&c, r->start, r->H_start);
    double u[RC_FIT_MAX_PAR], chi2 = 0;
    for (int j = 0; j < r->n_par; j++) u[j] = log((r->start[j] - o->par[j].lo) / (o->par[j].hi - r->start[j]));
    gsl_matrix *J = NULL;
    rc_gsl_errors_off();
    if (st == RC_OK) st = start_check(&c, u, why, n);
    if (st == RC_OK) st = solve(&c, u, &chi2, &J, why, n);
    else if (!why[0]) snprintf(why, n, "%s", c.why);
    for (int j = 0; j < r->n_par; j++) r->value[j] = to_p(&r->par[j], u[j]);
    for (int j = 0; j < r->n_par && st == RC_OK; j++) {
        double range = o->par[j].hi - o->par[j].lo;
        if (r->value[j] - o->par[j].lo < 1e-3 * range || o->par[j].hi - r->value[j] < 1e-3 * range) {
            snprintf(why, n, "%s = %g reached its bound %g: the data want it outside %g:%g (widen the range or fix it)",
                     r->par[j].path, r->value[j], r->value[j] - o->par[j].lo < 1e-3 * range ? o->par[j].lo : o->par[j].hi,
                     o->par[j].lo, o->par[j].hi);
            st = RC_ERR_NOT_IDENTIFIABLE;
        }
    }
    if (st == RC_OK) st = statistics(&c, J, u, chi2, why, n);
    gsl_matrix_free(J);
    if (st == RC_OK) st = model_frf(&c, r->value, r->H_fit);
    free(c.v);
    if (st == RC_OK) {
        r->rms_start = weighted_rms(r, r->H_start);
        r->rms = weighted_rms(r, r->H_fit);
        *out = r;
        return RC_OK;
    }
    if (st != RC_OK && !why[0]) snprintf(why, n, "%s", c.why[0] ? c.why : rc_status_str(st));
    rc_fit_result_destroy(r);
    return st;
}
