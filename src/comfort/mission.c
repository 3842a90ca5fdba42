/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Missions: speed densities, quadrature over speed, and the mission weights
 * of paper eq. 25-27. */
#include <complex.h>
#include "ridecomfort/mission.h"
#include "mission_private.h"
#include "road_private.h"

#include <math.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_gamma.h>

/* cs + i sn exactly (what C11's CMPLX does; clang 14 with glibc 2.36 lacks
 * it): a complex is an array of its real and imaginary parts (C11 6.2.5). */
static inline double complex complex_of(double re, double im)
{
    double complex z;
    ((double *)&z)[0] = re;
    ((double *)&z)[1] = im;
    return z;
}

#define GL_ORDER RC_SPEED_GL_ORDER
#define GRADING_LEVELS 12
#define TAYLOR_TERMS 12     /* moments j = 0..11: remainder x^12/12! < 3e-11 for x <= 0.7 */
#define TAYLOR_RANGE 0.7    /* max  2 pi f_max |dp| / vmin  before recomputing */

rc_mission rc_mission_defaults(void)
{
    rc_mission m;
    memset(&m, 0, sizeof m);
    m.speed.kind = RC_SPEED_BETA;
    m.speed.vmin = 5;
    m.speed.vmax = 35;
    m.speed.a = m.speed.b = 1;
    rc_road_from_class("average", &m.road);
    m.weight_x = RC_WD;
    m.weight_z = RC_WK;
    m.weight_hand = RC_WH;
    m.kx = 1.4;
    m.kz = 1;
    m.freq_max = 20;
    m.quad_panels = 8;
    return m;
}

/* The constant of a beta density's log: ln B(a, b) + (a + b - 1) ln L. */
typedef struct {
    double lnbeta, lnL;
} beta_const;

static beta_const beta_constants(const rc_speed_density *d)
{
    beta_const c = { 0, 0 };
    if (d->kind != RC_SPEED_HISTOGRAM && !(d->a == 1 && d->b == 1)) {
        c.lnbeta = gsl_sf_lnbeta(d->a, d->b);
        c.lnL = (d->a + d->b - 1) * log(d->vmax - d->vmin);
    }
    return c;
}

/* rc_speed_pdf with the constants computed once (the same bits). */
static double speed_pdf(const rc_speed_density *d, const beta_const *c, double v)
{
    if (v < d->vmin || v > d->vmax) return 0;
    if (d->kind == RC_SPEED_HISTOGRAM) {
        for (int i = 0; i < d->n_bins; i++)
            if (v <= d->edges[i + 1]) return d->density[i];
        return 0;
    }
    double L = d->vmax - d->vmin, x = v - d->vmin, y = d->vmax - v;
    if (d->a == 1 && d->b == 1) return 1 / L;
    double lp = (d->a - 1) * log(x) + (d->b - 1) * log(y) - c->lnbeta - c->lnL;
    if ((x == 0 && d->a > 1) || (y == 0 && d->b > 1)) return 0;
    return exp(lp);
}

/* speed_pdf of a beta density other than the uniform one, given
 * lx = log(v - vmin) and ly = log(vmax - v): the same operations. */
static double beta_pdf_logs(const rc_speed_density *d, const beta_const *c, double v, double lx, double ly)
{
    if (v < d->vmin || v > d->vmax) return 0;
    double x = v - d->vmin, y = d->vmax - v;
    double lp = (d->a - 1) * lx + (d->b - 1) * ly - c->lnbeta - c->lnL;
    if ((x == 0 && d->a > 1) || (y == 0 && d->b > 1)) return 0;
    return exp(lp);
}

/* Whether speed_pdf takes logs of the node: a beta density but the uniform one. */
static bool pdf_logs(const rc_speed_density *d)
{
    return d->kind != RC_SPEED_HISTOGRAM && !(d->a == 1 && d->b == 1);
}

double rc_speed_pdf(const rc_speed_density *d, double v)
{
    beta_const c = beta_constants(d);
    return speed_pdf(d, &c, v);
}

double rc_speed_mean(const rc_speed_density *d)
{
    if (d->kind == RC_SPEED_HISTOGRAM) {
        double s = 0;
        for (int i = 0; i < d->n_bins; i++)
            s += d->density[i] * 0.5 * (d->edges[i + 1] * d->edges[i + 1] - d->edges[i] * d->edges[i]);
        return s;
    }
    return d->vmin + (d->vmax - d->vmin) * d->a / (d->a + d->b);
}

