/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RC_RESULTS_IO_H
#define RC_RESULTS_IO_H

#include <stdio.h>
#include "json.h"
#include "ridecomfort/analysis.h"

/// One mode as a JSON object; with_details adds energy shares and the shape.
void rc_results_json_mode(rc_json *j, const rc_mode *m, bool with_details);
/// Version of the layout of the JSON the tool writes: raised when a key changes
/// meaning or goes away (adding keys keeps it).
#define RC_RESULTS_SCHEMA_VERSION 1

/// "tool": "ridecomfort X.Y.Z", "schema_version": N: the first keys after the
/// subject of every JSON object the tool writes (results.json, modes --json, ...).
void rc_results_json_provenance(rc_json *j);
/// results.json (schema in README.md). 0, or -1 on allocation or write failure.
int rc_results_write_json(FILE *f, const rc_vehicle *v, const rc_results *r);
/// One CSV per curve in dir, written atomically; 0 or -1.
int rc_results_write_csv(const char *dir, const rc_results *r);

#endif
