/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "json.h"

#include <math.h>
#include <string.h>

void rc_json_init(rc_json *j, FILE *f)
{
    memset(j, 0, sizeof *j);
    j->f = f;
}

static void newline(rc_json *j)
{
    fputc('\n', j->f);
    for (int i = 0; i < j->depth; i++) fputs("  ", j->f);
}

/* Separator and indentation before a value or key. */
static void item(rc_json *j)
{
    if (j->after_key) { j->after_key = false; return; }
    if (j->depth == 0) return;
    if (j->has_items[j->depth]) fputc(',', j->f);
    if (j->inline_[j->depth]) { if (j->has_items[j->depth]) fputc(' ', j->f); }
    else newline(j);
    j->has_items[j->depth] = true;
}

static void open(rc_json *j, char c, bool one_line)
{
    item(j);
    fputc(c, j->f);
    j->depth++;
    j->has_items[j->depth] = false;
    j->inline_[j->depth] = one_line || (j->depth > 1 && j->inline_[j->depth - 1]);
}

static void close_(rc_json *j, char c)
{
    bool had = j->has_items[j->depth], inl = j->inline_[j->depth];
    j->depth--;
    if (had && !inl) newline(j);
    fputc(c, j->f);
}

void rc_json_begin_object(rc_json *j) { open(j, '{', false); }
void rc_json_end_object(rc_json *j) { close_(j, '}'); }
void rc_json_begin_array(rc_json *j, bool one_line) { open(j, '[', one_line); }
void rc_json_end_array(rc_json *j) { close_(j, ']'); }

void rc_json_string(rc_json *j, const char *s)
{
    item(j);
    fputc('"', j->f);
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        if (*p == '"' || *p == '\\') fprintf(j->f, "\\%c", *p);
        else if (*p < 0x20) fprintf(j->f, "\\u%04x", *p);
        else fputc(*p, j->f);
    }
    fputc('"', j->f);
}

void rc_json_key(rc_json *j, const char *key)
{
    rc_json_string(j, key);
    fputs(": ", j->f);
    j->after_key = true;
}

void rc_json_number(rc_json *j, double x)
{
    item(j);
    if (!isfinite(x)) { fputs("null", j->f); return; }
    if (x == 0) x = 0; /* no "-0" */
    fprintf(j->f, "%.15g", x);
}

void rc_json_bool(rc_json *j, bool b)
{
    item(j);
    fputs(b ? "true" : "false", j->f);
}

void rc_json_matrix(rc_json *j, const double *a, int rows, int cols)
{
    rc_json_begin_array(j, false);
    for (int r = 0; r < rows; r++) {
        rc_json_begin_array(j, true);
        for (int c = 0; c < cols; c++) rc_json_number(j, a[r * cols + c]);
        rc_json_end_array(j);
    }
    rc_json_end_array(j);
}

void rc_json_finish(rc_json *j) { fputc('\n', j->f); }
