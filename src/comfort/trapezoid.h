/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private to src/comfort: where the trapezoid sums of the comfort indices
 * (comfort.c) and of the engine's adhesion indices (study.c) stop and where
 * their last interval is cut, and the terms of the comfort indices' sums
 * (the engine adds several missions' side by side). */
#ifndef RC_TRAPEZOID_H
#define RC_TRAPEZOID_H

#include <stdbool.h>

#include "ridecomfort/comfort.h"

/* On the grid f = i df, i = 0 .. n-1, the intervals [f - df, f] of i >= 1:
 * the first i whose interval starts at or past fmax (f - df >= fmax), or
 * with cut set the first one that ends past it (f > fmax); n if none. Both
 * tests hold from some i on, as the loops that test every i find them. */
int rc_trapezoid_first(int n, double df, double fmax, bool cut);

/* rc_indices_compute_w's sums of mission m on n frequencies: their
 * intervals 1..end-1, cut from cut on. */
typedef struct {
    double kx2, kz2, df, fmax;
    int end, cut;
    const double *wx2, *wz2, *gxx, *gzz; /* wx2, wz2: the squared weightings, or NULL */
    const rc_mission *m;
} rc_index_plan;

void rc_index_plan_init(rc_index_plan *p, const rc_mission *m, int n, double df, const double *wx2,
                        const double *wz2, const double *gxx, const double *gzz);

/* The terms of intervals c0..c1-1 (1 <= c0, c1 <= end, c1 - c0 <=
 * RC_INDEX_CHUNK) of the four sums (l, q, ax, az) into t[k][0..3]: added to
 * each sum from 0 in the order of the intervals, rc_indices_compute_w's. */
#define RC_INDEX_CHUNK 64
void rc_index_terms(const rc_index_plan *p, int c0, int c1, double t[][4]);

/* The indices from the four sums. */
rc_indices rc_indices_from_sums(const rc_mission *m, const double s[4]);

#endif
