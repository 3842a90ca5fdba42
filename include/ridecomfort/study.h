/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Design studies: a design is a base vehicle file plus `path = value`
 * overrides of any numeric key of the vehicle schema, validated by the same
 * rules (and did-you-mean) as the file itself. */
#ifndef RIDECOMFORT_STUDY_H
#define RIDECOMFORT_STUDY_H

#include <stdbool.h>
#include <stddef.h>
#include "ridecomfort/diag.h"
#include "ridecomfort/status.h"
#include "ridecomfort/mission.h"
#include "ridecomfort/vehicle.h"
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

#define RC_MAX_PATH_LEN 128

/// One override: the value (SI, the key's unit) at a vehicle-file key path
/// such as "suspension.front.damping", "bodies.rider.mass",
/// "geometry.swingarm_pivot[1]" or "suspension.rear.curve[2][1]".
/// Diagnostics about it carry origin:line:col (line 0: origin alone).
typedef struct {
    const char *path;     ///< borrowed
    double value;         ///< finite
    const char *origin;   ///< where it was written ("--set suspension.front.damping=800", a file), borrowed; NULL: "override"
    /// 1-based mark in origin, 0: none
    ///@{
    int line, col;
    ///@}
} rc_override;

/// A vehicle file read once (its `extends` merged), to which overrides are
/// applied before validation. Opaque; a const source is safe to share between threads.
typedef struct rc_vehicle_source rc_vehicle_source;

/// Read a vehicle file and validate it as rc_config_load_vehicle does.
/// Errors: RC_ERR_INPUT, RC_ERR_IO (every problem in *diags), RC_ERR_NOMEM.
RC_API rc_status rc_vehicle_source_load(const char *path, rc_vehicle_source **out, rc_diag_list *diags);
/// Free; accepts NULL.
RC_API void rc_vehicle_source_destroy(rc_vehicle_source *s);
/// Number of files read: the vehicle file, then each file it extends.
RC_API int rc_vehicle_source_n_files(const rc_vehicle_source *s);
/// File i as opened (borrowed).
RC_API const char *rc_vehicle_source_file(const rc_vehicle_source *s, int i);
/// The file's path as given to rc_vehicle_source_load (borrowed).
RC_API const char *rc_vehicle_source_path(const rc_vehicle_source *s);
/// The base vehicle with the n overrides applied (later ones win), validated
/// by the vehicle schema: an unknown key (with a did-you-mean), a key that is
/// not a number, an index out of range, a value outside the key's rule or a
/// combination the schema rejects is an error in *diags pointing at the
/// override. Errors: RC_ERR_INPUT, RC_ERR_NOMEM.
RC_API rc_status rc_vehicle_source_apply(const rc_vehicle_source *s, const rc_override *ov, int n,
                                         rc_vehicle *v, rc_diag_list *diags);
/// The value the file gives at a numeric key path: true and *value, or false
/// when the file leaves the key out (the schema's default applies) or the
/// path is not a number in the file.
RC_API bool rc_vehicle_source_value(const rc_vehicle_source *s, const char *path, double *value);

/// Where the value at a key path is written (after `extends`: in the file that
/// sets it): *file (borrowed, valid while s lives), 1-based *line and *col;
/// false when the files leave the key out.
RC_API bool rc_vehicle_source_mark(const rc_vehicle_source *s, const char *path, const char **file, int *line,
                                   int *col);
/// The SI unit of the numeric key at path as the schema describes it ("N s/m"
/// for suspension.front.damping, "m" for geometry.swingarm_pivot[1], "1" for a
/// dimensionless number) into unit (n bytes): true, or false when path is not
/// a numeric key of the vehicle schema.
RC_API bool rc_vehicle_source_unit(const rc_vehicle_source *s, const char *path, char *unit, size_t n);

/// Whether the vehicle schema checks the key at path against other keys
/// (geometry, wheel radii, the rear spring's mounts and stroke, spring
/// curves and free lengths): a grid validates such keys in every combination.
RC_API bool rc_vehicle_path_is_coupled(const char *path);

