/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Atomic output files: written under a temporary name in the target
 * directory and renamed into place when complete. */
#ifndef RC_OUTPUT_H
#define RC_OUTPUT_H

#include <stdio.h>

typedef struct {
    FILE *f;
    char tmp[4096];
    char path[4096];
} rc_outfile;

/// Create directory `dir` and its parents if missing; 0 on success.
int rc_out_mkdirs(const char *dir);
/// Open DIR/NAME for writing through a temporary file; 0 on success.
int rc_out_open(rc_outfile *o, const char *dir, const char *name);
/// Flush, close and rename into place; 0 on success (on failure the
/// temporary file is removed).
int rc_out_commit(rc_outfile *o);
/// Close and remove the temporary file.
void rc_out_abort(rc_outfile *o);

#endif
