/* SPDX-License-Identifier: GPL-3.0-or-later */
/* FRFs in modal form. With x' = A x + B0 f + B1 f' and A = V diag(lam) V^-1,
 * the modal coordinates are eta_k = (X0_k + s X1_k) F / (s - lam_k),
 * X = V^-1 [B0 B1]; accelerations are s D V_rate eta, tyre loads
 * (Lq V_pos + Lqd V_rate) eta + (Lf + s Lfd) F. */
#include <complex.h>
#include "ridecomfort/frf.h"

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>

#include "eigen.h"
#include "frf_batch.h"
#include "frf_paths.h"
#include "statespace.h"

struct rc_frf {
    int ns, n_acc;
    double complex lam[RC_NS_MAX];
    double complex X0[RC_NS_MAX * 2], X1[RC_NS_MAX * 2]; /* ns×2 */
    double complex R[RC_FRF_MAX_OUT * RC_NS_MAX];         /* outputs × ns residues */
    double Lf[4], Lfd[4];
};

/* The modal data of *f from the state space and its eigen-decomposition. */
/* X = V^-1 [B0 B1] by Gaussian elimination with partial pivoting on V
 * augmented with the four right-hand sides (row-major, n + 4 columns), in C
 * for the engine's small systems: zgesv's overhead is most of its cost here.
 * false for a pivot below 1e-13 of the largest entry of V (nearly dependent
 * eigenvectors: the caller uses dgeev and zgesv instead). */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__ELF__)
__attribute__((target_clones("avx2", "default")))
#endif
static bool modal_solve_small(int ns, const double complex *V, const rc_statespace *ss, double complex *X)
{
    enum { W = RC_NS_MAX + 4 };
    double complex a[RC_NS_MAX][W];
    double big = 0;
    for (int r = 0; r < ns; r++) {
        for (int c = 0; c < ns; c++) {
            a[r][c] = V[r * ns + c];
            big = rc_fmax(big, fabs(creal(a[r][c])) + fabs(cimag(a[r][c])));
        }
        for (int w = 0; w < 2; w++) {
            a[r][ns + w] = ss->B0[r * 2 + w];
            a[r][ns + 2 + w] = ss->B1[r * 2 + w];
        }
    }
    if (!(big > 0) || !isfinite(big)) return false;
    const int nc = ns + 4;
    for (int k = 0; k < ns; k++) {
        int p = k;
        double pm = 0;
        for (int r = k; r < ns; r++) {
            double m = fabs(creal(a[r][k])) + fabs(cimag(a[r][k]));
            if (m > pm) { pm = m; p = r; }
        }
        if (!(pm > 1e-13 * big)) return false;
        if (p != k)
            for (int c = k; c < nc; c++) { double complex t = a[k][c]; a[k][c] = a[p][c]; a[p][c] = t; }
        double complex inv = 1 / a[k][k];
        const double *ak = (const double *)a[k];
        for (int r = k + 1; r < ns; r++) {
            double complex l = a[r][k] * inv;
            double lr = creal(l), li = cimag(l), *ar = (double *)a[r];
            /* a[r][c] -= l * a[k][c], the product as -fcx-limited-range forms it */
            for (int c = k + 1; c < nc; c++) {
                double pr = lr * ak[2 * c] - li * ak[2 * c + 1], pi = lr * ak[2 * c + 1] + li * ak[2 * c];
                ar[2 * c] -= pr;
                ar[2 * c + 1] -= pi;
            }
        }
    }
    /* back-substitution of the four right-hand sides side by side, each in
     * the order of its own loop (the products as -fcx-limited-range forms them) */
    for (int r = ns - 1; r >= 0; r--) {
        double accr[4], acci[4];
        for (int j = 0; j < 4; j++) {
            accr[j] = creal(a[r][ns + j]);
            acci[j] = cimag(a[r][ns + j]);
        }
        for (int c = r + 1; c < ns; c++) {
            const double are = creal(a[r][c]), aim = cimag(a[r][c]), *x = (const double *)&X[c * 4];
            for (int j = 0; j < 4; j++) {
                accr[j] -= are * x[2 * j] - aim * x[2 * j + 1];
                acci[j] -= are * x[2 * j + 1] + aim * x[2 * j];
            }
        }
        for (int j = 0; j < 4; j++) X[r * 4 + j] = (accr[j] + I * acci[j]) / a[r][r];
    }
    for (int k = 0; k < ns * 4; k++)
        if (!isfinite(creal(X[k])) || !isfinite(cimag(X[k]))) return false;
    return true;
}

