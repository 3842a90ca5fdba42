/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The measurement-file readers behind the rig test description
 * (rig_schema.c): UFF dataset 58 (uff58.c) and CSV (frf_csv.c). */
#ifndef RC_INPUT_RIG_READ_H
#define RC_INPUT_RIG_READ_H

#include <stdbool.h>
#include "yaml_tree.h"

/* What a function's numerator or denominator measures. */
typedef enum { RC_QTY_MOTION, RC_QTY_FORCE, RC_QTY_NONE } rc_qty_kind;

typedef struct {
    rc_qty_kind kind;
    int order;       /* motion: 0 displacement, 1 velocity, 2 acceleration */
    double scale;    /* to SI (m, m/s, m/s^2, N) */
} rc_qty;

/* One function of a UFF file, or one channel of a CSV file. */
typedef struct {
    const char *file;        /* interned */
    int line;                /* record 6 (UFF) or the header (CSV) */
    int units_line;          /* record 9 (UFF) */
    int ftype;               /* UFF function type: 4 FRF, 5 transmissibility, 6/26 coherence */
    bool coherence;
    int resp_node, resp_dir; /* direction 1..6 with sign (UFF) */
    int ref_node, ref_dir;
    rc_qty num, den;
    int n;
    double *x;               /* n, Hz */
    double _Complex *y;      /* n */
    /* CSV: the output name and pad (0 front, 1 rear) */
    char name[80];
    int pad;
} rc_fn_record;

typedef struct {
    rc_fn_record *rec;
    int n, cap;
} rc_fn_list;

/// Read every dataset 58 (ASCII) and 58b (binary) of a UFF file, the units of
/// a dataset 164 applied to those after it (other datasets are skipped).
/// mag_phase: complex pairs are magnitude and phase in degrees; coh_type: a
/// further function type that holds coherence (0: only 6 and 26).
/// Errors are recorded in L (file:line:col).
void rc_uff58_read(rc_loader *L, const char *path, bool mag_phase, int coh_type, rc_fn_list *out);
/// Read an FRF CSV (the layout `analyze` writes as frf.csv).
void rc_frf_csv_read(rc_loader *L, const char *path, rc_fn_list *out);
/// Append an empty record (NULL when out of memory).
rc_fn_record *rc_fn_list_add(rc_fn_list *l);
/// Free every record; accepts an empty list.
void rc_fn_list_free(rc_fn_list *l);
/// A mark in a measurement file for rc_err.
rc_node rc_file_mark(const char *file, int line, int col);

#endif
