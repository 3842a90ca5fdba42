/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The code paths of the FRF grid (frf.c), chosen at run time by the CPU's
 * features; selectable here so that a test can compare their bits. */
#ifndef RC_FRF_PATHS_H
#define RC_FRF_PATHS_H

#include <complex.h>
#include <stdbool.h>
#include "ridecomfort/frf.h"

typedef enum {
    RC_FRF_GRID_DEFAULT, /* portable C, fma() from libm */
    RC_FRF_GRID_AVX2,    /* AVX2 and FMA */
    RC_FRF_GRID_AVX512,  /* AVX-512F */
} rc_frf_grid_path;

/// Whether this CPU (and build) has path p.
bool rc_frf_grid_path_available(rc_frf_grid_path p);

/// rc_frf_eval_grid_split on path p (the default path when p is not available).
void rc_frf_eval_grid_split_path(rc_frf_grid_path p, const rc_frf *f, int n, double df, int n_sel, const int *sel,
                                 double complex *H);

#endif
