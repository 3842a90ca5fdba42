/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The comparison of variants against a base design (ridecomfort compare):
 * comparison.pdf (comparison.c), comparison.json, comparison.csv,
 * summary.md and junit.xml (comparison_io.c). */
#ifndef RC_COMPARISON_H
#define RC_COMPARISON_H

#include <stdbool.h>
#include <stddef.h>

#include "ridecomfort/compare.h"
#include "ridecomfort/vehicle.h"

#define RC_CMP_MAX_DIFF 256
#define RC_CMP_MAX_CHECKS 512

/// One design of a comparison, with what was found against the base.
typedef struct {
    const char *file;                  /* the vehicle file as given */
    const rc_vehicle *vehicle;
    rc_result_set set;
    size_t n_diff;                     /* keys that differ from the base (may exceed RC_CMP_MAX_DIFF) */
    rc_difference diff[RC_CMP_MAX_DIFF];
    int n_checks;
    rc_check checks[RC_CMP_MAX_CHECKS];
    int n_failed;
} rc_cmp_design;

/// Everything the comparison files are made from.
typedef struct {
    const rc_cmp_design *base;
    int n_variants;
    const rc_cmp_design *variants;     /* n_variants */
    const rc_thresholds *thresholds;   /* NULL: none given */
    const char *date;                  /* YYYY-MM-DD */
    double dpi;                        /* PNG figures */
} rc_comparison;

/// The stem of a file name ("vehicles/a.b.yaml" -> "a.b").
void rc_comparison_stem(const char *file, char *out, size_t n);
/// Failed checks over all variants.
int rc_comparison_failures(const rc_comparison *c);
/// Mission results (I0, ...) of a comparison in a fixed order, from the base; returns the count.
int rc_comparison_names(const rc_comparison *c, bool per_mission, char (*names)[RC_RESULT_NAME], int max);

/// comparison.json, comparison.csv, summary.md and junit.xml in dir, each
/// written atomically. 0 or -1 (why says which file).
int rc_comparison_write_files(const rc_comparison *c, const char *dir, char *why, size_t n);
/// comparison.pdf and its figures in dir/figures (PDF, SVG, PNG, CSV).
/// Errors: RC_ERR_IO (why says which file), RC_ERR_NOMEM.
rc_status rc_comparison_write_pdf(const rc_comparison *c, const char *dir, char *why, size_t n);

#endif