/// Read a vehicle file with overrides: rc_vehicle_source_load then _apply.
RC_API rc_status rc_config_load_vehicle_with(const char *path, const rc_override *ov, int n, rc_vehicle *v,
                                             rc_diag_list *diags);

/* ---- the design engine: one design = base + overrides ---- */

#define RC_STUDY_MAX_MISSIONS 16
#define RC_STUDY_MAX_AXES 16
#define RC_STUDY_MAX_VALUES 100000
/// Designs a grid may have unless the caller allows more (rc_study_grid_create).
#define RC_STUDY_MAX_DESIGNS 1000000L

/// Modes reported per design, in this order (rc_study_mode_name).
enum { RC_STUDY_BOUNCE, RC_STUDY_PITCH, RC_STUDY_FRONT_HOP, RC_STUDY_REAR_HOP, RC_STUDY_N_MODES };
/// The status of a design as a CSV token: "ok", "no_trim", "unstable", ...
RC_API const char *rc_study_status_name(rc_status st);
/// "bounce", "pitch", "front_hop", "rear_hop".
RC_API const char *rc_study_mode_name(int k);

/// What a study evaluates, as `analyze` does.
typedef struct {
    rc_grid grid;          ///< frequency grid: 0-20 Hz in 0.05 Hz steps
    double frf_speed;      ///< m/s, speed of the modal table (20, analyze --speed)
    int jobs;              ///< threads for the set-up (one mission's weights each), 1; the same bits for any
} rc_study_options;

/// Defaults: those of rc_analysis_defaults.
RC_API rc_study_options rc_study_defaults(void);

/// The indices of one mission for one design.
typedef struct {
    /// eq. 30-33: m/s^2, m/s^2/sqrt(m^3), as analyze
    ///@{
    double index_I, index_I0, index_Q, index_Q0;
    ///@}
    double adhesion[2];    ///< rms dynamic tyre load / static load, front, rear
} rc_study_mission;

/// Everything a sweep records about one design.
typedef struct {
    rc_status status;      ///< RC_OK, or the design's named failure (no trim, unstable vehicle, ...)
    char message[160];     ///< what failed and where; empty on success
    bool has_mode[RC_STUDY_N_MODES];   ///< the mode was found among the oscillating ones
    double mode_freq_hz[RC_STUDY_N_MODES];   ///< damped natural frequency at frf_speed, Hz
    double mode_damping[RC_STUDY_N_MODES];   ///< damping ratio
    rc_study_mission mission[RC_STUDY_MAX_MISSIONS]; ///< per-mission results
} rc_study_result;

/// A base vehicle, the missions and the options, with what every design
/// reuses (mission weights, the base's trims). Opaque, read-only once made.
typedef struct rc_study rc_study;

/// Prepare a study of the designs of `src` over the missions (copied).
/// Errors: RC_ERR_NO_TRIM and the other numerical failures of the base design
/// (why names them), RC_ERR_INPUT (too many missions), RC_ERR_NOMEM.
RC_API rc_status rc_study_create(const rc_vehicle_source *src, const rc_mission *missions, int n_missions,
                                 const rc_study_options *opt, rc_study **out, char *why, size_t n);
/// Free; accepts NULL.
RC_API void rc_study_destroy(rc_study *s);
/// Number of missions.
RC_API int rc_study_n_missions(const rc_study *s);
/// Mission k (borrowed).
RC_API const rc_mission *rc_study_mission_at(const rc_study *s, int k);
/// The base vehicle (borrowed).
RC_API const rc_vehicle *rc_study_base(const rc_study *s);

/// Scratch memory of one thread evaluating designs.
typedef struct rc_study_workspace rc_study_workspace;
RC_API rc_status rc_study_workspace_create(const rc_study *s, rc_study_workspace **out);
/// Free; accepts NULL.
RC_API void rc_study_workspace_destroy(rc_study_workspace *ws);

