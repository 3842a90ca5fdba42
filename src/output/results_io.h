/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RC_RESULTS_IO_H
#define RC_RESULTS_IO_H

#include <stdio.h>
#include "json.h"
#include "ridecomfort/analysis.h"

/// One mode as a JSON object; with_details adds energy shares and the shape.
void rc_results_json_mode(rc_json *j, const rc_mode *m, bool with_details);
/// results.json (schema in README.md).
void rc_results_write_json(FILE *f, const rc_vehicle *v, const rc_results *r);
/// One CSV per curve in dir, written atomically; 0 or -1.
int rc_results_write_csv(const char *dir, const rc_results *r);

#endif
