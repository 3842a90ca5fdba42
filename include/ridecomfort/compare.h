/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Comparing designs: named results of an analysis ("I0", "adhesion_index.front",
 * "modes.bounce.damping_ratio", ...), the differences between two vehicle
 * files, and thresholds on results (absolute, or relative to a base design). */
#ifndef RIDECOMFORT_COMPARE_H
#define RIDECOMFORT_COMPARE_H

#include <stdbool.h>
#include <stddef.h>

#include "ridecomfort/analysis.h"
#include "ridecomfort/diag.h"
#include "ridecomfort/status.h"
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

#define RC_RESULT_NAME 96
#define RC_MAX_RESULTS 64
#define RC_MAX_THRESHOLDS 64

/* ---- named results ---- */

/// One design's results: the analysis and the static sag (trim at rest).
typedef struct {
    const rc_results *r;      ///< the analysis results
    double static_sag[2];      ///< m, front and rear suspension travel at 0.1 m/s
} rc_result_set;

/// The speed of the "static" trim behind rc_result_set.static_sag (m/s).
#define RC_STATIC_SPEED 0.1

/// Suspension travel at rest (trim at RC_STATIC_SPEED), front and rear, m.
/// Errors: as rc_trim_solve (why names them).
RC_API rc_status rc_static_sag(const rc_model *m, double sag[2], char *why, size_t n);

/// Whether a result name depends on the mission (I, I0, Q, Q0, weighted_rms_x,
/// weighted_rms_z, adhesion_index.front/rear, point_weighted_rms.<output>): 1;
/// a result of the vehicle alone (modes.<mode>.frequency_hz or .damping_ratio,
/// static_sag.front/rear): 0; not a result name: -1.
RC_API int rc_result_scope(const char *name);

/// Value of result `name` for mission index k (ignored for vehicle results);
/// mode names use '_' for spaces ("front_hop"). false when the name is not a
/// result or names a mode or output this design does not have.
RC_API bool rc_result_value(const rc_result_set *s, const char *name, int k, double *out);

/// Unit of a result ("m/s^2", "Hz", "1", "m", ...); "" when unknown.
RC_API const char *rc_result_unit(const char *name);

/// Every result of a design in a fixed order (per-mission ones first), at most
/// max names of RC_RESULT_NAME characters; returns the count.
RC_API int rc_result_names(const rc_result_set *s, char (*names)[RC_RESULT_NAME], int max);

/* ---- vehicle file differences ---- */

/// One leaf of a merged YAML tree: "suspension.front.damping", "750".
typedef struct {
    char *path;               ///< dotted path of the value in the document
    char *value;              ///< the value as text
} rc_flat_entry;

/// A document flattened to path/value pairs.
typedef struct {
    rc_flat_entry *items;      ///< n entries, in file order
    /// entries used and allocated
    ///@{
    size_t n, cap;
    ///@}
} rc_flat_list;

/// Read a vehicle file, merge what it `extends`, and list every leaf as
/// path = value (sequence items as path[i]). Errors as rc_config_load_vehicle.
RC_API rc_status rc_config_flatten(const char *path, rc_flat_list *out, rc_diag_list *diags);
/// Free the entries; accepts an empty list.
RC_API void rc_flat_list_clear(rc_flat_list *l);

/// A key whose value differs: the base's value or NULL (absent), the variant's or NULL.
typedef struct {
    /// dotted path, base value and variant value as text (NULL: absent)
    ///@{
    const char *path, *base, *variant;
    ///@}
} rc_difference;

/// Leaves of `variant` that differ from `base` (numbers compared by value,
/// so 750 equals 750.0); keys only in one are listed with NULL on the other
/// side. `name` keys are left out. out has room for max; returns the count
/// (which may exceed max). Pointers point into the lists.
RC_API size_t rc_flat_differences(const rc_flat_list *base, const rc_flat_list *variant, rc_difference *out, size_t max);

/* ---- thresholds ---- */

typedef enum {
    RC_LIMIT_MIN,                  ///< variant value >= limit
    RC_LIMIT_MAX,                  ///< variant value <= limit
    RC_LIMIT_MAX_INCREASE,         ///< variant - base <= limit (result's unit)
    RC_LIMIT_MAX_DECREASE,         ///< base - variant <= limit
    RC_LIMIT_MAX_INCREASE_PERCENT, ///< 100 (variant - base) / |base| <= limit
    RC_LIMIT_MAX_DECREASE_PERCENT, ///< 100 (base - variant) / |base| <= limit
    RC_LIMIT_COUNT
} rc_limit_kind;

/// The key of a limit in a thresholds file ("min", "max_increase_percent", ...).
RC_API const char *rc_limit_kind_name(rc_limit_kind k);

/// One limit on one result, for one mission or for all.
typedef struct {
    char result[RC_RESULT_NAME]; ///< name of the result the threshold applies to
    char mission[64];              ///< "" : every mission (or a vehicle result)
    rc_limit_kind kind;       ///< what the limit bounds
    double limit;             ///< the bound, in the result's unit (percent for a % change)
    /// 1-based, of the result's key in the file
    ///@{
    int line, col;
    ///@}
    /// of the mission's key (0 for every mission)
    ///@{
    int mission_line, mission_col;
    ///@}
} rc_threshold;

/// Thresholds read from a file.
typedef struct {
    char file[1024];          ///< the thresholds file, for diagnostics
    int n;                    ///< entries of item
    rc_threshold item[RC_MAX_THRESHOLDS]; ///< the thresholds, in file order
} rc_thresholds;

/// Read and validate a thresholds file (schema in vehicles/README.md).
/// Errors as rc_config_load_vehicle.
RC_API rc_status rc_config_load_thresholds(const char *path, rc_thresholds *t, rc_diag_list *diags);

/// Check that every threshold names a result that the base and each variant
/// have, and a mission of the run; each problem is a diagnostic at the
/// threshold's line. RC_OK or RC_ERR_INPUT.
RC_API rc_status rc_thresholds_validate(const rc_thresholds *t, const rc_result_set *sets, int n_sets,
                                        rc_diag_list *diags);

/// One threshold applied to one variant (and mission).
typedef struct {
    int threshold;                 ///< index in rc_thresholds.item
    int mission;                   ///< mission index, -1 for a vehicle result
    /// the result for base and variant
    ///@{
    double base, value;
    ///@}
    double measured;               ///< what is compared with the limit: value, change or % change
    bool pass;                ///< measured is within the limit
} rc_check;

/// Apply every threshold to variant against base: one check per threshold
/// and mission it applies to (a mission's own limit replaces the general
/// one of the same result and kind). Returns the count (at most max).
RC_API int rc_thresholds_check(const rc_thresholds *t, const rc_result_set *base, const rc_result_set *variant,
                               rc_check *out, int max);


RC_END_DECLS

#endif
