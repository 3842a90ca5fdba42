/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RC_INPUT_SPEED_LOG_H
#define RC_INPUT_SPEED_LOG_H

#include "ridecomfort/mission.h"
#include "yaml_tree.h"

/* Speeds in one log: 10 million (80 MB of doubles; a day of logging at 100 Hz
 * is 8.6 million). */
#define RC_SPEED_LOG_MAX 10000000

/// How a log's samples are timed: a time column (s, increasing), or a fixed
/// sample rate (Hz); neither: not timed (a histogram only).
typedef struct {
    const char *time_column;   /* NULL: none */
    double sample_rate;        /* Hz; 0: none */
} rc_speed_log_timing;

/// Read the CSV speed log `csv` (column `column`, or the only/first numeric one)
/// into an n_bins histogram density; errors are marked at node `at`. With a
/// timing (may be NULL), the times are checked and, when keep is not NULL,
/// the timed samples returned in *keep (t from 0).
void rc_read_speed_log(rc_loader *L, const rc_node *at, const char *csv, const char *column, int n_bins,
                       rc_speed_density *d, bool have_min, bool have_max, const rc_speed_log_timing *timing,
                       rc_speed_log *keep);

#endif
