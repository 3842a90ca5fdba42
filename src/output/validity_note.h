/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The footnote of the index table for missions whose linear result fails its checks. */
#ifndef RC_VALIDITY_NOTE_H
#define RC_VALIDITY_NOTE_H

#include "layout.h"
#include "ridecomfort/analysis.h"

/// After the index table: "† mission: reasons" for each flagged mission, and
/// the thresholds; nothing when every mission passes.
void rc_report_validity_footnote(rc_layout *L, const rc_results *r);

#endif
