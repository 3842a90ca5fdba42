/* SPDX-License-Identifier: GPL-3.0-or-later */
/* First-order form of the linearised model, shared by modes and FRFs:
 *   x = [q_p; q'],  x' = A x + B0 f + B1 f'
 * q_p are the non-cyclic coordinates; cyclic ones enter only through rates. */
#ifndef RC_STATESPACE_H
#define RC_STATESPACE_H

#include <complex.h>
#include "ridecomfort/linearize.h"

#define RC_NS_MAX (2 * RC_NQ)

typedef struct {
    int np, ns;                     /* non-cyclic coordinates, states (np + n) */
    int pos[RC_NQ];                 /* indices of the non-cyclic coordinates */
    double A[RC_NS_MAX * RC_NS_MAX];/* ns×ns row-major */
    double B0[RC_NS_MAX * 2];       /* ns×2 row-major: M^-1 K_road in the rate rows */
    double B1[RC_NS_MAX * 2];       /* ns×2 row-major: M^-1 C_road in the rate rows */
} rc_statespace;

/// Build from a linearisation. Errors: RC_ERR_NOT_SPD (M not symmetric
/// positive definite).
rc_status rc_statespace_build(const rc_linear *lin, rc_statespace *ss);

/// A mass matrix M and its Cholesky factor as dpotrf makes it (column-major
/// lower triangle), kept for linearisations with the same M (a design that
/// changes only damping has its base's).
typedef struct {
    double M[RC_NQ * RC_NQ], L[RC_NQ * RC_NQ];
} rc_mass_factor;
/// lin's M and its factor. Errors: RC_ERR_NOT_SPD.
rc_status rc_mass_factor_make(const rc_linear *lin, rc_mass_factor *f);
/// rc_statespace_build, the factor taken from f (may be NULL) when f's M is
/// lin's, bit for bit: the same state space without calling dpotrf.
rc_status rc_statespace_build_with(const rc_linear *lin, const rc_mass_factor *f, rc_statespace *ss);

/// Eigenvalues lam[ns] and right eigenvectors V (ns×ns row-major, column k
/// for lam[k]) of A, complex pairs expanded. Errors: RC_ERR_EIGEN.
rc_status rc_statespace_eigen(const rc_statespace *ss, double complex *lam, double complex *V);

#endif
