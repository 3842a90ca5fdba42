/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Modal analysis: eigenvalues of the first-order form (statespace.h), then
 * naming from the distribution of kinetic energy. */
#include "ridecomfort/modes.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "eigen.h"
#include "modes_private.h"
#include "statespace.h"

typedef struct {
    double heave, pitch, front, rear, surge, spin_front, spin_rear;
} energy_parts;

static double cabs2(double complex z) { return creal(z) * creal(z) + cimag(z) * cimag(z); }

static void mode_energy(const rc_body_kin *bk, const double complex *v, energy_parts *e)
{
    memset(e, 0, sizeof *e);
    for (int b = 0; b < RC_NBODY; b++) {
        double complex vx = 0, vz = 0, w = 0;
        for (int n = 0; n < RC_NQ; n++) {
            vx += bk[b].J_com[0][n] * v[n];
            vz += bk[b].J_com[1][n] * v[n];
            w += bk[b].J_angle[n] * v[n];
        }
        double tx = 0.5 * bk[b].mass * cabs2(vx), tz = 0.5 * bk[b].mass * cabs2(vz);
        double tr = 0.5 * bk[b].inertia * cabs2(w);
        e->surge += tx;
        switch (b) {
        case RC_BODY_FRAME: e->heave += tz; e->pitch += tr; break;
        case RC_BODY_SWINGARM: e->rear += tz + tr; break;
        case RC_BODY_FORK: e->front += tz; break;
        case RC_BODY_REAR_WHEEL: e->rear += tz; e->spin_rear += tr; break;
        case RC_BODY_FRONT_WHEEL: e->front += tz; e->spin_front += tr; break;
        default: break;
        }
    }
}

static int cmp_modes(const void *pa, const void *pb)
{
    const rc_mode *a = pa, *b = pb;
    if (a->overdamped != b->overdamped) return a->overdamped ? 1 : -1;
    double ka = a->overdamped ? -a->eigen_re : a->frequency_hz;
    double kb = b->overdamped ? -b->eigen_re : b->frequency_hz;
    return (ka > kb) - (ka < kb);
}

/* snprintf(dst, n, "%s", src) without the formatting machinery. */
static void copy_name(char *dst, size_t n, const char *src)
{
    size_t len = strlen(src);
    if (len >= n) len = n - 1;
    memcpy(dst, src, len);
    dst[len] = 0;
}

/* The kinds of the sprung modes, and with names set every mode's name. */
static void name_modes(rc_modes *out, bool names)
{
    static const char *const base[] = { "bounce", "pitch", "front hop", "rear hop", "surge",
                                        "front wheel spin", "rear wheel spin", "other" };
    /* sprung modes: the most heave-dominated is bounce, the next pitch */
    int sprung[RC_MAX_MODES], ns = 0;
    for (int i = 0; i < out->n; i++)
        if (out->mode[i].kind == RC_MODE_BOUNCE) sprung[ns++] = i;
    for (int a = 0; a < ns; a++)
        for (int b = a + 1; b < ns; b++) {
            const rc_mode_energy *ea = &out->mode[sprung[a]].energy, *eb = &out->mode[sprung[b]].energy;
            double fa = ea->heave / (ea->heave + ea->pitch), fb = eb->heave / (eb->heave + eb->pitch);
            if (fb > fa) { int t = sprung[a]; sprung[a] = sprung[b]; sprung[b] = t; }
        }
    if (ns == 1) {
        rc_mode *md = &out->mode[sprung[0]];
        md->kind = md->energy.heave >= md->energy.pitch ? RC_MODE_BOUNCE : RC_MODE_PITCH;
    } else {
        for (int a = 1; a < ns; a++) out->mode[sprung[a]].kind = RC_MODE_PITCH;
    }
    if (!names) return;
    int count[RC_MODE_OTHER + 1] = { 0 };
    for (int i = 0; i < out->n; i++) {
        rc_mode *md = &out->mode[i];
        int c = ++count[md->kind];
        if (c == 1) copy_name(md->name, sizeof md->name, base[md->kind]); /* as "%s" */
        else snprintf(md->name, sizeof md->name, "%s %d", base[md->kind], c);
    }
}

/* The shape of mode md from its rates v: coordinate amplitudes q = v /
 * lambda, the largest non-cyclic one 1 at phase 0. */
static void mode_shape(const double complex *v, double complex lam, rc_mode *md)
{
    double complex q[RC_NQ], ref = 0;
    double aref = 0; /* cabs(ref) */
    for (int k = 0; k < RC_NQ; k++) {
        q[k] = v[k] / lam;
        if (!rc_coord_is_cyclic(k)) {
            double a = cabs(q[k]);
            if (a > aref) { ref = q[k]; aref = a; }
        }
    }
    if (aref == 0) ref = 1;
    for (int k = 0; k < RC_NQ; k++) {
        double complex z = q[k] / ref;
        md->shape_re[k] = creal(z);
        md->shape_im[k] = cimag(z);
    }
}

