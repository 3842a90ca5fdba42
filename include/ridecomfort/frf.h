/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_FRF_H
#define RIDECOMFORT_FRF_H

#include "ridecomfort/linearize.h"
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

/* Frequency response of the linearised vehicle to the road elevation under
 * each wheel (column 0 front, column 1 rear). Outputs: the accelerations of
 * the comfort outputs (rc_linear.out_name, (m/s^2)/m), then the dynamic radial
 * loads of the front and rear tyre (N/m). At 0 Hz every FRF is 0. */

#define RC_FRF_MAX_OUT (RC_MAX_OUTPUTS + 2)

typedef struct rc_frf rc_frf;

/// Modal form of the FRF (eigenvalues of the first-order form, residues),
/// evaluated in O(states × outputs) per frequency. Errors: RC_ERR_NOT_SPD,
/// RC_ERR_EIGEN, RC_ERR_SINGULAR (defective eigenvectors), RC_ERR_UNSTABLE
/// (a growing mode: no steady response exists), RC_ERR_NOMEM.
RC_API rc_status rc_frf_create(const rc_linear *lin, rc_frf **out);
/// rc_frf_create with the eigen-decomposition by a compact Francis QR
/// (balancing, Hessenberg reduction, double-shift QR, every eigenpair
/// checked) instead of LAPACK dgeev, about a quarter of its cost for these
/// 11-state systems, falling back to dgeev when the check fails: the same
/// FRF to rounding (1e-13 relative), not the same bits. The design engine's
/// FRFs (study.h); rc_analyze keeps rc_frf_create. Errors: as rc_frf_create.
RC_API rc_status rc_frf_create_fast(const rc_linear *lin, rc_frf **out);
/// Free; accepts NULL.
RC_API void rc_frf_destroy(rc_frf *f);
/// Number of outputs (comfort outputs + 2 tyre loads).
RC_API int rc_frf_n_outputs(const rc_frf *f);
/// H at freq_hz: n_out×2 row-major.
RC_API void rc_frf_eval(const rc_frf *f, double freq_hz, double _Complex *H);
/// H of the n_sel outputs listed in sel[] only: n_sel×2 row-major.
RC_API void rc_frf_eval_outputs(const rc_frf *f, double freq_hz, int n_sel, const int *sel, double _Complex *H);
/// H of the n_sel outputs in sel[] at f_i = i df, i = 0 .. n-1 (Hz): n × n_sel × 2
/// row-major, equal to rc_frf_eval_outputs at each f_i to rounding (about
/// 1e-15 relative; the modal sums are ordered differently, vectorised across
/// frequencies, with AVX2 chosen at run time where available, the same bits
/// either way).
RC_API void rc_frf_eval_grid(const rc_frf *f, int n, double df, int n_sel, const int *sel, double _Complex *H);
/// rc_frf_eval_grid with the values by output and input: H[(2 j + w) n + i]
/// for output sel[j], road input w (0 front) at frequency i df, so each
/// output's front and rear FRFs are contiguous arrays (the same bits).
RC_API void rc_frf_eval_grid_split(const rc_frf *f, int n, double df, int n_sel, const int *sel, double _Complex *H);
/// Reference solution by one complex LU solve (LAPACK zgesv) of
/// (K - w^2 M + i w C) Q = (K_road + i w C_road): same layout as rc_frf_eval.
/// Errors: RC_ERR_SINGULAR.
RC_API rc_status rc_frf_direct(const rc_linear *lin, double freq_hz, double _Complex *H);

/// Coordinate response to the road inputs at freq_hz (> 0): Q (n×2
/// row-major, column 0 front) with (K - w^2 M + i w C) Q = K_road + i w C_road.
/// Errors: RC_ERR_SINGULAR.
RC_API rc_status rc_linear_response(const rc_linear *lin, double freq_hz, double _Complex *Q);

RC_END_DECLS

#endif
