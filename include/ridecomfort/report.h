/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_REPORT_H
#define RIDECOMFORT_REPORT_H

#include <stddef.h>
#include "ridecomfort/analysis.h"
#include "ridecomfort/anim.h"
#include "ridecomfort/template.h"
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

/// Everything a report is made from.
typedef struct {
    const rc_vehicle *vehicle; ///< the vehicle reported on
    const char *vehicle_file;     ///< as given on the command line
    const rc_model *model;        ///< for trim tables and sensitivity maps
    const rc_template *tpl;   ///< sections of the report
    const rc_results *results; ///< the analysis results
    const char *date;             ///< YYYY-MM-DD, printed and written as the PDF dates
    double dpi;                   ///< PNG resolution of the figures
    bool animations;              ///< render the `animations` sections (else they are left out)
    rc_progress_fn progress;      ///< progress of the animations and pages, or NULL
    rc_note_fn note;              ///< notes (a template section naming a mission not in the run), or NULL
    void *user;                   ///< passed to progress and note
    int animation_frames;         ///< frames per mode loop (8-480), or 0 for rc_anim_defaults()'s 48
} rc_report_input;

/// A section that names missions not in the run shows those of them that are
/// (or, if none is, the run's first mission) and `note` is told so.
/// Write DIR/report.pdf and DIR/figures/<name>.{pdf,svg,png,csv}; with
/// animations, also DIR/modes/<mode>.gif and keyframe strips shown on a page.
/// Errors: RC_ERR_IO (why says which file), RC_ERR_NOMEM, or a numerical
/// status from a sensitivity map.
RC_API rc_status rc_report_write(const rc_report_input *in, const char *dir, char *why, size_t n);

RC_END_DECLS

#endif