double rc_speed_std(const rc_speed_density *d)
{
    double mu = rc_speed_mean(d);
    if (d->kind == RC_SPEED_HISTOGRAM) {
        double s = 0;
        for (int i = 0; i < d->n_bins; i++) {
            double a = d->edges[i] - mu, b = d->edges[i + 1] - mu;
            s += d->density[i] * (b * b * b - a * a * a) / 3;
        }
        return sqrt(s);
    }
    double a = d->a, b = d->b, L = d->vmax - d->vmin;
    return L * sqrt(a * b / ((a + b) * (a + b) * (a + b + 1)));
}

static int cmp_double(const void *pa, const void *pb)
{
    double a = *(const double *)pa, b = *(const double *)pb;
    return (a > b) - (a < b);
}

/* Speed nodes being made: speeds v and Jacobians jac (n so far), and when
 * pa is not NULL each panel's ends in u (pa, pb) and first node (pk; then
 * pk[np] = n). */
typedef struct {
    double *v, *jac;
    int n, np;
    double *pa, *pb;
    int *pk;
} points;

enum { MAX_PANELS = RC_MAX_SPEED_NODES / GL_ORDER + 2 }; /* panels with a node */

/* Gauss-Legendre in u = 1/V on [a, b] (u), appended to o with the Jacobian
 * dV = du / u^2 (the density comes after: node_weights). */
static void panel(const gsl_integration_glfixed_table *t, double a, double b, points *o)
{
    if (o->pa && o->n < RC_MAX_SPEED_NODES) {
        o->pa[o->np] = a;
        o->pb[o->np] = b;
        o->pk[o->np++] = o->n;
    }
    for (size_t i = 0; i < GL_ORDER && o->n < RC_MAX_SPEED_NODES; i++) {
        double ui, wi;
        gsl_integration_glfixed_point(a, b, i, &ui, &wi, t);
        o->v[o->n] = 1 / ui;
        o->jac[o->n++] = wi / (ui * ui);
    }
}

/* [a, b] (u) as panels shrinking geometrically (by 2) towards one end, where
 * a beta density has its power-law behaviour. */
static void graded(const gsl_integration_glfixed_table *t, double a, double b, bool toward_a, points *o)
{
    double prev = toward_a ? a : b;
    for (int g = GRADING_LEVELS; g >= 0; g--) {
        double x = toward_a ? a + (b - a) * ldexp(1, -g) : b - (b - a) * ldexp(1, -g);
        if (toward_a) panel(t, prev, x, o);
        else panel(t, x, prev, o);
        prev = x;
    }
}

/* The pieces between breaks (vmin, vmax, histogram edges, the road's corner
 * speed) and the panels of each: everything the nodes depend on. */
typedef struct {
    int nb;
    double br[RC_MAX_BINS + 4];
    int panels[RC_MAX_BINS + 4];
} node_plan;

static void plan_nodes(const rc_mission *m, double freq_hz, double wheelbase, node_plan *pl)
{
    const rc_speed_density *sd = &m->speed;
    int nb = 0;
    pl->br[nb++] = sd->vmin;
    pl->br[nb++] = sd->vmax;
    if (sd->kind == RC_SPEED_HISTOGRAM)
        for (int i = 1; i < sd->n_bins; i++) pl->br[nb++] = sd->edges[i];
    double corner = freq_hz / m->road.n0; /* road exponent changes at V = f / n0 */
    if (corner > sd->vmin && corner < sd->vmax) pl->br[nb++] = corner;
    qsort(pl->br, (size_t)nb, sizeof *pl->br, cmp_double);
    pl->nb = nb;
    int P0 = m->quad_panels > 0 ? m->quad_panels : 8;
    for (int p = 0; p + 1 < nb; p++) {
        double c = pl->br[p], d = pl->br[p + 1];
        /* periods of exp(i 2 pi f p u) over the piece: two panels each */
        pl->panels[p] = d > c ? P0 + (int)ceil(2 * freq_hz * wheelbase * (1 / c - 1 / d)) : 0;
    }
}

static bool same_plan(const node_plan *a, const node_plan *b)
{
    if (a->nb != b->nb) return false;
    for (int p = 0; p < a->nb; p++)
        if (a->br[p] != b->br[p] || (p + 1 < a->nb && a->panels[p] != b->panels[p])) return false;
    return true;
}

/* Whether a beta density's nodes are graded at vmin (largest u), at vmax. */
static bool grade_lo(const rc_speed_density *sd) { return sd->kind == RC_SPEED_BETA && sd->a != 1; }
static bool grade_hi(const rc_speed_density *sd) { return sd->kind == RC_SPEED_BETA && sd->b != 1; }

