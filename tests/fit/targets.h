/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The paper's targets for the reference scooter (issue 10), measured through
 * the public API. */
#ifndef RC_FIT_TARGETS_H
#define RC_FIT_TARGETS_H

#include <stdbool.h>
#include <stdio.h>

#include "ridecomfort/ridecomfort.h"
#include "ridecomfort/analysis.h"

#define RC_TOL_MODE_HZ 0.03        /* relative */
#define RC_TOL_MODE_ZETA 0.05      /* absolute (5 points) */
#define RC_TOL_PEAK_HZ 0.3         /* Hz */
#define RC_TOL_I0 0.10             /* relative */
#define RC_TOL_RATIO 0.02          /* relative */
#define RC_MIN_HXR_PROMINENCE 0.02 /* a local maximum of |H_x,r| 2 % above the dip after it */
#define RC_FIG12_NKR 6
#define RC_MIN_TRAVEL 0.05         /* the fit keeps the trim travel at 5 and 35 m/s in 5-95 % of the stroke */
#define RC_MIN_TRAVEL_CHECK 0.04   /* and the check asks for 4-96 % (the fit's window is inside the check's) */

extern const double rc_paper_mode_hz[4], rc_paper_mode_zeta[4], rc_paper_I0[4], rc_paper_Q0[4];
extern const double rc_paper_hzf_peaks[2], rc_fig12_kr[RC_FIG12_NKR];

typedef struct {
    rc_mission missions[4];    /* uniform, mean-speed, main-road, urban */
    rc_grid grid;
    rc_design_workspace *ws4, *ws_main;
} rc_targets_ctx;

typedef struct {
    double wheelbase;
    double mode_hz[4], mode_zeta[4];    /* bounce, pitch, rear hop, front hop at 20 m/s */
    double hzf_peak[2];                 /* Hz */
    double hxr_prominence, hxr_peak_hz; /* |H_x,r| near the pitch frequency */
    double hxr_fall, hxr_rise;          /* steepest fall and rise of ln |H_x,r| there, 1/Hz */
    double max_frf, max_corr;           /* 1/s^2 */
    double I0[4], Q0[4];
    double I0_ref_main, I0_cf[2], I0_cr[2], I0_kr[RC_FIG12_NKR], I0_kf10;
    double trend[4];                    /* > 0: the paper's Fig. 12 trend holds (relative margins) */
    double travel[2][2];                /* trim travel / stroke at 5 and 35 m/s, front and rear; NAN: no trim */
} rc_measured;

rc_status rc_targets_setup(rc_targets_ctx *c, const char *src_dir, const rc_vehicle *v);
void rc_targets_teardown(rc_targets_ctx *c);
rc_status rc_targets_measure(rc_targets_ctx *c, const rc_vehicle *v, rc_measured *o);
/// One line per target; true when Table 1, Fig. 2, Fig. 4 and Table 3 are
/// met; bit k of *trends set when Fig. 12 trend k holds.
bool rc_targets_report(FILE *fp, const rc_measured *o, unsigned *trends);

#endif
