/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Eigen-decomposition of a small real matrix (n <= RC_NS_MAX) by a compact
 * Francis QR (eigen.c), for the design engine's FRFs. */
#ifndef RC_EIGEN_H
#define RC_EIGEN_H

#include <complex.h>
#include <stdbool.h>
#include "statespace.h"

/* Eigenvalues lam[n] and right eigenvectors V (n×n row-major, column k for
 * lam[k]) of A (n×n row-major), complex pairs adjacent with the positive
 * imaginary part first, as rc_statespace_eigen gives them (vectors scaled
 * differently). false when the QR did not converge, two eigenvalues are
 * within 1e-6 of the largest of each other, or an eigenpair fails
 * |A v - lam v| <= 1e-10 (|A| + |lam|) |v| (the caller then uses dgeev). */
bool rc_eigen_small(int n, const double *A, double complex *lam, double complex *V);

#define RC_EIGEN_BATCH_MAX 4

/* rc_eigen_small of cnt <= RC_EIGEN_BATCH_MAX problems (A[i] of order n[i]
 * into lam[i], V[i]; ok[i] its answer), their QR iterations interleaved:
 * each problem's bits are those of rc_eigen_small alone. Problems past
 * RC_EIGEN_BATCH_MAX are not solved (ok false). */
void rc_eigen_small_n(int cnt, const int *n, const double *const *A, double complex *const *lam,
                      double complex *const *V, bool *ok);

/* fmax(a, b) inline (libm's is a call): NaN only when both are NaN, else
 * the larger; the same value as fmax for every pair but (+0, -0), which
 * the callers (magnitudes: fabs, cabs, sums of them) never have. */
static inline double rc_fmax(double a, double b) { return a != a ? b : b > a ? b : a; }

#endif