/* The nodes of plan pl for sd's grading into o (from none). */
static void plan_points(const rc_speed_density *sd, const node_plan *pl, const gsl_integration_glfixed_table *table,
                        points *o)
{
    const bool lo = grade_lo(sd), hi = grade_hi(sd);
    o->n = o->np = 0;
    for (int p = 0; p + 1 < pl->nb; p++) {
        double c = pl->br[p], d = pl->br[p + 1];
        if (!(d > c)) continue;
        double ua = 1 / d, ub = 1 / c;
        int P = pl->panels[p];
        double h = (ub - ua) / P;
        for (int q = 0; q < P; q++) {
            double a = ua + q * h, b = q == P - 1 ? ub : ua + (q + 1) * h;
            bool at_vmax = hi && q == 0 && d == sd->vmax;
            bool at_vmin = lo && q == P - 1 && c == sd->vmin;
            if (at_vmax && at_vmin) {
                double mid = 0.5 * (a + b);
                graded(table, a, mid, true, o);
                graded(table, mid, b, false, o);
            } else if (at_vmax || at_vmin) {
                graded(table, a, b, at_vmax, o);
            } else {
                panel(table, a, b, o);
            }
        }
    }
    if (o->pa) o->pk[o->np] = o->n;
}

/* The nodes' weights w = jac p(v) (w may be jac: in place). */
static void node_weights(const rc_speed_density *sd, int n, const double *v, const double *jac, double *w)
{
    const beta_const bc = beta_constants(sd);
    for (int k = 0; k < n; k++) w[k] = jac[k] * speed_pdf(sd, &bc, v[k]);
}

/* node_weights of a density with pdf_logs, given the nodes' logs. */
static void node_weights_logs(const rc_speed_density *sd, int n, const double *v, const double *jac,
                              const double *lx, const double *ly, double *w)
{
    const beta_const bc = beta_constants(sd);
    for (int k = 0; k < n; k++) w[k] = jac[k] * beta_pdf_logs(sd, &bc, v[k], lx[k], ly[k]);
}

static int fill_nodes(const rc_mission *m, const node_plan *pl, const gsl_integration_glfixed_table *table,
                      double *v, double *w)
{
    points o = { .v = v, .jac = w };
    plan_points(&m->speed, pl, table, &o);
    node_weights(&m->speed, o.n, v, w, w);
    return o.n;
}

int rc_speed_nodes(const rc_mission *m, double freq_hz, double wheelbase, double *v, double *w)
{
    gsl_integration_glfixed_table *table = gsl_integration_glfixed_table_alloc(GL_ORDER);
    if (!table) return 0;
    node_plan pl;
    plan_nodes(m, freq_hz, wheelbase, &pl);
    int k = fill_nodes(m, &pl, table, v, w);
    gsl_integration_glfixed_table_free(table);
    return k;
}

struct rc_mission_weights {
    rc_mission m;
    rc_grid grid;
    double p0;                         /* m, expansion point */
    double *wa;                        /* n */
    double *mom;                       /* TAYLOR_TERMS × 2 × n: term t's real parts from 2 t n, imaginary from (2 t + 1) n */
    _Atomic(struct node_entry *) *kept; /* n: nodes kept by rc_mission_weights_exact, or NULL */
};

/* The moments M[t] += e d^t of nodes, e = er + i ei, d = +0 + i di (what
 * I * om / v is): each product as -fcx-limited-range forms it (re = a c -
 * b d, im = a d + b c, c = +0 as in d), each sum in the order of the nodes. */
static void node_terms(double M[2 * TAYLOR_TERMS], double er, double ei, double di)
{
    const double c = 0;
    for (int t = 0; t < TAYLOR_TERMS; t++) {
        M[2 * t] += er;
        M[2 * t + 1] += ei;
        double a = er, b = ei;
        er = a * c - b * di;
        ei = a * di + b * c;
    }
}

#if defined(__GNUC__)
/* Four nodes side by side (so that they vectorise): their terms in vectors,
 * then added to the sums node after node by a 4 x 4 transpose. */
typedef double v4d __attribute__((vector_size(4 * sizeof(double))));
#if defined(__clang__)
#define SHUF(a, b, i, j, k, l) __builtin_shufflevector(a, b, i, j, k, l)
#else
typedef long long v4i __attribute__((vector_size(4 * sizeof(long long))));
#define SHUF(a, b, i, j, k, l) __builtin_shuffle(a, b, (v4i){ i, j, k, l })
#endif

/* The sums of terms 4g..4g+3 (re, im) side by side in r[g], i[g]. */
enum { TAYLOR_GROUPS = TAYLOR_TERMS / 4 };
_Static_assert(TAYLOR_TERMS % 4 == 0, "the sums are laid out in groups of four terms");

