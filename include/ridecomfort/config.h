/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_CONFIG_H
#define RIDECOMFORT_CONFIG_H

#include "ridecomfort/diag.h"
#include "ridecomfort/mission.h"
#include "ridecomfort/template.h"
#include "ridecomfort/status.h"
#include "ridecomfort/vehicle.h"
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

/// Read and validate a vehicle file (following `extends:`), filling *v.
/// Returns RC_OK, or RC_ERR_INPUT / RC_ERR_IO with every problem in *diags.
RC_API rc_status rc_config_load_vehicle(const char *path, rc_vehicle *v, rc_diag_list *diags);

/// Read and validate a mission file (and its CSV speed log, if any).
/// Errors as rc_config_load_vehicle.
RC_API rc_status rc_config_load_mission(const char *path, rc_mission *m, rc_diag_list *diags);

/// As rc_config_load_mission; when the mission's speed is a log with a time
/// (`speed.time_column`, or `speed.sample_rate` in Hz), also its samples in
/// *log (free with rc_speed_log_free); otherwise log->n = 0.
RC_API rc_status rc_config_load_mission_log(const char *path, rc_mission *m, rc_speed_log *log,
                                            rc_diag_list *diags);

/// Longest path rc_config_mission_files writes (with its terminating 0).
#define RC_MISSION_FILE_LEN 4096

/// The files a mission is read from: files[0] the mission file (path), then
/// the CSV speed log it names (`distribution: log`), resolved as
/// rc_config_load_mission does; for recording their content (sweep shards).
/// Returns the count (at most max), -1 when the file cannot be parsed or
/// max is too small (validate it with rc_config_load_mission for diagnostics),
/// or -2 when memory ran out.
RC_API int rc_config_mission_files(const char *path, char (*files)[RC_MISSION_FILE_LEN], int max);

/// Read and validate a report template; mission paths are resolved relative
/// to the template. Errors as rc_config_load_vehicle.
RC_API rc_status rc_config_load_template(const char *path, rc_template *t, rc_diag_list *diags);

/// Directory of the shipped data: templates/ (report templates) and
/// vehicles/ (example vehicles, vehicles/missions/ the paper's missions).
/// $RIDECOMFORT_DATA_DIR when set and not empty; else found relative to the
/// installed library (DATADIR/ridecomfort, so an installed tree may be
/// moved), or the source tree for a library run from its build tree. Never
/// NULL; static storage; thread-safe.
RC_API const char *rc_data_dir(void);

RC_END_DECLS

#endif