/* X = V^-1 [B0 B1] (ns × 4 row-major) by LAPACK's zgesv on column-major
 * copies, as LAPACKE_zgesv does for row-major data (NaN check included),
 * without its heap buffers and transposes. */
static bool modal_solve_lapack(int ns, const double complex *V, const rc_statespace *ss, double complex *Xr)
{
    double complex LU[RC_NS_MAX * RC_NS_MAX], X[RC_NS_MAX * 4];
    lapack_int ipiv[RC_NS_MAX];
    for (int r = 0; r < ns; r++)
        for (int c = 0; c < ns; c++) {
            if (isnan(creal(V[r * ns + c])) || isnan(cimag(V[r * ns + c]))) return false;
            LU[c * ns + r] = V[r * ns + c];
        }
    for (int r = 0; r < ns; r++)
        for (int w = 0; w < 2; w++) {
            X[w * ns + r] = ss->B0[r * 2 + w];
            X[(2 + w) * ns + r] = ss->B1[r * 2 + w];
            if (isnan(ss->B0[r * 2 + w]) || isnan(ss->B1[r * 2 + w])) return false;
        }
    lapack_int nn = ns, nrhs = 4, info = 0;
    LAPACK_zgesv(&nn, &nrhs, (lapack_complex_double *)LU, &nn, ipiv, (lapack_complex_double *)X, &nn, &info);
    if (info != 0) return false;
    for (int r = 0; r < ns; r++)
        for (int j = 0; j < 4; j++) Xr[r * 4 + j] = X[j * ns + r];
    return true;
}

static rc_status frf_from_modes(const rc_linear *lin, const rc_statespace *ss, const double complex *V, bool fast,
                                rc_frf *f)
{
    const int ns = ss->ns, np = ss->np, n = RC_NQ;
    f->ns = ns;
    f->n_acc = lin->n_out;
    double scale = 0;
    for (int k = 0; k < ns; k++) scale = rc_fmax(scale, cabs(f->lam[k]));
    for (int k = 0; k < ns; k++)
        if (creal(f->lam[k]) > 1e-9 * scale) return RC_ERR_UNSTABLE;

    double complex X[RC_NS_MAX * 4];
    if (!(fast ? modal_solve_small(ns, V, ss, X) : modal_solve_lapack(ns, V, ss, X))) return RC_ERR_SINGULAR;
    for (int k = 0; k < ns; k++)
        for (int w = 0; w < 2; w++) {
            f->X0[k * 2 + w] = X[k * 4 + w];
            f->X1[k * 2 + w] = X[k * 4 + 2 + w];
        }
    for (int o = 0; o < lin->n_out; o++)
        for (int k = 0; k < ns; k++) {
            double complex acc = 0;
            for (int c = 0; c < n; c++) acc += lin->D[o * n + c] * V[(np + c) * ns + k];
            f->R[o * ns + k] = acc;
        }
    for (int w = 0; w < 2; w++)
        for (int k = 0; k < ns; k++) {
            double complex acc = 0;
            for (int i = 0; i < np; i++) acc += lin->Lq[w * n + ss->pos[i]] * V[i * ns + k];
            for (int c = 0; c < n; c++) acc += lin->Lqd[w * n + c] * V[(np + c) * ns + k];
            f->R[(lin->n_out + w) * ns + k] = acc;
        }
    memcpy(f->Lf, lin->Lf, sizeof f->Lf);
    memcpy(f->Lfd, lin->Lfd, sizeof f->Lfd);
    return RC_OK;
}

/* The rest of frf_create once the compact QR has answered (ok). */
static rc_status frf_finish(const rc_linear *lin, const rc_statespace *ss, bool ok, double complex *V, rc_frf *f)
{
    rc_status st = ok ? frf_from_modes(lin, ss, V, true, f) : RC_ERR_EIGEN;
    if (st == RC_ERR_EIGEN || st == RC_ERR_SINGULAR) {
        st = rc_statespace_eigen(ss, f->lam, V);
        if (st == RC_OK) st = frf_from_modes(lin, ss, V, false, f);
    }
    return st;
}

/* fast: the compact QR of eigen.c first, dgeev when it declines (or its
 * eigenvectors are too close to dependent for the modal solve). */
static rc_status frf_create(const rc_linear *lin, bool fast, rc_frf **out)
{
    *out = NULL;
    rc_statespace ss;
    rc_status st = rc_statespace_build(lin, &ss);
    if (st != RC_OK) return st;
    rc_frf *f = malloc(sizeof *f); /* every field read is written: lam, X0, X1, R for the ns modes */
    if (!f) return RC_ERR_NOMEM;
    double complex V[RC_NS_MAX * RC_NS_MAX];
    st = frf_finish(lin, &ss, fast && rc_eigen_small(ss.ns, ss.A, f->lam, V), V, f);
    if (st != RC_OK) { free(f); return st; }
    *out = f;
    return RC_OK;
}