typedef struct {
    v4d r[TAYLOR_GROUPS], i[TAYLOR_GROUPS];
} moment_sums;

/* *s + lane 0 of x[0..3] as a vector, then + lane 1, 2, 3: each of the
 * four sums in the order of the nodes. */
static inline void add_lanes(v4d *s, const v4d *x)
{
    v4d t0 = SHUF(x[0], x[1], 0, 4, 2, 6), t1 = SHUF(x[0], x[1], 1, 5, 3, 7);
    v4d t2 = SHUF(x[2], x[3], 0, 4, 2, 6), t3 = SHUF(x[2], x[3], 1, 5, 3, 7);
    *s += SHUF(t0, t2, 0, 1, 4, 5);
    *s += SHUF(t1, t3, 0, 1, 4, 5);
    *s += SHUF(t0, t2, 2, 3, 6, 7);
    *s += SHUF(t1, t3, 2, 3, 6, 7);
}

/* Nodes k..k+3's terms into S. */
static inline void terms4(moment_sums *S, const double *er0, const double *ei0, const double *di, int k)
{
    v4d R[TAYLOR_TERMS], J[TAYLOR_TERMS], D, c = { 0, 0, 0, 0 };
    memcpy(&R[0], &er0[k], sizeof R[0]);
    memcpy(&J[0], &ei0[k], sizeof J[0]);
    memcpy(&D, &di[k], sizeof D);
    for (int t = 1; t < TAYLOR_TERMS; t++) {
        R[t] = R[t - 1] * c - J[t - 1] * D;
        J[t] = R[t - 1] * D + J[t - 1] * c;
    }
    for (int g = 0; g < TAYLOR_GROUPS; g++) {
        add_lanes(&S->r[g], &R[4 * g]);
        add_lanes(&S->i[g], &J[4 * g]);
    }
}

static void sums_load(moment_sums *S, const double *M)
{
    for (int g = 0; g < TAYLOR_GROUPS; g++)
        for (int t = 0; t < 4; t++) {
            S->r[g][t] = M[2 * (4 * g + t)];
            S->i[g][t] = M[2 * (4 * g + t) + 1];
        }
}

static void sums_store(const moment_sums *S, double *M)
{
    for (int g = 0; g < TAYLOR_GROUPS; g++)
        for (int t = 0; t < 4; t++) {
            M[2 * (4 * g + t)] = S->r[g][t];
            M[2 * (4 * g + t) + 1] = S->i[g][t];
        }
}
#endif

/* node_terms of n nodes in order. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__ELF__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
static void accumulate(int n, const double *er, const double *ei, const double *di, double M[2 * TAYLOR_TERMS])
{
    int k = 0;
#if defined(__GNUC__)
    moment_sums S;
    sums_load(&S, M);
    for (; k + 4 <= n; k += 4) terms4(&S, er, ei, di, k);
    sums_store(&S, M);
#endif
    for (; k < n; k++) node_terms(M, er[k], ei[k], di[k]);
}

/* What one series keeps while a range of frequencies is filled: its nodes
 * (v, w) under the plan it filled last (cur: where the next plan goes),
 * the phases at them (road PSD, cos and sin of 2 pi f p0 / v, 2 pi f / v)
 * and the moments' terms. */
typedef struct {
    node_plan plan[2];
    int cur, n;
    bool have;
    double *v, *w, *jac, *lx, *ly, *psd, *cs, *sn, *di, *er, *ei;
    int np;                   /* the nodes' panels: ends pa, pb (u), first nodes pk */
    double *pa, *pb;
    int *pk;
} fill_state;

enum { FILL_ARRAYS = 11 };

/* Whether series a and b have the same phases at the same nodes: the
 * same p0, frequencies and road. */
static bool same_point_phases(const rc_mission_weights *a, const rc_mission_weights *b)
{
    const rc_road *r = &a->m.road, *q = &b->m.road;
    return a->p0 == b->p0 && a->grid.df == b->grid.df && r->S0 == q->S0 && r->n0 == q->n0 && r->n1 == q->n1
           && r->n2 == q->n2;
}

/* Whether series a and b have the same nodes under the same plan, the same
 * logs there and the same phases: also the same speed range, grading and
 * kind of density (pdf_logs). */
static bool same_phases(const rc_mission_weights *a, const rc_mission_weights *b)
{
    const rc_speed_density *x = &a->m.speed, *y = &b->m.speed;
    return same_point_phases(a, b) && x->vmin == y->vmin && x->vmax == y->vmax && grade_lo(x) == grade_lo(y)
           && grade_hi(x) == grade_hi(y) && pdf_logs(x) == pdf_logs(y);
}

