/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sweep results: DIR/sweep.csv streamed row by row, DIR/shard.json for a
 * shard, and from a complete sweep.csv the summary DIR/sweep.json and the
 * figures, so that a single run and a merge of shards write the same bytes. */
#ifndef RC_SWEEP_IO_H
#define RC_SWEEP_IO_H

#include <stdio.h>
#include "ridecomfort/study.h"

#define RC_SWEEP_MAX_INPUTS 32

/// What identifies a sweep: its inputs (by content), parameters and options.
typedef struct {
    char tool[64];
    char vehicle[1024];                 /* as given */
    int n_inputs;                       /* the vehicle file and the files it extends */
    char input[RC_SWEEP_MAX_INPUTS][1024];
    char input_hash[RC_SWEEP_MAX_INPUTS][17];
    int n_missions;
    char mission[RC_STUDY_MAX_MISSIONS][64];
    char mission_file[RC_STUDY_MAX_MISSIONS][1024];
    char mission_hash[RC_STUDY_MAX_MISSIONS][17];
    char mission_log[RC_STUDY_MAX_MISSIONS][1024];     /* its CSV speed log, "" for none */
    char mission_log_hash[RC_STUDY_MAX_MISSIONS][17];
    double frf_speed, fmax, df;         /* m/s, Hz, Hz */
    int n_axes;
    char path[RC_STUDY_MAX_AXES][RC_MAX_PATH_LEN];
    char unit[RC_STUDY_MAX_AXES][32];   /* the key's SI unit (rc_vehicle_source_unit) */
    int n[RC_STUDY_MAX_AXES];
    double *values[RC_STUDY_MAX_AXES];  /* owned */
    bool has_ref[RC_STUDY_MAX_AXES];
    double ref[RC_STUDY_MAX_AXES];      /* the base vehicle's value */
    long designs;
    char id[17];                        /* FNV-1a 64 of all of the above but file names */
} rc_sweep_meta;

/// FNV-1a 64 of a file's bytes as 16 hex digits; -1 when unreadable.
int rc_sweep_hash_file(const char *path, char out[17]);
/// Fill m->id from the rest of m.
void rc_sweep_meta_identify(rc_sweep_meta *m);
/// Free the values.
void rc_sweep_meta_clear(rc_sweep_meta *m);
/// The "sweep" object as JSON text, one item per line (malloc'd; NULL: no memory).
char *rc_sweep_meta_text(const rc_sweep_meta *m);
/// Read a meta back from that text; 0 or -1.
int rc_sweep_meta_parse(const char *text, rc_sweep_meta *m);

/// "suspension.front.damping [N s/m]": the column of parameter a (CSV, figures).
void rc_sweep_axis_label(const rc_sweep_meta *m, int a, char *out, size_t n);
/// The header line of sweep.csv.
void rc_sweep_csv_header(FILE *f, const rc_sweep_meta *m);
/// One row: design i with parameter values x[] and its result.
void rc_sweep_csv_row(FILE *f, const rc_sweep_meta *m, long i, const double *x, const rc_study_result *r);

/// DIR/shard.json: shard k of n holding designs [first, first + count). 0 or -1.
int rc_sweep_write_shard(const char *dir, const char *meta_text, int k, int n, long first, long count);
/// A shard.json read back: 0, or -1 with why.
int rc_sweep_read_shard(const char *path, char **meta_text, int *k, int *n, long *first, long *count,
                        char *why, size_t nwhy);

/// From the complete CSV at csv_path: DIR/sweep.json and DIR/figures/ (date
/// for the PDF metadata), the figures on up to `jobs` threads (the same
/// bytes for any count). 0 or -1 with why.
/// Start what the figures need first (Fontconfig's set-up, rc_text_prepare_start)
/// on a thread of its own, to overlap other work; rc_sweep_finish waits for
/// it before its figures, rc_sweep_figures_prepared at the latest (both from
/// the thread that started it).
void rc_sweep_figures_prepare(void);
void rc_sweep_figures_prepared(void);
int rc_sweep_finish(const char *dir, const char *csv_path, const char *meta_text, const rc_sweep_meta *m,
                    const char *date, int jobs, char *why, size_t nwhy);

/// The figures of a sweep evaluated in memory (a report's sweep figure), from
/// the same code as those of rc_sweep_finish.
typedef struct rc_sweep_plot rc_sweep_plot;
/// For the sweep m (borrowed, must outlive it); NULL: no memory.
rc_sweep_plot *rc_sweep_plot_create(const rc_sweep_meta *m);
/// Design i (in design order) with parameter values x[] and its result.
void rc_sweep_plot_add(rc_sweep_plot *p, long i, const double *x, const rc_study_result *r);
/// The figure `name`, w points wide: I0 of every mission against one varied
/// parameter, or mission k's I0 map (small multiples over a third); NULL
/// when no parameter varies or no memory.
struct rc_figure *rc_sweep_plot_figure(const rc_sweep_plot *p, int k, const char *name, double w);
/// Free; accepts NULL.
void rc_sweep_plot_destroy(rc_sweep_plot *p);

#endif
