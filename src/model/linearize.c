/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Linearisation about a trim by central differences of the residual
 * r(q, qd, qdd, f, fd) = M qdd + h - Q. Truncation error is O(step^2 r''')
 * and rounding O(eps |r| / step); with |r| ~ 1e3 N and r''' ~ 1e6 per unit^3
 * the default step 1e-5 keeps both below 1e-8 relative (checked by test). */
#include "ridecomfort/linearize.h"

#include "model_internal.h"

#include <stdio.h>
#include <string.h>

/* d r / d x and d(tyre loads) / d x for the scalar x at *x, by central
 * differences of half-width h, from one model evaluation per side. */
static void central(const rc_model *m, rc_state *s, double *x, double h, double col[RC_NQ], double lc[2])
{
    double rp[RC_NQ], rm[RC_NQ], lp[2], lm[2], x0 = *x;
    *x = x0 + h;
    rc_model_residual_loads(m, s, rp, lp);
    *x = x0 - h;
    rc_model_residual_loads(m, s, rm, lm);
    *x = x0;
    for (int i = 0; i < RC_NQ; i++) col[i] = (rp[i] - rm[i]) / (2 * h);
    for (int w = 0; w < 2; w++) lc[w] = (lp[w] - lm[w]) / (2 * h);
}

/* central() for a rate x: the kinematics of the positions k done once for
 * all of them (the same bits). */
static void central_rate(const rc_model *m, rc_state *s, rc_kin *k, double *x, double h, double col[RC_NQ],
                         double lc[2])
{
    double rp[RC_NQ], rm[RC_NQ], lp[2], lm[2], x0 = *x;
    *x = x0 + h;
    rc_model_residual_loads_kin(m, s, k, rp, lp);
    *x = x0 - h;
    rc_model_residual_loads_kin(m, s, k, rm, lm);
    *x = x0;
    for (int i = 0; i < RC_NQ; i++) col[i] = (rp[i] - rm[i]) / (2 * h);
    for (int w = 0; w < 2; w++) lc[w] = (lp[w] - lm[w]) / (2 * h);
}

/* The rate terms C, C_road, Lqd, Lfd. */
static void rate_terms(const rc_model *m, rc_state *s, double step, rc_linear *out)
{
    double col[RC_NQ], lc[2];
    rc_kin k;
    rc_model_kin_positions(m, s->q, &k);
    for (int j = 0; j < RC_NQ; j++) {
        central_rate(m, s, &k, &s->qd[j], 10 * step, col, lc);
        for (int i = 0; i < RC_NQ; i++) out->C[i * RC_NQ + j] = col[i];
        for (int w = 0; w < 2; w++) out->Lqd[w * RC_NQ + j] = lc[w];
    }
    for (int r = 0; r < 2; r++) {
        central_rate(m, s, &k, &s->road_rate[r], 10 * step, col, lc);
        for (int i = 0; i < RC_NQ; i++) out->C_road[i * 2 + r] = -col[i];
        for (int w = 0; w < 2; w++) out->Lfd[w * 2 + r] = lc[w];
    }
}

rc_status rc_linearize(const rc_model *m, const rc_trim *t, double step, rc_linear *out)
{
    memset(out, 0, sizeof *out);
    out->n = RC_NQ;
    rc_state s = t->state;
    rc_model_mass_matrix(m, s.q, out->M);
    double col[RC_NQ], lc[2];
    for (int j = 0; j < RC_NQ; j++) {
        central(m, &s, &s.q[j], step, col, lc);
        for (int i = 0; i < RC_NQ; i++) out->K[i * RC_NQ + j] = col[i];
        for (int w = 0; w < 2; w++) out->Lq[w * RC_NQ + j] = lc[w];
    }
    for (int r = 0; r < 2; r++) {
        central(m, &s, &s.road[r], step, col, lc);
        for (int i = 0; i < RC_NQ; i++) out->K_road[i * 2 + r] = -col[i];
        for (int w = 0; w < 2; w++) out->Lf[w * 2 + r] = lc[w];
    }
    rate_terms(m, &s, step, out);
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
    rate_terms(m, &s, step, lin);
    return RC_OK;
}
