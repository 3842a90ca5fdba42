/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Minimal streaming JSON writer with deterministic number formatting. */
#ifndef RC_JSON_H
#define RC_JSON_H

#include <stdbool.h>
#include <stdio.h>

#define RC_JSON_DEPTH 32

typedef struct {
    FILE *f;
    int depth;
    bool has_items[RC_JSON_DEPTH];
    bool inline_[RC_JSON_DEPTH];  /* container written on one line */
    bool after_key;
} rc_json;

void rc_json_init(rc_json *j, FILE *f);
void rc_json_begin_object(rc_json *j);
void rc_json_end_object(rc_json *j);
/// Arrays with `one_line` print their items on one line (vectors, matrix rows).
void rc_json_begin_array(rc_json *j, bool one_line);
void rc_json_end_array(rc_json *j);
void rc_json_key(rc_json *j, const char *key);
/// Finite numbers with 15 significant digits; non-finite ones as null.
void rc_json_number(rc_json *j, double x);
void rc_json_string(rc_json *j, const char *s);
void rc_json_bool(rc_json *j, bool b);
/// Write a row-major rows×cols matrix as nested row arrays.
void rc_json_matrix(rc_json *j, const double *a, int rows, int cols);
/// Finish the document with a newline.
void rc_json_finish(rc_json *j);

#endif