/* The nodes of consecutive frequencies are the same whenever their plan is
 * (above the road's corner speed range the panels change only every few
 * frequencies): they are reused, the same values (they depend on the plan
 * alone, so frequencies computed in separate ranges get the same bits too).
 * Series st's nodes under its new plan (at cur) unless it has them: the
 * points and logs of src's (the same plan) when src is not st. */
static void nodes_at(const rc_mission_weights *mw, const gsl_integration_glfixed_table *table, fill_state *st,
                     const fill_state *src)
{
    if (st->have && same_plan(&st->plan[st->cur], &st->plan[1 - st->cur])) return;
    const rc_speed_density *sd = &mw->m.speed;
    const bool logs = pdf_logs(sd);
    if (src != st) {
        st->n = src->n;
        st->np = src->np;
        memcpy(st->v, src->v, (size_t)st->n * sizeof *st->v);
        memcpy(st->jac, src->jac, (size_t)st->n * sizeof *st->jac);
        if (logs) memcpy(st->lx, src->lx, (size_t)st->n * sizeof *st->lx);
        if (logs) memcpy(st->ly, src->ly, (size_t)st->n * sizeof *st->ly);
        memcpy(st->pa, src->pa, (size_t)st->np * sizeof *st->pa);
        memcpy(st->pb, src->pb, (size_t)st->np * sizeof *st->pb);
        memcpy(st->pk, src->pk, (size_t)(st->np + 1) * sizeof *st->pk);
    } else {
        points o = { .v = st->v, .jac = st->jac, .pa = st->pa, .pb = st->pb, .pk = st->pk };
        plan_points(sd, &st->plan[st->cur], table, &o);
        st->n = o.n;
        st->np = o.np;
        for (int k = 0; logs && k < st->n; k++) {
            st->lx[k] = log(st->v[k] - sd->vmin);
            st->ly[k] = log(sd->vmax - st->v[k]);
        }
    }
    if (logs) node_weights_logs(sd, st->n, st->v, st->jac, st->lx, st->ly, st->w);
    else node_weights(sd, st->n, st->v, st->jac, st->w);
    st->have = true;
    st->cur = 1 - st->cur;
}

/* Nodes j0 <= j < j1's phases. e^(i x) as cos x + i sin x, what cexp
 * gives for a purely imaginary argument (exp(0) = 1 exactly). */
static void phases_range(const rc_mission_weights *mw, double f, fill_state *st, int j0, int j1)
{
    const double om = 2 * M_PI * f;
    for (int j = j0; j < j1; j++) {
        double x = om * mw->p0 / st->v[j];
        st->psd[j] = rc_road_psd_hz_inline(&mw->m.road, f, st->v[j]); /* no call through the PLT */
        st->sn[j] = sin(x);
        st->cs[j] = cos(x);
        st->di[j] = om / st->v[j];
    }
}

/* Where ref has panel i of st (the same ends and nodes), from *pos on; -1: nowhere. */
static int find_panel(const fill_state *ref, const fill_state *st, int i, int *pos)
{
    for (int j = *pos; j < ref->np; j++)
        if (ref->pa[j] == st->pa[i] && ref->pb[j] == st->pb[i]
            && ref->pk[j + 1] - ref->pk[j] == st->pk[i + 1] - st->pk[i]) {
            *pos = j + 1;
            return j;
        }
    return -1;
}

/* st's phases at frequency f: where ref (NULL: none; the same phases at the
 * same nodes) has a panel of st, copied (the same nodes: the same values),
 * the others computed. */
static void phases_at(const rc_mission_weights *mw, double f, fill_state *st, const fill_state *ref)
{
    if (!ref) { phases_range(mw, f, st, 0, st->n); return; }
    int pos = 0;
    for (int i = 0; i < st->np; i++) {
        int j = find_panel(ref, st, i, &pos), k0 = st->pk[i], m = st->pk[i + 1] - k0;
        if (j < 0) { phases_range(mw, f, st, k0, k0 + m); continue; }
        size_t bytes = (size_t)m * sizeof(double);
        memcpy(&st->psd[k0], &ref->psd[ref->pk[j]], bytes);
        memcpy(&st->sn[k0], &ref->sn[ref->pk[j]], bytes);
        memcpy(&st->cs[k0], &ref->cs[ref->pk[j]], bytes);
        memcpy(&st->di[k0], &ref->di[ref->pk[j]], bytes);
    }
}

