/* SPDX-License-Identifier: GPL-3.0-or-later */
/* FRFs from CSV, in the layout `analyze` writes as frf.csv: a header line
 * `frequency_hz,<output>_<front|rear>_re [unit],<output>_<front|rear>_im [unit],...`
 * (or `_mag [unit]` and `_phase_deg [deg]`), optionally
 * `<output>_<front|rear>_coherence`, then one row per frequency. Units:
 * (m/s^2)/m for accelerations, N/m for tyre loads. */
#include "rig_read.h"

#include <complex.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_COLS 256

typedef enum { PART_RE, PART_IM, PART_MAG, PART_PHASE, PART_COH } col_part;

typedef struct {
    char name[80];
    int pad;
    col_part part;
    int rec;           /* index in the output list */
} column;

static const char *strip(char *s)
{
    while (*s == ' ' || *s == '"') s++;
    size_t l = strlen(s);
    while (l > 0 && (s[l - 1] == ' ' || s[l - 1] == '"')) s[--l] = 0;
    return s;
}

static int split_commas(char *line, char **f, int max)
{
    int n = 0;
    char *p = line;
    while (n < max) {
        f[n++] = p;
        char *c = strchr(p, ',');
        if (!c) break;
        *c = 0;
        p = c + 1;
    }
    return n;
}

/* "<output>_<front|rear>_<part> [unit]" into a column; an error otherwise. */
static bool parse_header(rc_loader *L, const char *file, int col, const char *h, column *c)
{
    char name[160], unit[64] = "";
    const char *br = strchr(h, '[');
    if (br) {
        snprintf(name, sizeof name, "%.*s", (int)(br - h), h);
        const char *e = strchr(br, ']');
        snprintf(unit, sizeof unit, "%.*s", e ? (int)(e - br - 1) : (int)strlen(br + 1), br + 1);
    } else snprintf(name, sizeof name, "%s", h);
    size_t l = strlen(name);
    while (l > 0 && name[l - 1] == ' ') name[--l] = 0;
    static const struct { const char *suffix; col_part part; } parts[] = {
        { "_re", PART_RE }, { "_im", PART_IM }, { "_mag", PART_MAG }, { "_phase_deg", PART_PHASE },
        { "_coherence", PART_COH },
    };
    rc_node m = rc_file_mark(file, 1, col);
    for (size_t k = 0; k < sizeof parts / sizeof *parts; k++) {
        size_t sl = strlen(parts[k].suffix);
        if (l <= sl || strcmp(name + l - sl, parts[k].suffix)) continue;
        name[l - sl] = 0;
        size_t nl = strlen(name);
        int pad = nl > 6 && !strcmp(name + nl - 6, "_front") ? 0 : nl > 5 && !strcmp(name + nl - 5, "_rear") ? 1 : -1;
        if (pad < 0) break;
        name[nl - (pad ? 5 : 6)] = 0;
        if (!name[0] || strlen(name) >= sizeof c->name) break;
        bool load = !strcmp(name, "front_tyre_load") || !strcmp(name, "rear_tyre_load");
        const char *want = parts[k].part == PART_PHASE ? "deg" : parts[k].part == PART_COH ? "" : load ? "N/m" : "(m/s^2)/m";
        if (strcmp(unit, want) && !(parts[k].part == PART_COH && !strcmp(unit, "1"))) {
            rc_err(L, &m, "CSV header: %s: expected the unit [%s], found [%s]", h, want, unit);
            return false;
        }
        snprintf(c->name, sizeof c->name, "%s", name);
        c->pad = pad;
        c->part = parts[k].part;
        return true;
    }
    rc_err(L, &m, "CSV header: expected <output>_<front|rear>_<re|im|mag|phase_deg|coherence> [unit], found '%s'", h);
    return false;
}

/* The record of (name, pad) for FRFs or coherence, created when missing. */
static int record_of(rc_fn_list *out, const char *file, const char *name, int pad, bool coh)
{
    for (int i = 0; i < out->n; i++)
        if (out->rec[i].pad == pad && out->rec[i].coherence == coh && !strcmp(out->rec[i].name, name)) return i;
    rc_fn_record *r = rc_fn_list_add(out);
    if (!r) return -1;
    r->file = file;
    r->line = 1;
    snprintf(r->name, sizeof r->name, "%s", name);
    r->pad = pad;
    r->coherence = coh;
    bool load = !strcmp(name, "front_tyre_load") || !strcmp(name, "rear_tyre_load");
    r->num = (rc_qty){ coh ? RC_QTY_NONE : load ? RC_QTY_FORCE : RC_QTY_MOTION, load ? 0 : 2, 1 };
    r->den = (rc_qty){ coh ? RC_QTY_NONE : RC_QTY_MOTION, 0, 1 };
    return out->n - 1;
}

