/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The report's `time_domain` section: simulated journeys of one mission on the
 * paper's very good and average roads (section 4.5, Fig. 11). */
#ifndef RC_REPORT_SIM_H
#define RC_REPORT_SIM_H

#include "layout.h"
#include "ridecomfort/analysis.h"

typedef struct rc_time_domain rc_time_domain;

/// Simulate `mission` (60 s, seed 1) on the very good and the average road and
/// build the section's figures at width w points. Errors as rc_ride; why says where.
rc_status rc_time_domain_create(const rc_model *m, const rc_mission *mission, double w, const char *date,
                                rc_time_domain **out, char *why, size_t n);
/// Lay out the section: a table of time- against frequency-domain results and
/// the figures; `caption` (may be empty) replaces Fig. 11's caption.
void rc_time_domain_render(rc_layout *L, const rc_time_domain *td, const char *caption);
/// Write the figures to dir; 0 or -1.
int rc_time_domain_write(const rc_time_domain *td, const char *dir, double dpi);
void rc_time_domain_destroy(rc_time_domain *td);

#endif