/* Frequency i's moments from st's nodes and ph's phases: e = g e^(i x) =
 * (g cs, g sn), g = w G(f, v); each sum in the order of the nodes. */
static void moments_at(rc_mission_weights *mw, int i, const fill_state *ph, fill_state *st)
{
    double wa = 0;
    for (int j = 0; j < st->n; j++) {
        double g = st->w[j] * ph->psd[j];
        st->er[j] = g * ph->cs[j];
        st->ei[j] = g * ph->sn[j];
        wa += g;
    }
    double M[2 * TAYLOR_TERMS] = { 0 };
    accumulate(st->n, st->er, st->ei, ph->di, M);
    const size_t n = (size_t)mw->grid.n;
    for (size_t t = 0; t < TAYLOR_TERMS; t++) {
        mw->mom[2 * t * n + (size_t)i] = M[2 * t];
        mw->mom[(2 * t + 1) * n + (size_t)i] = M[2 * t + 1];
    }
    mw->wa[i] = wa;
}

/* Series k's plan at f (into st[k] at cur) and the series whose nodes and
 * phases it shares: the first before it with the same phases and now the
 * same plan, else k. */
static int plan_at(rc_mission_weights *const *mw, double f, fill_state *st, int k)
{
    plan_nodes(&mw[k]->m, f, mw[k]->p0 + 0.5, &st[k].plan[st[k].cur]);
    for (int q = 0; q < k; q++)
        if (same_phases(mw[q], mw[k]) && same_plan(&st[q].plan[1 - st[q].cur], &st[k].plan[st[k].cur]))
            return q;
    return k;
}

/* A series before k that computed its own phases at this frequency (src[r]
 * = r) with the same phases at the same nodes as k, or NULL. */
static const fill_state *phase_ref(rc_mission_weights *const *mw, const fill_state *st, const int *src, int k)
{
    for (int r = 0; r < k; r++)
        if (src[r] == r && same_point_phases(mw[r], mw[k])) return &st[r];
    return NULL;
}

static void fill_at(rc_mission_weights *const *mw, int n, int i, const gsl_integration_glfixed_table *table,
                    fill_state *st)
{
    const double f = i * mw[0]->grid.df;
    int src[RC_MAX_FILL_SERIES];
    for (int k = 0; k < n; k++) {
        if (f == 0) {
            for (size_t t = 0; t < 2 * TAYLOR_TERMS; t++) mw[k]->mom[t * (size_t)mw[k]->grid.n + (size_t)i] = 0;
            mw[k]->wa[i] = 0;
            continue;
        }
        int q = src[k] = plan_at(mw, f, st, k);
        nodes_at(mw[k], table, &st[k], &st[q]);
        if (q == k) phases_at(mw[k], f, &st[k], phase_ref(mw, st, src, k));
        moments_at(mw[k], i, &st[q], &st[k]);
    }
}

rc_status rc_mission_weights_fill_all(rc_mission_weights *const *mw, int n, int i0, int i1)
{
    if (n < 1 || n > RC_MAX_FILL_SERIES) return RC_ERR_INPUT;
    fill_state st[RC_MAX_FILL_SERIES];
    const size_t per = FILL_ARRAYS * RC_MAX_SPEED_NODES + 2 * MAX_PANELS;
    double *buf = malloc((size_t)n * per * sizeof *buf);
    int *pk = malloc((size_t)n * MAX_PANELS * sizeof *pk);
    gsl_integration_glfixed_table *table = gsl_integration_glfixed_table_alloc(GL_ORDER);
    rc_status st_ = buf && pk && table ? RC_OK : RC_ERR_NOMEM;
    for (int k = 0; k < n && st_ == RC_OK; k++) {
        double *a[FILL_ARRAYS], *b = buf + (size_t)k * per;
        for (int q = 0; q < FILL_ARRAYS; q++) a[q] = b + (size_t)q * RC_MAX_SPEED_NODES;
        st[k] = (fill_state){ .v = a[0], .w = a[1], .jac = a[2], .lx = a[3], .ly = a[4], .psd = a[5], .cs = a[6],
                              .sn = a[7], .di = a[8], .er = a[9], .ei = a[10],
                              .pa = b + FILL_ARRAYS * RC_MAX_SPEED_NODES,
                              .pb = b + FILL_ARRAYS * RC_MAX_SPEED_NODES + MAX_PANELS, .pk = pk + k * MAX_PANELS };
    }
    for (int i = i0; i < i1 && st_ == RC_OK; i++) fill_at(mw, n, i, table, st);
    gsl_integration_glfixed_table_free(table);
    free(buf);
    free(pk);
    return st_;
}