/* Each FRF needs both parts of one form. */
static void check_pairs(rc_loader *L, const char *file, const column *c, int nc)
{
    for (int i = 0; i < nc; i++) {
        if (c[i].part == PART_COH || c[i].part == PART_IM || c[i].part == PART_PHASE) continue;
        col_part mate = c[i].part == PART_RE ? PART_IM : PART_PHASE;
        int found = 0, other = 0;
        for (int j = 0; j < nc; j++) {
            if (c[j].rec != c[i].rec) continue;
            if (c[j].part == mate) found++;
            if (c[j].part != c[i].part && c[j].part != mate && c[j].part != PART_COH) other++;
        }
        rc_node m = rc_file_mark(file, 1, 1);
        if (found != 1 || other)
            rc_err(L, &m, "CSV header: %s_%s: expected one %s column beside %s, found %d%s", c[i].name,
                   c[i].pad ? "rear" : "front", mate == PART_IM ? "_im" : "_phase_deg", c[i].part == PART_RE ? "_re" : "_mag",
                   found, other ? " and columns of the other form" : "");
    }
    for (int i = 0; i < nc; i++)
        if (c[i].part == PART_IM || c[i].part == PART_PHASE) {
            int found = 0;
            for (int j = 0; j < nc; j++) found += c[j].rec == c[i].rec && (c[j].part == PART_RE || c[j].part == PART_MAG);
            if (!found) {
                rc_node m = rc_file_mark(file, 1, 1);
                rc_err(L, &m, "CSV header: %s_%s: expected a %s column, found none", c[i].name, c[i].pad ? "rear" : "front",
                       c[i].part == PART_IM ? "_re" : "_mag");
            }
        }
}

static bool grow(rc_fn_record *r, int cap)
{
    double *x = realloc(r->x, (size_t)cap * sizeof *x);
    if (x) r->x = x;
    double complex *y = realloc(r->y, (size_t)cap * sizeof *y);
    if (y) r->y = y;
    return x && y;
}

/* The header row: frequency_hz first, then FRF columns, each once and in
 * complete pairs; *nc set to the number of columns. False after an error. */
static bool read_header_row(rc_loader *L, const char *file, const char *line, char **fld, int nf, column *c,
                            rc_fn_list *out, int *nc)
{
    if (nf > MAX_COLS) { rc_node m = rc_file_mark(file, 1, 1); rc_err(L, &m, "CSV header: expected at most %d columns", MAX_COLS); return false; }
    const char *h0 = strip(fld[0]);
    if (strcmp(h0, "frequency_hz") && strcmp(h0, "frequency_hz [Hz]")) {
        rc_node m = rc_file_mark(file, 1, 1);
        rc_err(L, &m, "CSV header: expected frequency_hz as the first column, found '%s'", h0);
        return false;
    }
    *nc = nf;
    for (int k = 1; k < nf; k++) {
        if (!parse_header(L, file, (int)(fld[k] - line) + 1, strip(fld[k]), &c[k])) continue;
        c[k].rec = record_of(out, file, c[k].name, c[k].pad, c[k].part == PART_COH);
        if (c[k].rec < 0) { rc_nomem(L); break; }
        for (int j = 1; j < k; j++)
            if (c[j].rec == c[k].rec && c[j].part == c[k].part) {
                rc_node m = rc_file_mark(file, 1, (int)(fld[k] - line) + 1);
                rc_err(L, &m, "CSV header: expected each column once, found %s twice", fld[k]);
            }
    }
    if (*nc < 3) { rc_node m = rc_file_mark(file, 1, 1); rc_err(L, &m, "CSV header: expected frequency_hz and FRF columns, found %d column(s)", *nc); }
    if (L->nomem) return false;
    if (!L->errors) check_pairs(L, file, c + 1, *nc - 1);
    return !L->errors;
}

/* The numbers of a data row into v, the frequency above prev; false after an error. */
static bool read_row_numbers(rc_loader *L, const char *file, int ln, const char *line, char **fld, int nf, double prev,
                             double *v)
{
    for (int k = 0; k < nf; k++) {
        char *end;
        errno = 0;
        v[k] = strtod(fld[k], &end);
        while (*end == ' ') end++;
        if (end == fld[k] || *end || errno || !isfinite(v[k])) {
            rc_node m = rc_file_mark(file, ln, (int)(fld[k] - line) + 1);
            rc_err(L, &m, "CSV row: expected a finite number, found '%s'", fld[k]);
            return false;
        }
    }
    if (!(v[0] > prev) || v[0] < 0) {
        rc_node m = rc_file_mark(file, ln, 1);
        rc_err(L, &m, "CSV row: expected increasing non-negative frequencies, found %g Hz after %g Hz", v[0], prev);
        return false;
    }
    return true;
}