/* The modal table from the eigen-decomposition lam_all, V of ss.A; the
 * shapes and names only with full. */
static rc_status modes_from_eigen(const rc_model *m, const rc_trim *t, const rc_statespace *ss,
                                  const double complex *lam_all, const double complex *V, bool full, rc_modes *out)
{
    const int n = RC_NQ, np = ss->np, ns = ss->ns;
    rc_body_kin bk[RC_NBODY];
    rc_model_bodies(m, t->state.q, bk);
    double scale = 0;
    double mag[RC_NS_MAX]; /* |lam|, each once */
    for (int j = 0; j < ns; j++) {
        mag[j] = cabs(lam_all[j]);
        scale = rc_fmax(scale, mag[j]);
    }
    bool unstable = false;
    for (int j = 0; j < ns; j++) {
        double complex lam = lam_all[j];
        double wr_j = creal(lam), wi_j = cimag(lam);
        if (wi_j < 0) continue;
        if (mag[j] < 1e-9) continue; /* free rigid-body motion */
        double complex v[RC_NQ];
        for (int k = 0; k < n; k++) v[k] = V[(np + k) * ns + j];
        rc_mode *md = &out->mode[out->n++];
        md->eigen_re = wr_j;
        md->eigen_im = wi_j;
        md->overdamped = wi_j <= 1e-12 * scale;
        md->frequency_hz = md->overdamped ? 0 : wi_j / (2 * M_PI);
        md->damping_ratio = md->overdamped ? 1 : -wr_j / mag[j];
        if (wr_j > 1e-9 * scale) unstable = true;

        energy_parts e;
        mode_energy(bk, v, &e);
        double vert = e.heave + e.pitch;
        double lng = e.surge + e.spin_front + e.spin_rear;
        double tot = vert + e.front + e.rear + lng;
        md->energy.heave = e.heave / tot;
        md->energy.pitch = e.pitch / tot;
        md->energy.front_unsprung = e.front / tot;
        md->energy.rear_unsprung = e.rear / tot;
        md->energy.longitudinal = lng / tot;
        double best = rc_fmax(rc_fmax(vert, e.front), rc_fmax(e.rear, lng));
        if (best == vert) md->kind = RC_MODE_BOUNCE; /* bounce or pitch: decided below */
        else if (best == e.front) md->kind = RC_MODE_FRONT_HOP;
        else if (best == e.rear) md->kind = RC_MODE_REAR_HOP;
        else if (e.surge >= rc_fmax(e.spin_front, e.spin_rear)) md->kind = RC_MODE_SURGE;
        else md->kind = e.spin_front > e.spin_rear ? RC_MODE_FRONT_SPIN : RC_MODE_REAR_SPIN;
        if (full) mode_shape(v, lam, md);
    }
    qsort(out->mode, (size_t)out->n, sizeof out->mode[0], cmp_modes);
    name_modes(out, full);
    return unstable ? RC_ERR_UNSTABLE : RC_OK;
}

/* fast: the compact QR of eigen.c first, LAPACK's dgeev when its checks fail */
static rc_status modes_compute(const rc_model *m, const rc_trim *t, const rc_linear *lin, const rc_mass_factor *mf,
                               bool fast, bool full, rc_modes *out)
{
    memset(out, 0, sizeof *out);
    rc_statespace ss;
    rc_status st = rc_statespace_build_with(lin, mf, &ss);
    if (st != RC_OK) return st;
    double complex lam[RC_NS_MAX], V[RC_NS_MAX * RC_NS_MAX];
    if (!(fast && rc_eigen_small(ss.ns, ss.A, lam, V)) && (st = rc_statespace_eigen(&ss, lam, V)) != RC_OK)
        return st;
    return modes_from_eigen(m, t, &ss, lam, V, full, out);
}

rc_status rc_modes_compute(const rc_model *m, const rc_trim *t, const rc_linear *lin,
                           rc_modes *out)
{
    return modes_compute(m, t, lin, NULL, false, true, out);
}

rc_status rc_modes_compute_fast(const rc_model *m, const rc_trim *t, const rc_linear *lin,
                                rc_modes *out)
{
    return modes_compute(m, t, lin, NULL, true, true, out);
}

rc_status rc_modes_table_fast(const rc_model *m, const rc_trim *t, const rc_linear *lin, const rc_mass_factor *mf,
                              rc_modes *out)
{
    return modes_compute(m, t, lin, mf, true, false, out);
}