/// Evaluate a vehicle: trim, linearise, modes at frf_speed, FRFs and each
/// mission's indices at its mean speed. A numerical failure is the design's
/// result (res->status, res->message), not an error: returns RC_OK then.
/// Errors: RC_ERR_NOMEM.
RC_API rc_status rc_study_eval_vehicle(const rc_study *s, rc_study_workspace *ws, const rc_vehicle *v,
                                       rc_study_result *res);
/// Evaluate base + overrides (validated as rc_vehicle_source_apply).
/// Errors: RC_ERR_INPUT (diagnostics in *diags), RC_ERR_NOMEM.
RC_API rc_status rc_study_eval(const rc_study *s, rc_study_workspace *ws, const rc_override *ov, int n,
                               rc_study_result *res, rc_diag_list *diags);

/* ---- full factorial grids ---- */

/// One swept parameter: a path and its values (copied by rc_study_grid_create).
typedef struct {
    const char *path;         ///< vehicle parameter path
    int n;                 ///< 1 .. RC_STUDY_MAX_VALUES
    const double *values;  ///< n finite values, in the order swept
    const char *origin;    ///< where it was written, for diagnostics
    /// 1-based position in origin, 0: none
    ///@{
    int line, col;
    ///@}
} rc_study_axis;

/// Parse a swept parameter as a user writes it (`sweep --set`, a template's
/// `set:`): "PATH=LO:HI:N" (N evenly spaced values, both ends included; N = 1
/// needs LO = HI) or "PATH=v1,v2,..." (distinct values, in that order). The
/// path into path (np bytes), the values malloc'd into *values (*n of them;
/// the caller frees). Errors: RC_ERR_INPUT with why ("expected a range
/// LO:HI:N, found '500:1000'"), RC_ERR_NOMEM. The path is not checked here
/// (rc_study_grid_create does).
RC_API rc_status rc_study_axis_parse(const char *text, char *path, size_t np, double **values, int *n, char *why,
                                     size_t nwhy);

/// The designs of a full factorial grid, design i = (i_0, ..., i_{n-1}) with
/// the last axis varying fastest.
typedef struct rc_study_grid rc_study_grid;

/// Validate a grid: every value of every axis by the schema's rules, every
/// combination of the axes that enter rules across keys (geometry, mounts,
/// springs), at most RC_STUDY_MAX_DESIGNS designs unless allow_large.
/// Errors: RC_ERR_INPUT (diagnostics at the axes), RC_ERR_NOMEM.
RC_API rc_status rc_study_grid_create(const rc_study *s, const rc_vehicle_source *src, const rc_study_axis *axes,
                                      int n_axes, bool allow_large, rc_study_grid **out, rc_diag_list *diags);
/// Free; accepts NULL.
RC_API void rc_study_grid_destroy(rc_study_grid *g);
/// Number of designs (product of the axis sizes).
RC_API long rc_study_grid_size(const rc_study_grid *g);
/// Value of axis a in design i.
RC_API double rc_study_grid_value(const rc_study_grid *g, long i, int a);
/// Evaluate design i (thread-safe with one workspace per thread). Errors: RC_ERR_NOMEM.
RC_API rc_status rc_study_grid_eval(const rc_study_grid *g, rc_study_workspace *ws, long i, rc_study_result *res);

/// Designs [first, first + count) in order, on `jobs` threads (>= 1): row()
/// is called from the calling thread, in design order, for each; progress()
/// (may be NULL) after each block with the designs done so far. Results do
/// not depend on jobs. A non-zero return of row() stops the run with RC_ERR_IO.
/// Errors: RC_ERR_NOMEM, RC_ERR_IO.
RC_API rc_status rc_study_grid_run(const rc_study_grid *g, long first, long count, int jobs,
                                   int (*row)(void *user, long i, const rc_study_result *res),
                                   void (*progress)(void *user, long done, long total), void *user);
/// Shard k (1-based) of n: the contiguous designs [*first, *first + *count).
RC_API void rc_study_shard_range(long n_designs, int k, int n, long *first, long *count);


RC_END_DECLS

#endif