/* Row `row` of every record from the row's numbers: real and imaginary parts
 * summed, coherences checked, magnitude and phase once both are known. */
static bool store_row(rc_loader *L, const char *file, int ln, const char *line, char **fld, int nf, const column *c,
                      const double *v, rc_fn_list *out, int row)
{
    bool ok = true;
    for (int i = 0; i < out->n; i++) { out->rec[i].x[row] = v[0]; out->rec[i].y[row] = 0; }
    for (int k = 1; k < nf && ok; k++) {
        rc_fn_record *r = &out->rec[c[k].rec];
        double complex *y = &r->y[row];
        switch (c[k].part) {
        case PART_RE: *y += v[k]; break;
        case PART_IM: *y += I * v[k]; break;
        case PART_COH:
            *y = v[k];
            if (!(v[k] >= 0 && v[k] <= 1 + 1e-6)) {
                rc_node m = rc_file_mark(file, ln, (int)(fld[k] - line) + 1);
                rc_err(L, &m, "CSV row: expected a coherence in [0, 1], found %g", v[k]);
                ok = false;
            }
            break;
        default: break;
        }
    }
    for (int k = 1; k < nf && ok; k++) {
        if (c[k].part != PART_MAG) continue;
        double ph = 0;
        for (int j = 1; j < nf; j++)
            if (c[j].rec == c[k].rec && c[j].part == PART_PHASE) ph = v[j];
        if (v[k] < 0) {
            rc_node m = rc_file_mark(file, ln, (int)(fld[k] - line) + 1);
            rc_err(L, &m, "CSV row: expected a non-negative magnitude, found %g", v[k]);
            ok = false;
        }
        out->rec[c[k].rec].y[row] = v[k] * cexp(I * ph * M_PI / 180);
    }
    return ok;
}

static void read_file(rc_loader *L, const char *path, rc_fn_list *out);

/* The file's records are read on their own (a CSV's columns are matched
 * within the file) and appended to out: a test may have several CSV files,
 * each with its own frequency axis. */
void rc_frf_csv_read(rc_loader *L, const char *path, rc_fn_list *out)
{
    rc_fn_list mine = { 0 };
    read_file(L, path, &mine);
    int i = 0;
    for (; i < mine.n; i++) {
        rc_fn_record *r = rc_fn_list_add(out);
        if (!r) { rc_nomem(L); break; }
        *r = mine.rec[i];
    }
    for (int k = 0; k < i; k++) { mine.rec[k].x = NULL; mine.rec[k].y = NULL; } /* moved to out */
    rc_fn_list_free(&mine);
}

static void read_file(rc_loader *L, const char *path, rc_fn_list *out)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        rc_err(L, NULL, "%s: expected a readable CSV file, found %s", path, strerror(errno));
        return;
    }
    const char *file = rc_intern_file(L, path);
    char line[65536];
    column *c = calloc(MAX_COLS, sizeof *c);
    if (!c) rc_nomem(L);
    int nc = 0, ln = 0, rows = 0, cap = 0;
    double prev = -1;
    while (c && fgets(line, sizeof line, f)) {
        ln++;
        line[strcspn(line, "\r\n")] = 0;
        char *fld[MAX_COLS + 1];
        int nf = split_commas(line, fld, MAX_COLS + 1);
        if (ln == 1) {
            if (!read_header_row(L, file, line, fld, nf, c, out, &nc)) break;
            continue;
        }
        if (!line[0]) continue;
        if (nf != nc) {
            rc_node m = rc_file_mark(file, ln, 1);
            rc_err(L, &m, "CSV row: expected %d fields as the header, found %d", nc, nf);
            break;
        }
        double v[MAX_COLS];
        if (!read_row_numbers(L, file, ln, line, fld, nf, prev, v)) break;
        prev = v[0];
        if (rows == cap) {
            bool ok = true;
            cap = cap ? 2 * cap : 512;
            for (int i = 0; i < out->n; i++)
                if (!grow(&out->rec[i], cap)) { rc_nomem(L); ok = false; }
            if (!ok) break;
        }
        if (!store_row(L, file, ln, line, fld, nf, c, v, out, rows)) break;
        rows++;
    }
    fclose(f);
    free(c);
    if (!L->errors && !L->nomem && rows < 2) {
        rc_node m = rc_file_mark(file, ln > 0 ? ln : 1, 1);
        rc_err(L, &m, "CSV: expected a header and at least 2 rows, found %d row(s)", rows);
    }
    for (int i = 0; i < out->n; i++) out->rec[i].n = rows;
}
