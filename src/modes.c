/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Modal analysis: eigenvalues of the first-order form
 *   d/dt [q_p; qd] = [0 S; -M^-1 K_p  -M^-1 C] [q_p; qd]
 * where q_p are the non-cyclic coordinates (cyclic ones enter only through
 * their rates), then naming from the distribution of kinetic energy. */
#include "ridecomfort/modes.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>

#define NS_MAX (2 * RC_NQ)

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

static void name_modes(rc_modes *out)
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
    int count[RC_MODE_OTHER + 1] = { 0 };
    for (int i = 0; i < out->n; i++) {
        rc_mode *md = &out->mode[i];
        int c = ++count[md->kind];
        if (c == 1) snprintf(md->name, sizeof md->name, "%s", base[md->kind]);
        else snprintf(md->name, sizeof md->name, "%s %d", base[md->kind], c);
    }
}

rc_status rc_modes_compute(const rc_model *m, const rc_trim *t, const rc_linear *lin,
                           rc_modes *out)
{
    memset(out, 0, sizeof *out);
    const int n = RC_NQ;
    int pos[RC_NQ], np = 0;
    for (int i = 0; i < n; i++)
        if (!rc_coord_is_cyclic(i)) pos[np++] = i;
    const int ns = np + n;

    /* M^-1 [K C] by Cholesky: also proves M symmetric positive definite */
    double L[RC_NQ * RC_NQ], B[RC_NQ * 2 * RC_NQ];
    memcpy(L, lin->M, sizeof L);
    for (int r = 0; r < n; r++)
        for (int c = 0; c < n; c++) {
            if (fabs(lin->M[r * n + c] - lin->M[c * n + r]) > 1e-12 * (fabs(lin->M[r * n + c]) + 1e-300))
                return RC_ERR_NOT_SPD;
            B[r * 2 * n + c] = lin->K[r * n + c];
            B[r * 2 * n + n + c] = lin->C[r * n + c];
        }
    if (LAPACKE_dpotrf(LAPACK_ROW_MAJOR, 'L', n, L, n) != 0) return RC_ERR_NOT_SPD;
    if (LAPACKE_dpotrs(LAPACK_ROW_MAJOR, 'L', n, 2 * n, L, n, B, 2 * n) != 0) return RC_ERR_SINGULAR;

    double A[NS_MAX * NS_MAX] = { 0 };
    for (int i = 0; i < np; i++) A[i * ns + np + pos[i]] = 1;
    for (int r = 0; r < n; r++) {
        for (int c = 0; c < np; c++) A[(np + r) * ns + c] = -B[r * 2 * n + pos[c]];
        for (int c = 0; c < n; c++) A[(np + r) * ns + np + c] = -B[r * 2 * n + n + c];
    }
    double wr[NS_MAX], wi[NS_MAX], vr[NS_MAX * NS_MAX], vl[1];
    if (LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'V', ns, A, ns, wr, wi, vl, 1, vr, ns) != 0)
        return RC_ERR_EIGEN;

    rc_body_kin bk[RC_NBODY];
    rc_model_bodies(m, t->state.q, bk);
    double scale = 0;
    for (int j = 0; j < ns; j++) scale = fmax(scale, hypot(wr[j], wi[j]));
    bool unstable = false;
    for (int j = 0; j < ns; j++) {
        if (wi[j] < 0) continue;
        double complex lam = wr[j] + I * wi[j];
        if (cabs(lam) < 1e-9) continue; /* free rigid-body motion */
        double complex v[RC_NQ];
        for (int k = 0; k < n; k++) {
            double re = vr[(np + k) * ns + j];
            double im = wi[j] > 0 ? vr[(np + k) * ns + j + 1] : 0;
            v[k] = re + I * im;
        }
        rc_mode *md = &out->mode[out->n++];
        md->eigen_re = wr[j];
        md->eigen_im = wi[j];
        md->overdamped = wi[j] <= 1e-12 * scale;
        md->frequency_hz = md->overdamped ? 0 : wi[j] / (2 * M_PI);
        md->damping_ratio = md->overdamped ? 1 : -wr[j] / cabs(lam);
        if (wr[j] > 1e-9 * scale) unstable = true;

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
        double best = fmax(fmax(vert, e.front), fmax(e.rear, lng));
        if (best == vert) md->kind = RC_MODE_BOUNCE; /* bounce or pitch: decided below */
        else if (best == e.front) md->kind = RC_MODE_FRONT_HOP;
        else if (best == e.rear) md->kind = RC_MODE_REAR_HOP;
        else if (e.surge >= fmax(e.spin_front, e.spin_rear)) md->kind = RC_MODE_SURGE;
        else md->kind = e.spin_front > e.spin_rear ? RC_MODE_FRONT_SPIN : RC_MODE_REAR_SPIN;

        /* shape: coordinate amplitudes q = v / lambda, largest non-cyclic one 1 at phase 0 */
        double complex q[RC_NQ], ref = 0;
        for (int k = 0; k < n; k++) {
            q[k] = v[k] / lam;
            if (!rc_coord_is_cyclic(k) && cabs(q[k]) > cabs(ref)) ref = q[k];
        }
        if (cabs(ref) == 0) ref = 1;
        for (int k = 0; k < n; k++) {
            double complex z = q[k] / ref;
            md->shape_re[k] = creal(z);
            md->shape_im[k] = cimag(z);
        }
    }
    qsort(out->mode, (size_t)out->n, sizeof out->mode[0], cmp_modes);
    name_modes(out);
    return unstable ? RC_ERR_UNSTABLE : RC_OK;
}
