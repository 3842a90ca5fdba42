/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The page of a model fit to a rig test (fit_report.c). */
#ifndef RC_OUTPUT_FIT_REPORT_H
#define RC_OUTPUT_FIT_REPORT_H

#include "ridecomfort/fit.h"
#include "plot.h"

/// Before/after overlays of the saddle FRFs and the weighted residuals
/// (4 × 2 panels, `width` points wide). Errors: NULL.
rc_figure *rc_fit_figure(const rc_fit_result *r, double width);
/// DIR/fit-report.pdf (one A4 page) and DIR/figures/fit-frf.{pdf,svg,png,csv};
/// date YYYY-MM-DD. Returns 0 or -1.
int rc_fit_report_write(const rc_fit_result *r, const char *test_name, const char *vehicle_name, const char *date,
                        const char *dir, double dpi);

#endif
