/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Output: atomic files, and all-or-nothing output directories.
 *
 * A command's output directory DIR holds either the previous complete result
 * or the new complete one, never a mixture, whatever happens (an error, a full
 * disk, SIGINT/SIGTERM, kill -9, a power cut after the commit returned):
 *
 *   - rc_outdir_begin takes an exclusive lock, flock(LOCK_EX | LOCK_NB) on
 *     PARENT/.NAME.lock (kept; it is not a temporary file), so a second run on
 *     the same DIR fails at once with a clear message; it removes what a
 *     killed run left (PARENT/.NAME.staging-*) and creates a fresh staging
 *     directory PARENT/.NAME.staging-XXXXXX beside DIR (same file system).
 *   - The command writes everything into rc_outdir_path(o) (rc_out_open /
 *     rc_out_commit for each file: temporary name, rename; no fsync per file
 *     below the staging tree, which is synced as a whole).
 *   - rc_outdir_sync fsyncs every file and directory of the staging tree
 *     (interruptible: the signal guard still removes the tree);
 *     rc_outdir_commit does it if it was not done, then swaps it in with one
 *     renameat2(RENAME_EXCHANGE) (Linux 3.15; where the file system refuses
 *     it: rename DIR away, rename staging in, the old one kept until then),
 *     fsyncs PARENT, removes the previous result (now under the staging name)
 *     records DIR's device and inode in the lock file and releases the lock.
 *     A DIR that exists and is neither empty nor the one the lock file names
 *     (a previous result) is never replaced (an error instead).
 *   - rc_outdir_abort (any error, out of memory) removes the staging tree and
 *     releases the lock; DIR is untouched. rc_outdir_abort_signal_safe does the
 *     same with system calls only, for a signal handler.
 *
 * For authors of other subcommands (sweep, compare, simulate, fit, ...):
 *
 *     rc_outdir *od;
 *     char why[600];
 *     if (rc_outdir_begin(dir, &od, why, sizeof why) != RC_OK) { print why; return RC_EXIT_FAIL; }
 *     rc_cli_guard_outdir(od);                 // removes staging on SIGINT/SIGTERM
 *     st = write_everything(rc_outdir_path(od), ...);   // files and subdirectories
 *     if (st == RC_OK) st = rc_outdir_commit(od, why, sizeof why);   // frees od
 *     else rc_outdir_abort(od);                                      // frees od
 *     rc_cli_guard_outdir(NULL);
 *
 * Validate inputs and compute before rc_outdir_begin where you can: an input
 * error then leaves no trace at all. Never write into DIR itself. */
#ifndef RC_OUTPUT_H
#define RC_OUTPUT_H

#include <stddef.h>
#include <stdio.h>

#include "ridecomfort/status.h"

typedef struct {
    FILE *f;
    char tmp[4096];
    char path[4096];
} rc_outfile;

/// Create directory `dir` and its parents if missing; 0 on success.
int rc_out_mkdirs(const char *dir);
/// Open DIR/NAME for writing through a temporary file; 0 on success.
int rc_out_open(rc_outfile *o, const char *dir, const char *name);
/// Flush, fsync, close and rename into place; 0 on success (on failure the
/// temporary file is removed).
int rc_out_commit(rc_outfile *o);
/// Close and remove the temporary file.
void rc_out_abort(rc_outfile *o);
/// The system's reason for the last rc_out_* failure in this thread
/// ("No space left on device"), or "" when none was recorded.
const char *rc_out_last_error(void);
/// Record an allocation failure of a writer as the last error ("out of
/// memory"); returns -1.
int rc_out_nomem(void);
/// The status of the last rc_out_* failure in this thread: RC_ERR_NOMEM when it
/// was an allocation failure, else RC_ERR_IO.
rc_status rc_out_last_status(void);

typedef struct rc_outdir rc_outdir;

/// Lock DIR, clear a killed run's leftovers and create the staging directory.
/// RC_ERR_IO with `why` (size n) naming the path and the system's reason, or
/// that another run holds the lock; RC_ERR_NOMEM.
rc_status rc_outdir_begin(const char *dir, rc_outdir **out, char *why, size_t n);
/// The staging directory to write into (borrowed, valid until commit/abort).
const char *rc_outdir_path(const rc_outdir *o);
/// Make the staging tree durable (fsync of every file and directory), before
/// rc_outdir_commit, while a signal may still remove it; RC_ERR_IO with why.
rc_status rc_outdir_sync(rc_outdir *o, char *why, size_t n);
/// Make the staging tree durable and swap it in for DIR; frees o. On failure
/// (RC_ERR_IO, `why` with the reason) the staging tree is removed and DIR is
/// the previous result.
rc_status rc_outdir_commit(rc_outdir *o, char *why, size_t n);
/// Remove the staging tree and release the lock; frees o; accepts NULL.
void rc_outdir_abort(rc_outdir *o);
/// Remove the staging tree with system calls only (async-signal-safe; o is
/// not freed: the process is about to end).
void rc_outdir_abort_signal_safe(rc_outdir *o);

#endif
