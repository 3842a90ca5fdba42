/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Linearisation about a trim by central differences of the residual
 * r(q, qd, qdd, f, fd) = M qdd + h - Q. Truncation error is O(step^2 r''')
 * and rounding O(eps |r| / step); with |r| ~ 1e3 N and r''' ~ 1e6 per unit^3
 * the default step 1e-5 keeps both below 1e-8 relative (checked by test). */
#include "ridecomfort/linearize.h"

#include <stdio.h>
#include <string.h>

/* d r / d x for the scalar x at *x, by a central difference of half-width h. */
static void central(const rc_model *m, rc_state *s, double *x, double h, double *col)
{
    double rp[RC_NQ], rm[RC_NQ], x0 = *x;
    *x = x0 + h;
    rc_model_residual(m, s, NULL, rp);
    *x = x0 - h;
    rc_model_residual(m, s, NULL, rm);
    *x = x0;
    for (int i = 0; i < RC_NQ; i++) col[i] = (rp[i] - rm[i]) / (2 * h);
}

/* d(tyre loads)/dx by the same central difference. */
static void central_load(const rc_model *m, rc_state *s, double *x, double h, double col[2])
{
    rc_forces fp, fm;
    double x0 = *x;
    *x = x0 + h;
    rc_model_forces(m, s, &fp);
    *x = x0 - h;
    rc_model_forces(m, s, &fm);
    *x = x0;
    for (int w = 0; w < 2; w++) col[w] = (fp.tyre_load[w] - fm.tyre_load[w]) / (2 * h);
}

rc_status rc_linearize(const rc_model *m, const rc_trim *t, double step, rc_linear *out)
{
    memset(out, 0, sizeof *out);
    out->n = RC_NQ;
    rc_state s = t->state;
    rc_model_mass_matrix(m, s.q, out->M);
    double col[RC_NQ];
    for (int j = 0; j < RC_NQ; j++) {
        central(m, &s, &s.q[j], step, col);
        for (int i = 0; i < RC_NQ; i++) out->K[i * RC_NQ + j] = col[i];
        central(m, &s, &s.qd[j], 10 * step, col);
        for (int i = 0; i < RC_NQ; i++) out->C[i * RC_NQ + j] = col[i];
    }
    for (int w = 0; w < 2; w++) {
        central(m, &s, &s.road[w], step, col);
        for (int i = 0; i < RC_NQ; i++) out->K_road[i * 2 + w] = -col[i];
        central(m, &s, &s.road_rate[w], 10 * step, col);
        for (int i = 0; i < RC_NQ; i++) out->C_road[i * 2 + w] = -col[i];
    }
    double lc[2];
    for (int j = 0; j < RC_NQ; j++) {
        central_load(m, &s, &s.q[j], step, lc);
        for (int w = 0; w < 2; w++) out->Lq[w * RC_NQ + j] = lc[w];
        central_load(m, &s, &s.qd[j], 10 * step, lc);
        for (int w = 0; w < 2; w++) out->Lqd[w * RC_NQ + j] = lc[w];
    }
    for (int r = 0; r < 2; r++) {
        central_load(m, &s, &s.road[r], step, lc);
        for (int w = 0; w < 2; w++) out->Lf[w * 2 + r] = lc[w];
        central_load(m, &s, &s.road_rate[r], 10 * step, lc);
        for (int w = 0; w < 2; w++) out->Lfd[w * 2 + r] = lc[w];
    }
    out->static_load[0] = t->forces.tyre_load[0];
    out->static_load[1] = t->forces.tyre_load[1];
    out->wheelbase = t->wheelbase;
    out->speed = t->speed;
    const rc_vehicle *v = rc_model_vehicle(m);
    for (int p = 0; p < v->n_points; p++) {
        double pos[2], J[2 * RC_NQ];
        rc_model_point(m, v->points[p].body, v->points[p].position, s.q, pos, J);
        for (int a = 0; a < 2; a++) {
            int row = out->n_out++;
            snprintf(out->out_name[row], sizeof out->out_name[row], "%s_%c",
                     v->points[p].name, a ? 'z' : 'x');
            memcpy(&out->D[row * RC_NQ], &J[a * RC_NQ], RC_NQ * sizeof(double));
        }
    }
    return RC_OK;
}

rc_status rc_linearize_rates(const rc_model *m, const rc_trim *t, double step, rc_linear *lin)
{
    rc_state s = t->state;
    double col[RC_NQ], lc[2];
    for (int j = 0; j < RC_NQ; j++) {
        central(m, &s, &s.qd[j], 10 * step, col);
        for (int i = 0; i < RC_NQ; i++) lin->C[i * RC_NQ + j] = col[i];
    }
    for (int w = 0; w < 2; w++) {
        central(m, &s, &s.road_rate[w], 10 * step, col);
        for (int i = 0; i < RC_NQ; i++) lin->C_road[i * 2 + w] = -col[i];
    }
    for (int j = 0; j < RC_NQ; j++) {
        central_load(m, &s, &s.qd[j], 10 * step, lc);
        for (int w = 0; w < 2; w++) lin->Lqd[w * RC_NQ + j] = lc[w];
    }
    for (int r = 0; r < 2; r++) {
        central_load(m, &s, &s.road_rate[r], 10 * step, lc);
        for (int w = 0; w < 2; w++) lin->Lfd[w * 2 + r] = lc[w];
    }
    return RC_OK;
}