_Static_assert(RC_FRF_BATCH_MAX == RC_EIGEN_BATCH_MAX, "one eigen batch per FRF batch");

void rc_frf_create_fast_n(int cnt, const rc_linear *const *lin, const rc_mass_factor *const *mf, rc_frf **out,
                          rc_status *st)
{
    rc_statespace ss[RC_EIGEN_BATCH_MAX];
    double complex V[RC_EIGEN_BATCH_MAX][RC_NS_MAX * RC_NS_MAX], *lam[RC_EIGEN_BATCH_MAX] = { 0 },
                                                                 *vp[RC_EIGEN_BATCH_MAX] = { 0 };
    const double *A[RC_EIGEN_BATCH_MAX] = { 0 };
    int n[RC_EIGEN_BATCH_MAX] = { 0 }, idx[RC_EIGEN_BATCH_MAX], m = 0;
    bool ok[RC_EIGEN_BATCH_MAX];
    for (int i = 0; i < cnt; i++) {
        if (i >= RC_EIGEN_BATCH_MAX) { st[i] = frf_create(lin[i], true, &out[i]); continue; }
        out[i] = NULL;
        st[i] = rc_statespace_build_with(lin[i], mf ? mf[i] : NULL, &ss[i]);
        if (st[i] == RC_OK && !(out[i] = malloc(sizeof *out[i]))) st[i] = RC_ERR_NOMEM;
        if (st[i] != RC_OK) continue;
        n[m] = ss[i].ns;
        A[m] = ss[i].A;
        lam[m] = out[i]->lam;
        vp[m] = V[m];
        idx[m++] = i;
    }
    rc_eigen_small_n(m, n, A, lam, vp, ok);
    for (int j = 0; j < m; j++) {
        const int i = idx[j];
        if ((st[i] = frf_finish(lin[i], &ss[i], ok[j], V[j], out[i])) != RC_OK) {
            free(out[i]);
            out[i] = NULL;
        }
    }
}

rc_status rc_frf_create(const rc_linear *lin, rc_frf **out) { return frf_create(lin, false, out); }

rc_status rc_frf_create_fast(const rc_linear *lin, rc_frf **out) { return frf_create(lin, true, out); }

void rc_frf_destroy(rc_frf *f) { free(f); }

int rc_frf_n_outputs(const rc_frf *f) { return f->n_acc + 2; }

void rc_frf_eval_outputs(const rc_frf *f, double freq_hz, int n_sel, const int *sel, double complex *H)
{
    const int ns = f->ns;
    if (freq_hz == 0) {
        memset(H, 0, (size_t)(n_sel * 2) * sizeof *H);
        return;
    }
    double complex s = I * 2 * M_PI * freq_hz;
    double complex eta[RC_NS_MAX * 2];
    double om = cimag(s);
    for (int k = 0; k < ns; k++) {
        /* 1 / (s - lam) without the overflow-safe (slow) library division:
         * |s - lam| >= |Re lam| > 0 for a stable mode */
        double a = -creal(f->lam[k]), b = om - cimag(f->lam[k]), d = a * a + b * b;
        double complex g = (a - I * b) / d;
        eta[k * 2] = (f->X0[k * 2] + s * f->X1[k * 2]) * g;
        eta[k * 2 + 1] = (f->X0[k * 2 + 1] + s * f->X1[k * 2 + 1]) * g;
    }
    for (int j = 0; j < n_sel; j++) {
        int o = sel[j];
        double complex h0 = 0, h1 = 0;
        const double complex *R = &f->R[o * ns];
        for (int k = 0; k < ns; k++) {
            h0 += R[k] * eta[k * 2];
            h1 += R[k] * eta[k * 2 + 1];
        }
        if (o < f->n_acc) {
            H[j * 2] = s * h0;
            H[j * 2 + 1] = s * h1;
        } else {
            int w = o - f->n_acc;
            H[j * 2] = h0 + f->Lf[w * 2] + s * f->Lfd[w * 2];
            H[j * 2 + 1] = h1 + f->Lf[w * 2 + 1] + s * f->Lfd[w * 2 + 1];
        }
    }
}

/* ---- the whole grid at once, vectorised across frequencies ---- */

#define GRID_CHUNK 32
#define GRID_MAX_SEL 8
#if defined(__GNUC__)
#define GRID_INLINE static inline __attribute__((always_inline))
#else
#define GRID_INLINE static inline
#endif

