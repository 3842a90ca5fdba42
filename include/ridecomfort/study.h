/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Design studies: a design is a base vehicle file plus `path = value`
 * overrides of any numeric key of the vehicle schema, validated by the same
 * rules (and did-you-mean) as the file itself. */
#ifndef RIDECOMFORT_STUDY_H
#define RIDECOMFORT_STUDY_H

#include <stdbool.h>
#include "ridecomfort/diag.h"
#include "ridecomfort/status.h"
#include "ridecomfort/vehicle.h"

#ifdef __cplusplus
extern "C" {
#endif

#define RC_MAX_PATH_LEN 128

/// One override: the value (SI, the key's unit) at a vehicle-file key path
/// such as "suspension.front.damping", "bodies.rider.mass",
/// "geometry.swingarm_pivot[1]" or "suspension.rear.curve[2][1]".
/// Diagnostics about it carry origin:line:col (line 0: origin alone).
typedef struct {
    const char *path;     /* borrowed */
    double value;         /* finite */
    const char *origin;   /* where it was written ("--set suspension.front.damping=800", a file), borrowed; NULL: "override" */
    int line, col;        /* 1-based mark in origin, 0: none */
} rc_override;

/// A vehicle file read once (its `extends` merged), to which overrides are
/// applied before validation. Opaque; a const source is safe to share between threads.
typedef struct rc_vehicle_source rc_vehicle_source;

/// Read a vehicle file and validate it as rc_config_load_vehicle does.
/// Errors: RC_ERR_INPUT, RC_ERR_IO (every problem in *diags), RC_ERR_NOMEM.
rc_status rc_vehicle_source_load(const char *path, rc_vehicle_source **out, rc_diag_list *diags);
/// Free; accepts NULL.
void rc_vehicle_source_destroy(rc_vehicle_source *s);
/// The file's path as given to rc_vehicle_source_load (borrowed).
const char *rc_vehicle_source_path(const rc_vehicle_source *s);
/// The base vehicle with the n overrides applied (later ones win), validated
/// by the vehicle schema: an unknown key (with a did-you-mean), a key that is
/// not a number, an index out of range, a value outside the key's rule or a
/// combination the schema rejects is an error in *diags pointing at the
/// override. Errors: RC_ERR_INPUT, RC_ERR_NOMEM.
rc_status rc_vehicle_source_apply(const rc_vehicle_source *s, const rc_override *ov, int n,
                                  rc_vehicle *v, rc_diag_list *diags);
/// The value the file gives at a numeric key path: true and *value, or false
/// when the file leaves the key out (the schema's default applies) or the
/// path is not a number in the file.
bool rc_vehicle_source_value(const rc_vehicle_source *s, const char *path, double *value);

/// Read a vehicle file with overrides: rc_vehicle_source_load then _apply.
rc_status rc_config_load_vehicle_with(const char *path, const rc_override *ov, int n, rc_vehicle *v,
                                      rc_diag_list *diags);

#ifdef __cplusplus
}
#endif

#endif
