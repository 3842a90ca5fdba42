/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "statespace.h"

#include <math.h>
#include <stdatomic.h>
#include <string.h>
#include <lapacke.h>

#define RC_EIGEN_LWORK_MAX 4096 /* doubles: OpenBLAS 0.3.21 dgeev asks 130 n for n <= 14 */

/* M's checks (symmetric, no NaN in its lower triangle) and its
 * column-major copy into L, as LAPACKE does for a row-major 'L' problem. */
static rc_status mass_copy(const rc_linear *lin, double *L)
{
    const int n = RC_NQ;
    for (int r = 0; r < n; r++)
        for (int c = 0; c < n; c++) {
            double a = lin->M[r * n + c], b = lin->M[c * n + r];
            if (fabs(a - b) > 1e-12 * (fabs(a) + fabs(b)) + 1e-300) return RC_ERR_NOT_SPD;
            if (c <= r && isnan(a)) return RC_ERR_NOT_SPD;
            L[c * n + r] = a;
        }
    return RC_OK;
}

/* LAPACK's dpotrf called directly on L; it also proves M positive definite. */
static rc_status mass_factor(double *L)
{
    char uplo = 'L';
    lapack_int nn = RC_NQ, ld = RC_NQ, info = 0;
    LAPACK_dpotrf(&uplo, &nn, L, &ld, &info);
    return info == 0 ? RC_OK : RC_ERR_NOT_SPD;
}

rc_status rc_mass_factor_make(const rc_linear *lin, rc_mass_factor *f)
{
    memcpy(f->M, lin->M, sizeof f->M);
    rc_status st = mass_copy(lin, f->L);
    return st == RC_OK ? mass_factor(f->L) : st;
}

/* M^-1 [K C K_road C_road] into X (column-major, n × nb) by LAPACK's dpotrf
 * and dpotrs called directly on column-major copies: what LAPACKE does for a
 * row-major 'L' problem (its NaN checks included), without its heap buffers
 * and transposes; dpotrf's factor taken from f when f factors this M, bit for
 * bit (dpotrf would make the same). */
static rc_status solve_mass(const rc_linear *lin, const rc_mass_factor *f, double *X)
{
    const int n = RC_NQ, nb = 2 * n + 4;
    double L[RC_NQ * RC_NQ];
    const bool kept = f && !memcmp(f->M, lin->M, sizeof f->M);
    rc_status st = kept ? RC_OK : mass_copy(lin, L);
    if (st != RC_OK) return st;
    if (kept) memcpy(L, f->L, sizeof L);
    for (int r = 0; r < n; r++) {
        for (int c = 0; c < n; c++) {
            X[c * n + r] = lin->K[r * n + c];
            X[(n + c) * n + r] = lin->C[r * n + c];
        }
        for (int w = 0; w < 2; w++) {
            X[(2 * n + w) * n + r] = lin->K_road[r * 2 + w];
            X[(2 * n + 2 + w) * n + r] = lin->C_road[r * 2 + w];
        }
    }
    for (int k = 0; k < n * nb; k++)
        if (isnan(X[k])) return RC_ERR_NOT_SPD;
    if (!kept && (st = mass_factor(L)) != RC_OK) return st;
    char uplo = 'L';
    lapack_int nn = n, ld = n, nrhs = nb, info = 0;
    LAPACK_dpotrs(&uplo, &nn, &nrhs, L, &ld, X, &ld, &info);
    return info == 0 ? RC_OK : RC_ERR_NOT_SPD;
}

rc_status rc_statespace_build(const rc_linear *lin, rc_statespace *ss)
{
    return rc_statespace_build_with(lin, NULL, ss);
}