/* Residue products of the selected outputs, split into real and imaginary
 * parts, [j][input][mode]: for a mode k alone A = R X0, B = R X1; for a
 * conjugate pair (k, k+1), lam[k+1] = conj(lam[k]) as dgeev returns them, the
 * two terms over one denominator,
 *   P1/(s - l1) + P2/(s - l2) = (c2 s^2 + c1 s + c0) / ((s - l1)(s - l2)),
 * c2 = B1 + B2, c1 = A1 + A2 - B1 l2 - B2 l1, c0 = -(A1 l2 + A2 l1), in
 * (ar, ai) = c0, (br, bi) = c1, (cr, ci) = c2 at index k: the same sum with
 * one division and one accumulation per pair. */
typedef struct {
    double ar[GRID_MAX_SEL][2][RC_NS_MAX], ai[GRID_MAX_SEL][2][RC_NS_MAX];
    double br[GRID_MAX_SEL][2][RC_NS_MAX], bi[GRID_MAX_SEL][2][RC_NS_MAX];
    double cr[GRID_MAX_SEL][2][RC_NS_MAX], ci[GRID_MAX_SEL][2][RC_NS_MAX];
    /* a single mode's A and B, apart from the pairs' (grid4 loads either) */
    double sar[GRID_MAX_SEL][2][RC_NS_MAX], sai[GRID_MAX_SEL][2][RC_NS_MAX];
    double sbr[GRID_MAX_SEL][2][RC_NS_MAX], sbi[GRID_MAX_SEL][2][RC_NS_MAX];
    bool pair[RC_NS_MAX];                /* k starts a conjugate pair */
} grid_terms;

static void grid_pairs(const rc_frf *f, grid_terms *t)
{
    for (int k = 0; k < f->ns; k++) t->pair[k] = false;
    for (int k = 0; k + 1 < f->ns; k++)
        if (cimag(f->lam[k]) > 0 && f->lam[k + 1] == conj(f->lam[k])) t->pair[k++] = true;
}

static void grid_prepare(const rc_frf *f, int n_sel, const int *sel, grid_terms *t)
{
    grid_pairs(f, t);
    for (int j = 0; j < n_sel; j++)
        for (int w = 0; w < 2; w++)
            for (int k = 0; k < f->ns; k++) {
                const double complex *R = &f->R[sel[j] * f->ns];
                double complex a = R[k] * f->X0[k * 2 + w], b = R[k] * f->X1[k * 2 + w];
                if (!t->pair[k]) {
                    t->sar[j][w][k] = creal(a); t->sai[j][w][k] = cimag(a);
                    t->sbr[j][w][k] = creal(b); t->sbi[j][w][k] = cimag(b);
                    continue;
                }
                double complex a2 = R[k + 1] * f->X0[(k + 1) * 2 + w], b2 = R[k + 1] * f->X1[(k + 1) * 2 + w];
                double complex l1 = f->lam[k], l2 = f->lam[k + 1];
                double complex c = b + b2, c1 = a + a2 - b * l2 - b2 * l1, c0 = -(a * l2 + a2 * l1);
                t->ar[j][w][k] = creal(c0); t->ai[j][w][k] = cimag(c0);
                t->br[j][w][k] = creal(c1); t->bi[j][w][k] = cimag(c1);
                t->cr[j][w][k] = creal(c); t->ci[j][w][k] = cimag(c);
                k++;
            }
}

/* The terms of mode k alone: (A + i om B) / (i om - lam). */
GRID_INLINE void grid_single(const rc_frf *f, const grid_terms *t, int n_sel, int m, const double *om, int k,
                               double hr[][2][GRID_CHUNK], double hi[][2][GRID_CHUNK])
{
    double gr[GRID_CHUNK], gi[GRID_CHUNK];
    double a = -creal(f->lam[k]), li = cimag(f->lam[k]);
    for (int i = 0; i < m; i++) {
        double b = om[i] - li, r = 1 / (a * a + b * b);
        gr[i] = a * r;
        gi[i] = -b * r;
    }
    for (int j = 0; j < n_sel; j++)
        for (int w = 0; w < 2; w++) {
            double Ar = t->sar[j][w][k], Ai = t->sai[j][w][k], Br = t->sbr[j][w][k], Bi = t->sbi[j][w][k];
            double *xr = hr[j][w], *xi = hi[j][w];
            for (int i = 0; i < m; i++) {
                double pr = fma(-om[i], Bi, Ar), pi = fma(om[i], Br, Ai);
                xr[i] = fma(-pi, gi[i], fma(pr, gr[i], xr[i]));
                xi[i] = fma(pi, gr[i], fma(pr, gi[i], xi[i]));
            }
        }
}