rc_status rc_mission_weights_fill(rc_mission_weights *mw, int i0, int i1)
{
    return rc_mission_weights_fill_all(&mw, 1, i0, i1);
}

/* One frequency's nodes and road terms g = w G(f, v) under one plan: kept
 * for the exact weights of later designs with that plan (immutable once
 * published; each value depends on the frequency and the plan alone). */
typedef struct node_entry {
    node_plan plan;
    int n;
    double *v, *g;                     /* into data: n each */
    double data[];
} node_entry;

/* The weights at frequency f about the wheelbase p itself: the zeroth
 * moments alone (dp = 0 makes every other term +-0), the same operations
 * in the same order as moments_at's. */
static void exact_sum(double f, double p, const node_entry *e, double *wa, double complex *wi)
{
    const double om = 2 * M_PI * f;
    double a = 0, re = 0, im = 0;
    for (int j = 0; j < e->n; j++) {
        double x = om * p / e->v[j], sn = sin(x), cs = cos(x);
        re += e->g[j] * cs;
        im += e->g[j] * sn;
        a += e->g[j];
    }
    *wa = a;
    *wi = complex_of(0 + re, 0 + im); /* as the series' sum from 0 */
}

/* One thread's nodes of the plan it filled last. */
typedef struct {
    node_plan plan;
    bool have;
    int n;
    double *v, *w;
    gsl_integration_glfixed_table *table;
} node_buf;

/* Frequency i's entry under plan pl: mw's kept one when it has pl, else a
 * new one (*fresh) from b's nodes, refilled when b holds another plan. */
static node_entry *entry_at(const rc_mission_weights *mw, int i, const node_plan *pl, node_buf *b, bool *fresh)
{
    node_entry *e = atomic_load_explicit(&mw->kept[i], memory_order_acquire);
    *fresh = !e || !same_plan(&e->plan, pl);
    if (!*fresh) return e;
    if (!b->have || !same_plan(&b->plan, pl)) {
        b->n = fill_nodes(&mw->m, pl, b->table, b->v, b->w);
        b->plan = *pl;
        b->have = true;
    }
    if (!(e = malloc(sizeof *e + 2 * (size_t)b->n * sizeof *e->data))) return NULL;
    e->plan = *pl;
    e->n = b->n;
    e->v = e->data;
    e->g = e->data + b->n;
    const double f = i * mw->grid.df;
    for (int j = 0; j < b->n; j++) {
        e->v[j] = b->v[j];
        e->g[j] = b->w[j] * rc_road_psd_hz_inline(&mw->m.road, f, b->v[j]);
    }
    return e;
}

/* Keep e at frequency i unless another thread kept one first. */
static void keep(const rc_mission_weights *mw, int i, node_entry *e)
{
    node_entry *none = NULL;
    if (!atomic_compare_exchange_strong_explicit(&mw->kept[i], &none, e, memory_order_acq_rel,
                                                 memory_order_acquire))
        free(e);
}

rc_status rc_mission_weights_exact(const rc_mission_weights *mw, double p, double *wa, double complex *w)
{
    node_buf b = { .have = false };
    b.v = malloc(2 * RC_MAX_SPEED_NODES * sizeof *b.v);
    b.w = b.v + RC_MAX_SPEED_NODES;
    b.table = gsl_integration_glfixed_table_alloc(GL_ORDER);
    rc_status st = b.v && b.table ? RC_OK : RC_ERR_NOMEM;
    for (int i = 0; i < mw->grid.n && st == RC_OK; i++) {
        double f = i * mw->grid.df;
        if (f == 0) { wa[i] = 0; w[i] = 0; continue; }
        node_plan pl;
        bool fresh;
        plan_nodes(&mw->m, f, p + 0.5, &pl);
        node_entry *e = entry_at(mw, i, &pl, &b, &fresh);
        if (!e) { st = RC_ERR_NOMEM; break; }
        exact_sum(f, p, e, &wa[i], &w[i]);
        if (fresh) keep(mw, i, e);
    }
    gsl_integration_glfixed_table_free(b.table);
    free(b.v);
    return st;
}

static rc_status compute_moments(rc_mission_weights *mw, double p0)
{
    mw->p0 = p0;
    return rc_mission_weights_fill(mw, 0, mw->grid.n);
}

