/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Figures of simulated journeys (issue 12), built with the plotting module. */
#ifndef RC_SIM_FIGURES_H
#define RC_SIM_FIGURES_H

#include "plot.h"
#include "ridecomfort/ride.h"

/// Paper Fig. 11: mean PSDs of the saddle's x and z accelerations, linear
/// (frequency domain, dashed) against non-linear (Welch of the simulation,
/// solid), one colour per run (road class), log y; width w points. NULL on
/// allocation failure.
rc_figure *rc_simfig_psd(const char *name, double w, int n_runs, const rc_ride_result *const *runs,
                         const char *const *labels);
/// Time-history excerpt [t0, t1] s: saddle z acceleration, tyre loads, speed and reference.
rc_figure *rc_simfig_history(const char *name, double w, const rc_ride_result *r, double t0, double t1);
/// Histogram of the simulated speed against the mission's density.
rc_figure *rc_simfig_speed(const char *name, double w, const rc_ride_result *r);

#endif