/* The pair (k, k+1): (c2 (i om)^2 + c1 i om + c0) / D, D = (i om - l)(i om -
 * conj l) = (a^2 + (li - om)(li + om)) + 2 i a om with a = -Re l, li = Im l
 * (the real part factored so that it keeps its digits near resonance). */
GRID_INLINE void grid_pair(const rc_frf *f, const grid_terms *t, int n_sel, int m, const double *om, int k,
                             double hr[][2][GRID_CHUNK], double hi[][2][GRID_CHUNK])
{
    double gr[GRID_CHUNK], gi[GRID_CHUNK], om2[GRID_CHUNK];
    double a = -creal(f->lam[k]), li = cimag(f->lam[k]);
    for (int i = 0; i < m; i++) {
        double dr = a * a + (li - om[i]) * (li + om[i]), di = 2 * a * om[i], r = 1 / (dr * dr + di * di);
        gr[i] = dr * r;
        gi[i] = -di * r;
        om2[i] = om[i] * om[i];
    }
    for (int j = 0; j < n_sel; j++)
        for (int w = 0; w < 2; w++) {
            double C0r = t->ar[j][w][k], C0i = t->ai[j][w][k], C1r = t->br[j][w][k], C1i = t->bi[j][w][k];
            double C2r = t->cr[j][w][k], C2i = t->ci[j][w][k];
            double *xr = hr[j][w], *xi = hi[j][w];
            for (int i = 0; i < m; i++) {
                double nr = fma(-om[i], C1i, fma(-om2[i], C2r, C0r)), ni = fma(om[i], C1r, fma(-om2[i], C2i, C0i));
                xr[i] = fma(-ni, gi[i], fma(nr, gr[i], xr[i]));
                xi[i] = fma(ni, gr[i], fma(nr, gi[i], xi[i]));
            }
        }
}

/* One chunk of m frequencies om[] (rad/s): sums over the modes into hr, hi
 * [j][input][m]. Plain loops over the frequencies with fma(), the same
 * operations in the same order for every lane, so the compiler's vector code
 * (AVX-512 or AVX2 with FMA below) gives the same bits as the scalar one
 * (libm's fma() calls in the default variant). */
GRID_INLINE void grid_chunk(const rc_frf *f, const grid_terms *t, int n_sel, int m, const double *om,
                            double hr[][2][GRID_CHUNK], double hi[][2][GRID_CHUNK])
{
    for (int j = 0; j < n_sel; j++)
        for (int w = 0; w < 2; w++)
            for (int i = 0; i < GRID_CHUNK; i++) hr[j][w][i] = hi[j][w][i] = 0;
    for (int k = 0; k < f->ns; k++)
        if (t->pair[k]) grid_pair(f, t, n_sel, m, om, k++, hr, hi);
        else grid_single(f, t, n_sel, m, om, k, hr, hi);
}

#if defined(__clang__)
#define GRID_UNROLL _Pragma("unroll 8")
#elif defined(__GNUC__)
#define GRID_UNROLL _Pragma("GCC unroll 8")
#else
#define GRID_UNROLL
#endif

static void grid_chunk_default(const rc_frf *f, const grid_terms *t, int n_sel, int m, const double *om,
                               double hr[][2][GRID_CHUNK], double hi[][2][GRID_CHUNK])
{
    grid_chunk(f, t, n_sel, m, om, hr, hi);
}

#if defined(__GNUC__) && defined(__x86_64__) && defined(__ELF__) /* GCC and Clang */
#include <immintrin.h>
__attribute__((target("avx512f"))) static void grid_chunk_avx512(const rc_frf *f, const grid_terms *t, int n_sel,
                                                                 int m, const double *om,
                                                                 double hr[][2][GRID_CHUNK], double hi[][2][GRID_CHUNK])
{
    grid_chunk(f, t, n_sel, m, om, hr, hi);
}

__attribute__((target("avx2,fma"))) static void grid_chunk_avx2(const rc_frf *f, const grid_terms *t, int n_sel,
                                                                int m, const double *om,
                                                                double hr[][2][GRID_CHUNK], double hi[][2][GRID_CHUNK])
{
    grid_chunk(f, t, n_sel, m, om, hr, hi);
}

