/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the command checks before a report with sweep figures (study_figures.c). */
#ifndef RC_STUDY_FIGURES_H
#define RC_STUDY_FIGURES_H

#include "ridecomfort/diag.h"
#include "ridecomfort/mission.h"
#include "ridecomfort/status.h"
#include "ridecomfort/template.h"

/// Before a report: every sweep figure's parameters of template t checked
/// against the vehicle file (errors in *diags at the template's `set:` items);
/// *designs their designs in all (the work estimate). RC_OK, RC_ERR_INPUT,
/// RC_ERR_IO (the vehicle file), RC_ERR_NOMEM.
rc_status rc_report_check_sweeps(const rc_template *t, const char *vehicle_file, const rc_mission *ms, int n_ms,
                                 double *designs, rc_diag_list *diags);

#endif
