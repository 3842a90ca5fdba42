/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_LINEARIZE_H
#define RIDECOMFORT_LINEARIZE_H

#include "ridecomfort/trim.h"
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

#define RC_MAX_OUTPUTS (2 * RC_MAX_POINTS)

/// M q'' + C q' + K q = C_road f' + K_road f, y = D q, about a trim.
typedef struct {
    int n;                           ///< RC_NQ
    double M[RC_NQ * RC_NQ];         ///< n×n row-major
    double C[RC_NQ * RC_NQ];         ///< n×n row-major
    double K[RC_NQ * RC_NQ];         ///< n×n row-major
    double C_road[RC_NQ * 2];        ///< n×2 row-major, column 0 front
    double K_road[RC_NQ * 2];        ///< n×2 row-major, column 0 front
    int n_out;                ///< outputs (rows of D)
    char out_name[RC_MAX_OUTPUTS][RC_NAME_LEN + 2]; ///< "saddle_x", "saddle_z", ...
    double D[RC_MAX_OUTPUTS * RC_NQ]; ///< n_out×n row-major, m per coordinate unit
    /* dynamic radial tyre loads, row 0 front, row 1 rear:
     * dN = Lq q + Lqd q' + Lf f + Lfd f' (N) */
    /// 2×n row-major
    ///@{
    double Lq[2 * RC_NQ], Lqd[2 * RC_NQ];
    ///@}
    /// 2×2 row-major, column 0 front road
    ///@{
    double Lf[4], Lfd[4];
    ///@}
    double static_load[2];                ///< N, tyre loads at trim
    double wheelbase;                     ///< m, at trim
    double speed;                         ///< m/s, of the trim
} rc_linear;

/// Default relative step of the central differences.
#define RC_LINEARIZE_STEP 1e-5

/// Linearise about a trim by central differences with steps `step` (m, rad)
/// for coordinates and 10*step (m/s, rad/s) for rates. Errors: none (RC_OK).
RC_API rc_status rc_linearize(const rc_model *m, const rc_trim *t, double step, rc_linear *out);
/// Only the terms in the rates (C, C_road, Lqd, Lfd) of rc_linearize,
/// computed the same way, the rest of *lin kept: for a vehicle that differs
/// from the one *lin was made from only in damping coefficients, which leave
/// the trim and every other term unchanged bit for bit. Errors: none (RC_OK).
RC_API rc_status rc_linearize_rates(const rc_model *m, const rc_trim *t, double step, rc_linear *lin);

RC_END_DECLS

#endif