#define GRID4_NAME grid4_avx512
#define GRID4_W 8
#define GRID4_JW 8
#define GRID4_ATTR __attribute__((target("avx512f")))
#define GRID4_FMA(a, b, c) ((GRID4_V)_mm512_fmadd_pd((__m512d)(a), (__m512d)(b), (__m512d)(c)))
#define GRID4_FNMA(a, b, c) ((GRID4_V)_mm512_fnmadd_pd((__m512d)(a), (__m512d)(b), (__m512d)(c)))
#define GRID4_SET1(x) ((GRID4_V)_mm512_set1_pd(x))
#include "frf_grid4.h"
#undef GRID4_NAME
#undef GRID4_W
#undef GRID4_JW
#undef GRID4_ATTR
#undef GRID4_FMA
#undef GRID4_FNMA
#undef GRID4_SET1
#define GRID4_NAME grid4_avx2
#define GRID4_W 4
#define GRID4_JW 4
#define GRID4_ATTR __attribute__((target("avx2,fma")))
#define GRID4_FMA(a, b, c) ((GRID4_V)_mm256_fmadd_pd((__m256d)(a), (__m256d)(b), (__m256d)(c)))
#define GRID4_FNMA(a, b, c) ((GRID4_V)_mm256_fnmadd_pd((__m256d)(a), (__m256d)(b), (__m256d)(c)))
#define GRID4_SET1(x) ((GRID4_V)_mm256_set1_pd(x))
#include "frf_grid4.h"
#undef GRID4_NAME
#undef GRID4_W
#undef GRID4_JW
#undef GRID4_ATTR
#undef GRID4_FMA
#undef GRID4_FNMA
#undef GRID4_SET1
#define GRID4_DISPATCH 1
#endif

bool rc_frf_grid_path_available(rc_frf_grid_path p)
{
    switch (p) {
    case RC_FRF_GRID_DEFAULT: return true;
#ifdef GRID4_DISPATCH
    case RC_FRF_GRID_AVX2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case RC_FRF_GRID_AVX512: return __builtin_cpu_supports("avx512f");
#endif
    default: return false;
    }
}

/* The best path this CPU has (runtime dispatch). */
static rc_frf_grid_path grid_best(void)
{
    if (rc_frf_grid_path_available(RC_FRF_GRID_AVX512)) return RC_FRF_GRID_AVX512;
    if (rc_frf_grid_path_available(RC_FRF_GRID_AVX2)) return RC_FRF_GRID_AVX2;
    return RC_FRF_GRID_DEFAULT;
}

/* The sums of one chunk (m frequencies, om[] padded past m to GRID_CHUNK) on
 * path p: four outputs by grid4, other counts by grid_chunk; the same bits
 * on every path. */
static void grid_sums(rc_frf_grid_path p, const rc_frf *f, const grid_terms *t, int n_sel, int m, const double *om,
                      double hr[][2][GRID_CHUNK], double hi[][2][GRID_CHUNK])
{
#ifdef GRID4_DISPATCH
    if (p == RC_FRF_GRID_AVX512) {
        if (n_sel == 4) grid4_avx512(f, t, m, om, hr, hi);
        else grid_chunk_avx512(f, t, n_sel, m, om, hr, hi);
        return;
    }
    if (p == RC_FRF_GRID_AVX2) {
        if (n_sel == 4) grid4_avx2(f, t, m, om, hr, hi);
        else grid_chunk_avx2(f, t, n_sel, m, om, hr, hi);
        return;
    }
#endif
    grid_chunk_default(f, t, n_sel, m, om, hr, hi);
}

/* The chunk's sums as FRF values on the real and imaginary parts, so that
 * it vectorises: output j, input w at frequency i0 + i with its real part
 * at P[(2 j + w) sjw + i si] and its imaginary part sim after it. What the
 * compiler makes of grid_store's complex expressions (s = i om purely
 * imaginary, x = hr + i hi, the constants lf, lfd real; no product with a
 * known zero is formed), so the same bits: s x = (-(om hi), om hr),
 * x + lf + s lfd = (hr + lf, hi + om lfd). */
GRID_INLINE void grid_store_parts(const rc_frf *f, int n_sel, const int *sel, int i0, int m, const double *om,
                                  double hr[][2][GRID_CHUNK], double hi[][2][GRID_CHUNK], double *P, size_t sjw,
                                  size_t si, size_t sim)
{
    for (int j = 0; j < n_sel; j++) {
        int o = sel[j];
        for (int w = 0; w < 2; w++) {
            double *re = &P[(size_t)(2 * j + w) * sjw], *im = re + sim;
            const double *xr = hr[j][w], *xi = hi[j][w];
            if (o < f->n_acc) {
                for (int i = 0; i < m; i++) {
                    re[i * si] = -(om[i] * xi[i]);
                    im[i * si] = om[i] * xr[i];
                }
            } else {
                double lf = f->Lf[(o - f->n_acc) * 2 + w], lfd = f->Lfd[(o - f->n_acc) * 2 + w];
                for (int i = 0; i < m; i++) {
                    re[i * si] = xr[i] + lf;
                    im[i * si] = xi[i] + om[i] * lfd;
                }
            }
            if (i0 == 0) re[0] = im[0] = 0; /* the FRF at 0 Hz is 0 */
        }
    }
}

