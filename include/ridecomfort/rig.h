/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Measured FRFs from a shaker-rig test: a YAML test description maps the
 * channels of a UFF dataset 58 or CSV file to the comfort outputs and the two
 * wheel pads (schema in vehicles/README.md). */
#ifndef RIDECOMFORT_RIG_H
#define RIDECOMFORT_RIG_H

#include <stdbool.h>
#include "ridecomfort/diag.h"
#include "ridecomfort/frf.h"
#include "ridecomfort/status.h"
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

#define RC_RIG_NAME 80
#define RC_RIG_MAX_FILES 16   /* measurement files of one test description */

typedef enum { RC_RIG_UFF58, RC_RIG_CSV } rc_rig_format;

/// A rig test: FRFs of every mapped output to the front and rear pad
/// displacement, on the measured frequency axis.
typedef struct {
    char name[RC_RIG_NAME];   ///< test name
    char data_file[4096];       ///< resolved path of the (first) measurement file
    int n_data_files;           ///< measurement files read (`data` may list several, one format)
    rc_rig_format format;     ///< format of data_file
    double wheelbase;           ///< m, between the pad centres (the tyre contact points)
    double speed;               ///< m/s, surface speed of rolling pads; 0: wheels not rolling
    double coherence_min;       ///< frequencies with a lower coherence are flagged (0.8)
    double low_band_max;        ///< Hz: highest first measured frequency accepted (1)
    double static_load[2];      ///< N, static tyre loads front, rear (0: not given)
    /// outputs: n_acc accelerations, then the tyre loads if measured
    ///@{
    int n_out, n_acc;
    ///@}
    bool tyre_loads;            ///< front_tyre_load and rear_tyre_load were measured
    char out_name[RC_FRF_MAX_OUT][RC_RIG_NAME]; ///< name of each output
    int n_f;                  ///< frequencies of the common axis
    /// the common axis, Hz, strictly increasing: every channel's measured
    /// frequencies inside the band all channels cover (the intersection of
    /// their bands); each channel's own when all channels share one axis
    double *freq;
    /// n_f × n_out × 2 (pad 0 front, 1 rear): (m/s^2)/m, tyre loads N/m, on
    /// the common axis (a channel not measured at freq[i]: interpolated, see measured)
    double _Complex *H;
    double *coh;                ///< n_f × n_out × 2, in [0, 1]; 1 where the file gives none
    bool has_coherence;         ///< some coherence was read
    /// n_f × n_out × 2: 1 where the channel was measured at freq[i], 0 where
    /// H and coh were interpolated from its own axis (NULL: measured everywhere)
    unsigned char *measured;
    /// each channel's own axis (NULL: the common one): channel q = out × 2 +
    /// pad has the points ch_off[q] to ch_off[q + 1] - 1 of ch_freq, ch_H, ch_coh
    int ch_off[RC_FRF_MAX_OUT * 2 + 1];
    double *ch_freq;            ///< Hz, strictly increasing within a channel
    double _Complex *ch_H;      ///< as H, per channel on its own axis
    double *ch_coh;             ///< as coh, per channel on its own axis
} rc_rig_test;

/// Read a test description and the measurement file it names (UFF 58 or
/// CSV), converting every FRF to response per pad displacement in SI units.
/// Errors: RC_ERR_INPUT / RC_ERR_IO with every problem in *diags (file:line).
RC_API rc_status rc_config_load_rig(const char *path, rc_rig_test *t, rc_diag_list *diags);
/// Free the arrays of t; accepts a zeroed struct.
RC_API void rc_rig_test_free(rc_rig_test *t);

/// Interpolate one channel onto frequency f (Hz) from its own measured axis:
/// log-magnitude and unwrapped phase linear in f between measured points;
/// below its first measured frequency f1 (<= low_band_max) the quasi-static
/// law |H| ∝ f² with the phase at f1, H(0) = 0. Returns false above the
/// channel's last measured frequency (no extrapolation).
RC_API bool rc_rig_interp(const rc_rig_test *t, int out, int pad, double f, double _Complex *H, double *coh);

RC_END_DECLS

#endif
