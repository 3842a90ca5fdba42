/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Linearisation about a trim by central differences of the residual
 * r(q, qd, qdd, f, fd) = M qdd + h - Q. Truncation error is O(step^2 r''')
 * and rounding O(eps |r| / step); with |r| ~ 1e3 N and r''' ~ 1e6 per unit^3
 * the default step 1e-5 keeps both below 1e-8 relative (checked by test).
 * The kinematics of the trim's coordinates are made once: a difference in a
 * coordinate recomputes only the bodies it moves (rc_model_kin_update), one
 * in a rate or a road input none, and the sums of the terms that do not
 * read that input are taken from an evaluation at the trim; the same bits
 * as a whole evaluation. */
#include "ridecomfort/linearize.h"
#include "linearize_private.h"

#include "model_internal.h"

#include <stdbool.h>
#include <string.h>

/* d r / d q_c and d(tyre loads) / d q_c by central differences of
 * half-width h about the coordinates of k0 (k scratch). */
static void central_coord(const rc_model *m, rc_state *s, const rc_kin *k0, rc_kin *k, int c, double h,
                          double col[RC_NQ], double lc[2])
{
    double rp[RC_NQ], rm[RC_NQ], lp[2], lm[2], x0 = s->q[c];
    s->q[c] = x0 + h;
    rc_model_kin_update(m, s->q, c, k0, k);
    rc_model_residual_loads_kin(m, s, k, rp, lp);
    s->q[c] = x0 - h;
    rc_model_kin_update(m, s->q, c, k0, k);
    rc_model_residual_loads_kin(m, s, k, rm, lm);
    s->q[c] = x0;
    for (int i = 0; i < RC_NQ; i++) col[i] = (rp[i] - rm[i]) / (2 * h);
    for (int w = 0; w < 2; w++) lc[w] = (lp[w] - lm[w]) / (2 * h);
}

/* The same for input in at *x, which moves no body (a rate, a road input):
 * on the positions k, the sums before its first term from base, the
 * evaluation at s recorded by rc_model_residual_loads_rec. */
static void central_input(const rc_model *m, rc_state *s, rc_kin *k, const rc_eval_sums *base, double *x, int in,
                          double h, double col[RC_NQ], double lc[2])
{
    double rp[RC_NQ], rm[RC_NQ], lp[2], lm[2], x0 = *x;
    *x = x0 + h;
    rc_model_residual_loads_one(m, s, k, base, in, rp, lp);
    *x = x0 - h;
    rc_model_residual_loads_one(m, s, k, base, in, rm, lm);
    *x = x0;
    for (int i = 0; i < RC_NQ; i++) col[i] = (rp[i] - rm[i]) / (2 * h);
    for (int w = 0; w < 2; w++) lc[w] = (lp[w] - lm[w]) / (2 * h);
}

/* The rate terms C, C_road, Lqd, Lfd on the positions k of s->q (base: the
 * evaluation at s). */
static void rate_terms(const rc_model *m, rc_state *s, rc_kin *k, const rc_eval_sums *base, double step,
                       rc_linear *out)
{
    double col[RC_NQ], lc[2];
    for (int j = 0; j < RC_NQ; j++) {
        central_input(m, s, k, base, &s->qd[j], j, 10 * step, col, lc);
        for (int i = 0; i < RC_NQ; i++) out->C[i * RC_NQ + j] = col[i];
        for (int w = 0; w < 2; w++) out->Lqd[w * RC_NQ + j] = lc[w];
    }
    for (int r = 0; r < 2; r++) {
        central_input(m, s, k, base, &s->road_rate[r], RC_IN_ROAD_FRONT + r, 10 * step, col, lc);
        for (int i = 0; i < RC_NQ; i++) out->C_road[i * 2 + r] = -col[i];
        for (int w = 0; w < 2; w++) out->Lfd[w * 2 + r] = lc[w];
    }
}

/* The evaluation at s on k, recorded. */
static void record_base(const rc_model *m, const rc_state *s, rc_kin *k, rc_eval_sums *base)
{
    double r[RC_NQ], load[2];
    rc_model_residual_loads_rec(m, s, k, base, r, load);
}

/* "NAME_x" or "NAME_z" into dst (n bytes), cut as snprintf cuts it. */
static void output_name(char *dst, size_t n, const char *name, char axis)
{
    size_t len = strlen(name), k = len < n - 1 ? len : n - 1;
    memcpy(dst, name, k);
    if (k < n - 1) dst[k++] = '_';
    if (k < n - 1) dst[k++] = axis;
    dst[k] = 0;
}

/* The output rows D: each comfort point's x and z. */
static void output_rows(const rc_model *m, const rc_kin *k, rc_linear *out)
{
    const rc_vehicle *v = rc_model_vehicle(m);
    for (int p = 0; p < v->n_points; p++) {
        double pos[2], J[2 * RC_NQ];
        rc_model_point_kin(m, k, v->points[p].body, v->points[p].position, pos, J);
        for (int a = 0; a < 2; a++) {
            int row = out->n_out++;
            output_name(out->out_name[row], sizeof out->out_name[row], v->points[p].name, a ? 'z' : 'x');
            memcpy(&out->D[row * RC_NQ], &J[a * RC_NQ], RC_NQ * sizeof(double));
        }
    }
}

/* rc_linearize; cyclic false: the columns of the cyclic coordinates in K and
 * Lq left 0 instead of differenced. */
static rc_status linearize(const rc_model *m, const rc_trim *t, double step, bool cyclic, rc_linear *out)
{
    memset(out, 0, sizeof *out);
    out->n = RC_NQ;
    rc_state s = t->state;
    rc_kin k0, k;
    k.synced = 0; /* scratch of rc_model_kin_update */
    rc_model_kin_positions(m, s.q, &k0);
    rc_model_mass_matrix_kin(m, &k0, out->M);
    double col[RC_NQ], lc[2];
    for (int j = 0; j < RC_NQ; j++) {
        if (!cyclic && rc_coord_is_cyclic(j)) continue;
        central_coord(m, &s, &k0, &k, j, step, col, lc);
        for (int i = 0; i < RC_NQ; i++) out->K[i * RC_NQ + j] = col[i];
        for (int w = 0; w < 2; w++) out->Lq[w * RC_NQ + j] = lc[w];
    }
    rc_eval_sums base;
    record_base(m, &s, &k0, &base);
    for (int r = 0; r < 2; r++) {
        central_input(m, &s, &k0, &base, &s.road[r], RC_IN_ROAD_FRONT + r, step, col, lc);
        for (int i = 0; i < RC_NQ; i++) out->K_road[i * 2 + r] = -col[i];
        for (int w = 0; w < 2; w++) out->Lf[w * 2 + r] = lc[w];
    }
    rate_terms(m, &s, &k0, &base, step, out);
    out->static_load[0] = t->forces.tyre_load[0];
    out->static_load[1] = t->forces.tyre_load[1];
    out->wheelbase = t->wheelbase;
    out->speed = t->speed;
    output_rows(m, &k0, out);
    return RC_OK;
}

rc_status rc_linearize(const rc_model *m, const rc_trim *t, double step, rc_linear *out)
{
    return linearize(m, t, step, true, out);
}

rc_status rc_linearize_noncyclic(const rc_model *m, const rc_trim *t, double step, rc_linear *out)
{
    return linearize(m, t, step, false, out);
}

rc_status rc_linearize_rates(const rc_model *m, const rc_trim *t, double step, rc_linear *lin)
{
    rc_state s = t->state;
    rc_kin k;
    rc_model_kin_positions(m, s.q, &k);
    rc_eval_sums base;
    record_base(m, &s, &k, &base);
    rate_terms(m, &s, &k, &base, step, lin);
    return RC_OK;
}