/* grid_store for si = 1 (each output's values contiguous; frequency i0 of
 * output j, input w at H0[(2 j + w) sj]). */
static void grid_store_split(const rc_frf *f, int n_sel, const int *sel, int i0, int m, const double *om,
                             double hr[][2][GRID_CHUNK], double hi[][2][GRID_CHUNK], size_t sj, double complex *H0)
{
    grid_store_parts(f, n_sel, sel, i0, m, om, hr, hi, (double *)H0, 2 * sj, 2, 1);
}

/* The same values in planes (rc_frf_eval_grid_chunks): the real and
 * imaginary parts of output j, input w at P[2 (2 j + w) GRID_CHUNK + i] and
 * GRID_CHUNK after it. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__ELF__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
static void grid_store_planes(const rc_frf *f, int n_sel, const int *sel, int i0, int m, const double *om,
                              double hr[][2][GRID_CHUNK], double hi[][2][GRID_CHUNK], double *P)
{
    grid_store_parts(f, n_sel, sel, i0, m, om, hr, hi, P, 2 * GRID_CHUNK, 1, GRID_CHUNK);
}

/* The chunk's sums as FRF values: output j, input w at frequency i0 + i in
 * H[(i0 + i) * si + (2 j + w) * sj]. */
static void grid_store(const rc_frf *f, int n_sel, const int *sel, int i0, int m, const double *om,
                       double hr[][2][GRID_CHUNK], double hi[][2][GRID_CHUNK], size_t si, size_t sj,
                       double complex *H)
{
    if (si == 1) {
        grid_store_split(f, n_sel, sel, i0, m, om, hr, hi, sj, &H[i0]);
        return;
    }
    for (int j = 0; j < n_sel; j++) {
        int o = sel[j];
        for (int w = 0; w < 2; w++) {
            double complex *h = &H[(size_t)i0 * si + (size_t)(2 * j + w) * sj];
            if (o < f->n_acc) {
                for (int i = 0; i < m; i++) {
                    double complex s = I * om[i], x = hr[j][w][i] + I * hi[j][w][i];
                    h[i * si] = s * x;
                }
            } else {
                double lf = f->Lf[(o - f->n_acc) * 2 + w], lfd = f->Lfd[(o - f->n_acc) * 2 + w];
                for (int i = 0; i < m; i++) {
                    double complex s = I * om[i], x = hr[j][w][i] + I * hi[j][w][i];
                    h[i * si] = x + lf + s * lfd;
                }
            }
            if (i0 == 0) h[0] = 0; /* the FRF at 0 Hz is 0 */
        }
    }
}

/* The angular frequencies of the chunk from i0 (m of them), padded past m
 * to GRID_CHUNK (computed, not stored). */
static void chunk_omega(int i0, int m, double df, double om[GRID_CHUNK])
{
    for (int i = 0; i < m; i++) om[i] = 2 * M_PI * ((i0 + i) * df);
    for (int i = m; i < GRID_CHUNK; i++) om[i] = om[m - 1];
}

static void eval_grid(rc_frf_grid_path p, const rc_frf *f, int n, double df, int n_sel, const int *sel, size_t si,
                      size_t sj, double complex *H)
{
    grid_terms t;
    grid_prepare(f, n_sel, sel, &t);
    double hr[GRID_MAX_SEL][2][GRID_CHUNK], hi[GRID_MAX_SEL][2][GRID_CHUNK], om[GRID_CHUNK];
    for (int i0 = 0; i0 < n; i0 += GRID_CHUNK) {
        int m = n - i0 < GRID_CHUNK ? n - i0 : GRID_CHUNK;
        chunk_omega(i0, m, df, om);
        grid_sums(p, f, &t, n_sel, m, om, hr, hi);
        grid_store(f, n_sel, sel, i0, m, om, hr, hi, si, sj, H);
    }
}

_Static_assert(RC_FRF_CHUNK == GRID_CHUNK, "the chunks handed out are the grid's");

