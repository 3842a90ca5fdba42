/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private to src/comfort: where the trapezoid sums of the comfort indices
 * (comfort.c) and of the engine's adhesion indices (study.c) stop and where
 * their last interval is cut. */
#ifndef RC_TRAPEZOID_H
#define RC_TRAPEZOID_H

#include <stdbool.h>

/* On the grid f = i df, i = 0 .. n-1, the intervals [f - df, f] of i >= 1:
 * the first i whose interval starts at or past fmax (f - df >= fmax), or
 * with cut set the first one that ends past it (f > fmax); n if none. Both
 * tests hold from some i on, as the loops that test every i find them. */
int rc_trapezoid_first(int n, double df, double fmax, bool cut);

#endif