rc_status rc_statespace_build_with(const rc_linear *lin, const rc_mass_factor *f, rc_statespace *ss)
{
    memset(ss, 0, sizeof *ss);
    const int n = RC_NQ;
    for (int i = 0; i < n; i++)
        if (!rc_coord_is_cyclic(i)) ss->pos[ss->np++] = i;
    const int np = ss->np, ns = np + n;
    ss->ns = ns;
    double X[RC_NQ * (2 * RC_NQ + 4)]; /* column-major: X[c * n + r] */
    rc_status st = solve_mass(lin, f, X);
    if (st != RC_OK) return st;
    for (int i = 0; i < np; i++) ss->A[i * ns + np + ss->pos[i]] = 1;
    for (int r = 0; r < n; r++) {
        for (int c = 0; c < np; c++) ss->A[(np + r) * ns + c] = -X[ss->pos[c] * n + r];
        for (int c = 0; c < n; c++) ss->A[(np + r) * ns + np + c] = -X[(n + c) * n + r];
        for (int w = 0; w < 2; w++) {
            ss->B0[(np + r) * 2 + w] = X[(2 * n + w) * n + r];
            ss->B1[(np + r) * 2 + w] = X[(2 * n + 2 + w) * n + r];
        }
    }
    return RC_OK;
}

/* dgeev's optimal workspace for order n, as LAPACKE_dgeev would query it
 * each call: asked once per order (a race only repeats the same answer). */
static lapack_int eigen_lwork(int n)
{
    static _Atomic lapack_int cache[RC_NS_MAX + 1];
    lapack_int lw = atomic_load_explicit(&cache[n], memory_order_relaxed);
    if (lw > 0) return lw;
    char jl = 'N', jr = 'V';
    lapack_int nn = n, ld = n, query = -1, info = 0;
    double a[1], wr[1], wi[1], v[1], work = 0;
    LAPACK_dgeev(&jl, &jr, &nn, a, &ld, wr, wi, v, &ld, v, &ld, &work, &query, &info);
    lw = info == 0 && work >= 1 && work <= RC_EIGEN_LWORK_MAX ? (lapack_int)work : 0;
    if (lw > 0) atomic_store_explicit(&cache[n], lw, memory_order_relaxed);
    return lw;
}

/* LAPACK's dgeev called directly on a column-major copy: the same arguments
 * LAPACKE_dgeev passes for a row-major matrix (leading dimensions n, the
 * queried workspace), so the same bits, without its workspace query, heap
 * buffers and transposes on every call. */
rc_status rc_statespace_eigen(const rc_statespace *ss, double complex *lam, double complex *V)
{
    const int ns = ss->ns;
    double A[RC_NS_MAX * RC_NS_MAX], wr[RC_NS_MAX], wi[RC_NS_MAX], vr[RC_NS_MAX * RC_NS_MAX], vl[1];
    double work[RC_EIGEN_LWORK_MAX];
    for (int r = 0; r < ns; r++)
        for (int c = 0; c < ns; c++) {
            double a = ss->A[r * ns + c];
            if (isnan(a)) return RC_ERR_EIGEN; /* LAPACKE_dgeev's check */
            A[c * ns + r] = a;
        }
    lapack_int lw = eigen_lwork(ns);
    if (lw <= 0) return RC_ERR_EIGEN;
    char jl = 'N', jr = 'V';
    lapack_int nn = ns, ld = ns, info = 0;
    LAPACK_dgeev(&jl, &jr, &nn, A, &ld, wr, wi, vl, &ld, vr, &ld, work, &lw, &info);
    if (info != 0) return RC_ERR_EIGEN;
    /* vr is column-major: vr[j * ns + k] is component k of vector j */
    for (int j = 0; j < ns; j++) {
        lam[j] = wr[j] + I * wi[j];
        for (int k = 0; k < ns; k++) {
            if (wi[j] == 0) V[k * ns + j] = vr[j * ns + k];
            else if (wi[j] > 0) V[k * ns + j] = vr[j * ns + k] + I * vr[(j + 1) * ns + k];
            else V[k * ns + j] = vr[(j - 1) * ns + k] - I * vr[j * ns + k];
        }
    }
    return RC_OK;
}