bool rc_frf_eval_grid_chunks(const rc_frf *f, int n, double df, int n_sel, const int *sel, rc_frf_chunk_fn fn,
                             void *ctx)
{
    if (n_sel > GRID_MAX_SEL) return false;
    const rc_frf_grid_path p = grid_best();
    grid_terms t;
    grid_prepare(f, n_sel, sel, &t);
    double hr[GRID_MAX_SEL][2][GRID_CHUNK], hi[GRID_MAX_SEL][2][GRID_CHUNK], om[GRID_CHUNK];
    double Hc[GRID_MAX_SEL * 2 * 2 * GRID_CHUNK];
    for (int i0 = 0; i0 < n; i0 += GRID_CHUNK) {
        int m = n - i0 < GRID_CHUNK ? n - i0 : GRID_CHUNK;
        chunk_omega(i0, m, df, om);
        grid_sums(p, f, &t, n_sel, m, om, hr, hi);
        grid_store_planes(f, n_sel, sel, i0, m, om, hr, hi, Hc);
        fn(ctx, i0, m, Hc);
    }
    return true;
}

void rc_frf_eval_grid(const rc_frf *f, int n, double df, int n_sel, const int *sel, double complex *H)
{
    if (n_sel > GRID_MAX_SEL) {
        for (int i = 0; i < n; i++) rc_frf_eval_outputs(f, i * df, n_sel, sel, &H[(size_t)i * n_sel * 2]);
        return;
    }
    eval_grid(grid_best(), f, n, df, n_sel, sel, (size_t)n_sel * 2, 1, H);
}

void rc_frf_eval_grid_split(const rc_frf *f, int n, double df, int n_sel, const int *sel, double complex *H)
{
    rc_frf_eval_grid_split_path(grid_best(), f, n, df, n_sel, sel, H);
}

void rc_frf_eval_grid_split_path(rc_frf_grid_path p, const rc_frf *f, int n, double df, int n_sel, const int *sel,
                                 double complex *H)
{
    if (!rc_frf_grid_path_available(p)) p = RC_FRF_GRID_DEFAULT;
    if (n_sel > GRID_MAX_SEL) {
        double complex h[RC_FRF_MAX_OUT * 2];
        for (int i = 0; i < n; i++) {
            rc_frf_eval_outputs(f, i * df, n_sel, sel, h);
            for (int k = 0; k < 2 * n_sel; k++) H[(size_t)k * n + i] = h[k];
        }
        return;
    }
    eval_grid(p, f, n, df, n_sel, sel, 1, (size_t)n, H);
}

void rc_frf_eval(const rc_frf *f, double freq_hz, double complex *H)
{
    int sel[RC_FRF_MAX_OUT];
    for (int o = 0; o < f->n_acc + 2; o++) sel[o] = o;
    rc_frf_eval_outputs(f, freq_hz, f->n_acc + 2, sel, H);
}

rc_status rc_linear_response(const rc_linear *lin, double freq_hz, double complex *Q)
{
    const int n = RC_NQ;
    double w = 2 * M_PI * freq_hz;
    double complex s = I * w;
    double complex Z[RC_NQ * RC_NQ];
    lapack_int ipiv[RC_NQ];
    for (int r = 0; r < n; r++) {
        for (int c = 0; c < n; c++)
            Z[r * n + c] = lin->K[r * n + c] - w * w * lin->M[r * n + c] + s * lin->C[r * n + c];
        for (int k = 0; k < 2; k++) Q[r * 2 + k] = lin->K_road[r * 2 + k] + s * lin->C_road[r * 2 + k];
    }
    return LAPACKE_zgesv(LAPACK_ROW_MAJOR, n, 2, Z, n, ipiv, Q, 2) != 0 ? RC_ERR_SINGULAR : RC_OK;
}

rc_status rc_frf_direct(const rc_linear *lin, double freq_hz, double complex *H)
{
    const int n = RC_NQ, no = lin->n_out + 2;
    if (freq_hz == 0) {
        memset(H, 0, (size_t)(no * 2) * sizeof *H);
        return RC_OK;
    }
    double w = 2 * M_PI * freq_hz;
    double complex s = I * w;
    double complex Q[RC_NQ * 2];
    if (rc_linear_response(lin, freq_hz, Q) != RC_OK) return RC_ERR_SINGULAR;
    for (int o = 0; o < no; o++)
        for (int k = 0; k < 2; k++) {
            double complex acc = 0;
            if (o < lin->n_out) {
                for (int c = 0; c < n; c++) acc += lin->D[o * n + c] * Q[c * 2 + k];
                H[o * 2 + k] = -w * w * acc;
            } else {
                int t = o - lin->n_out;
                for (int c = 0; c < n; c++) acc += (lin->Lq[t * n + c] + s * lin->Lqd[t * n + c]) * Q[c * 2 + k];
                H[o * 2 + k] = acc + lin->Lf[t * 2 + k] + s * lin->Lfd[t * 2 + k];
            }
        }
    return RC_OK;
}
