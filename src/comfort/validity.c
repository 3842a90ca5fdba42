/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Validity of a mission's linear result: tyre lift-off, suspension stops and
 * accelerations beyond g, each from the Gaussian statistics of the linear
 * response (analysis.h, rc_validity). */
#include <complex.h>
#include "ridecomfort/analysis.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define G_ACCEL 9.80665

static void reason(rc_validity *v, const char *fmt, double a, double b)
{
    if (v->n_reasons < 6) snprintf(v->reasons[v->n_reasons++], sizeof v->reasons[0], fmt, a, b);
    v->valid = false;
}

/* d(travel)/dq at the trim, by central differences of the model's travel. */
static void travel_gradient(const rc_model *m, const rc_trim *t, double g[2][RC_NQ])
{
    for (int j = 0; j < RC_NQ; j++) {
        rc_state sp = t->state, sm = t->state;
        const double h = 1e-6;
        sp.q[j] += h;
        sm.q[j] -= h;
        rc_forces fp, fm;
        rc_model_forces(m, &sp, &fp);
        rc_model_forces(m, &sm, &fm);
        for (int w = 0; w < 2; w++) g[w][j] = (fp.travel[w] - fm.travel[w]) / (2 * h);
    }
}

/* Mission-mean rms travel of both suspensions on the results' grid. */
static rc_status travel_rms(const rc_model *m, const rc_trim *t, const rc_linear *lin, const rc_results *r,
                            const rc_mission_result *mr, double rms[2])
{
    int nf = r->n_f;
    double g[2][RC_NQ];
    travel_gradient(m, t, g);
    double complex *h = malloc(4 * (size_t)nf * sizeof *h);
    double *psd = malloc((size_t)nf * sizeof *psd);
    if (!h || !psd) { free(h); free(psd); return RC_ERR_NOMEM; }
    rc_status st = RC_OK;
    for (int i = 0; i < nf; i++) {
        double complex Q[RC_NQ * 2];
        for (int k = 0; k < 4; k++) h[(size_t)k * nf + i] = 0;
        if (i == 0) continue; /* static: no dynamic travel */
        if ((st = rc_linear_response(lin, i * r->df, Q)) != RC_OK) break;
        for (int w = 0; w < 2; w++)
            for (int in = 0; in < 2; in++)
                for (int j = 0; j < RC_NQ; j++) h[(size_t)(2 * w + in) * nf + i] += g[w][j] * Q[j * 2 + in];
    }
    for (int w = 0; w < 2 && st == RC_OK; w++) {
        rc_mean_psd(nf, &h[(size_t)(2 * w) * nf], &h[(size_t)(2 * w + 1) * nf], mr->wa, mr->w, psd, NULL);
        double s = 0;
        for (int i = 1; i < nf; i++) s += 0.5 * (psd[i - 1] + psd[i]) * r->df;
        rms[w] = sqrt(s);
    }
    free(h);
    free(psd);
    return st;
}

rc_status rc_mission_validity(const rc_model *m, const rc_trim *t, const rc_linear *lin, const rc_results *r,
                              rc_mission_result *mr)
{
    rc_validity *v = &mr->validity;
    memset(v, 0, sizeof *v);
    v->valid = true;
    static const char *const wheel[2] = { "front", "rear" };
    for (int w = 0; w < 2; w++) {
        double a = mr->adhesion[w];
        v->lift_fraction[w] = isfinite(a) && a > 0 ? 0.5 * erfc(1 / (a * M_SQRT2)) : 0;
        if (isfinite(a) && a > RC_VALIDITY_ADHESION)
            reason(v, w ? "rear adhesion index %.3g > 0.5: the tyre would leave the road %.1f %% of the time"
                        : "front adhesion index %.3g > 0.5: the tyre would leave the road %.1f %% of the time",
                   a, 100 * v->lift_fraction[w]);
    }
    v->accel_rms_z = rc_weighted_rms(r->n_f, r->df, &mr->psd_mean[(size_t)r->saddle_z * r->n_f], RC_W_NONE,
                                     mr->mission.freq_max);
    if (v->accel_rms_z > 0.5 * G_ACCEL)
        reason(v, "saddle vertical rms %.3g m/s^2 > g/2 = %.3g m/s^2: the tyres would have to pull", v->accel_rms_z,
               0.5 * G_ACCEL);
    if (!m || !t || !lin) return RC_OK;
    v->checked = true;
    rc_status st = travel_rms(m, t, lin, r, mr, v->travel_rms);
    if (st != RC_OK) return st;
    const rc_vehicle *veh = rc_model_vehicle(m);
    const double stroke[2] = { veh->front.stroke, veh->rear.stroke };
    for (int w = 0; w < 2; w++) {
        v->travel_static[w] = t->forces.travel[w];
        v->travel_margin[w] = fmin(v->travel_static[w], stroke[w] - v->travel_static[w]);
        if (2 * v->travel_rms[w] > v->travel_margin[w]) {
            char fmt[200];
            snprintf(fmt, sizeof fmt, "%s travel 2 x rms = %%.3g m exceeds the %%.3g m to the nearer stop", wheel[w]);
            reason(v, fmt, 2 * v->travel_rms[w], v->travel_margin[w]);
        }
    }
    return RC_OK;
}
