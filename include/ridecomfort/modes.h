/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_MODES_H
#define RIDECOMFORT_MODES_H

#include <stdbool.h>
#include "ridecomfort/linearize.h"
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

typedef enum {
    RC_MODE_BOUNCE, RC_MODE_PITCH, RC_MODE_FRONT_HOP, RC_MODE_REAR_HOP,
    RC_MODE_SURGE, RC_MODE_FRONT_SPIN, RC_MODE_REAR_SPIN, RC_MODE_OTHER
} rc_mode_kind;

/// Energy shares of a mode's kinetic energy (sum 1).
typedef struct {
    /// frame vertical translation and pitch
    ///@{
    double heave, pitch;
    ///@}
    /// vertical motion of fork+front wheel, swingarm+rear wheel
    ///@{
    double front_unsprung, rear_unsprung;
    ///@}
    double longitudinal;   ///< horizontal motion of all bodies and wheel spin
} rc_mode_energy;

/// One eigenmode of the linearised vehicle.
typedef struct {
    char name[32];            ///< name of the mode
    rc_mode_kind kind;        ///< the motion that dominates (bounce, pitch, wheel hop, ...)
    /// 1/s, eigenvalue (im >= 0)
    ///@{
    double eigen_re, eigen_im;
    ///@}
    double frequency_hz;        ///< damped natural frequency; 0 if overdamped
    double damping_ratio;       ///< -re/|lambda|; 1 if overdamped
    bool overdamped;            ///< real eigenvalue
    /// coordinate amplitudes, largest non-cyclic one 1 at phase 0
    ///@{
    double shape_re[RC_NQ], shape_im[RC_NQ];
    ///@}
    rc_mode_energy energy;    ///< shares of the mode's energy
} rc_mode;

#define RC_MAX_MODES (2 * RC_NQ)

/// All modes at one speed.
typedef struct {
    int n;                    ///< entries of mode
    rc_mode mode[RC_MAX_MODES]; ///< underdamped by frequency, then overdamped by |lambda|
} rc_modes;

/// Modal analysis of the first-order form with cyclic coordinates reduced to
/// their rates; eigenvalues with |lambda| < 1e-9 1/s (free rigid-body motion)
/// are left out. Errors: RC_ERR_NOT_SPD, RC_ERR_EIGEN, RC_ERR_UNSTABLE (the
/// table is still filled; unstable modes have eigen_re > 0).
RC_API rc_status rc_modes_compute(const rc_model *m, const rc_trim *t, const rc_linear *lin,
                                  rc_modes *out);
/// rc_modes_compute with the eigen-decomposition by the compact Francis QR
/// of rc_frf_create_fast (dgeev when its checks fail): the same table to
/// rounding (eigenvalues to about 1e-14 relative), not the same bits. The
/// design engine's modes (study.h). Errors: as rc_modes_compute.
RC_API rc_status rc_modes_compute_fast(const rc_model *m, const rc_trim *t, const rc_linear *lin,
                                       rc_modes *out);

RC_END_DECLS

#endif