rc_status rc_mission_weights_alloc(const rc_mission *m, rc_grid grid, double wheelbase, rc_mission_weights **out)
{
    *out = NULL;
    rc_mission_weights *mw = calloc(1, sizeof *mw);
    if (!mw) return RC_ERR_NOMEM;
    mw->m = *m;
    mw->grid = grid;
    mw->p0 = wheelbase;
    mw->wa = calloc((size_t)grid.n, sizeof *mw->wa);
    mw->mom = calloc((size_t)grid.n * 2 * TAYLOR_TERMS, sizeof *mw->mom);
    mw->kept = calloc((size_t)grid.n, sizeof *mw->kept);
    if (!mw->wa || !mw->mom || !mw->kept) { rc_mission_weights_destroy(mw); return RC_ERR_NOMEM; }
    *out = mw;
    return RC_OK;
}

rc_status rc_mission_weights_create(const rc_mission *m, rc_grid grid, double wheelbase,
                                    rc_mission_weights **out)
{
    rc_status st = rc_mission_weights_alloc(m, grid, wheelbase, out);
    if (st == RC_OK) st = compute_moments(*out, wheelbase);
    if (st != RC_OK) { rc_mission_weights_destroy(*out); *out = NULL; }
    return st;
}

void rc_mission_weights_destroy(rc_mission_weights *mw)
{
    if (!mw) return;
    for (int i = 0; mw->kept && i < mw->grid.n; i++) free(atomic_load(&mw->kept[i]));
    free(mw->kept);
    free(mw->wa);
    free(mw->mom);
    free(mw);
}

/* The grid's last frequency (Hz). */
static double grid_fmax(const rc_mission_weights *mw) { return (mw->grid.n - 1) * mw->grid.df; }

double rc_mission_weights_reach(const rc_mission_weights *mw)
{
    return TAYLOR_RANGE * mw->m.speed.vmin / (2 * M_PI * grid_fmax(mw));
}

bool rc_mission_weights_covers(const rc_mission_weights *mw, double p)
{
    return !(2 * M_PI * grid_fmax(mw) * fabs(p - mw->p0) / mw->m.speed.vmin > TAYLOR_RANGE);
}

/* Part j of the series' sum (series_sums), alone. */
static inline double series_part(int n2, const double *md, const double c[TAYLOR_TERMS], int j)
{
    double acc = 0;
    for (int t = 0; t < TAYLOR_TERMS; t++) acc += md[(size_t)t * n2 + j] * c[t];
    return acc;
}

/* The series' sums w = sum_t mom[t] c[t] (c real: each part times c[t]) of
 * the n2 = 2 n parts of the moments md (real parts, then imaginary, stride n2
 * per term) into w (the same planes), each from 0 in term order as the
 * complex sum forms it; eight parts side by side in a vector. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__ELF__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
static void series_sums(int n2, const double *md, const double c[TAYLOR_TERMS], double *w)
{
    typedef double v8d __attribute__((vector_size(8 * sizeof(double))));
    int j0 = 0;
    for (; j0 + 8 <= n2; j0 += 8) {
        v8d acc = { 0 };
        for (int t = 0; t < TAYLOR_TERMS; t++) {
            v8d x;
            memcpy(&x, &md[(size_t)t * n2 + j0], sizeof x);
            acc += x * c[t];
        }
        memcpy(&w[j0], &acc, sizeof acc);
    }
    for (; j0 < n2; j0++) w[j0] = series_part(n2, md, c, j0);
}

/* The series' factors c[t] = dp^t / t! at p, as the sums have formed them. */
static void series_factors(const rc_mission_weights *mw, double p, double c[TAYLOR_TERMS])
{
    const double dp = p - mw->p0;
    c[0] = 1;
    for (int t = 0; t + 1 < TAYLOR_TERMS; t++) c[t + 1] = c[t] * (dp / (t + 1));
}

rc_status rc_mission_weights_eval(rc_mission_weights *mw, double p, double *wa, double complex *w)
{
    if (!rc_mission_weights_covers(mw, p)) {
        rc_status st = compute_moments(mw, p);
        if (st != RC_OK) return st;
    }
    double c[TAYLOR_TERMS];
    series_factors(mw, p, c);
    const int n = mw->grid.n;
    for (int i = 0; i < n; i++) {
        w[i] = complex_of(series_part(2 * n, mw->mom, c, i), series_part(2 * n, mw->mom, c, n + i));
        wa[i] = mw->wa[i];
    }
    return RC_OK;
}

void rc_mission_weights_eval_planes(const rc_mission_weights *mw, double p, double *wa, double *w)
{
    double c[TAYLOR_TERMS];
    series_factors(mw, p, c);
    series_sums(2 * mw->grid.n, mw->mom, c, w);
    memcpy(wa, mw->wa, (size_t)mw->grid.n * sizeof *wa);
}
