/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Universal File Format dataset 58, "Function at Nodal DOF", in its ASCII
 * form and its binary form 58b, and the units dataset 164.
 *
 * Follows the SDRC / I-DEAS universal dataset description of dataset 58
 * (Structural Dynamics Research Lab., University of Cincinnati, "Universal
 * Dataset Number 58", revision 30-Jun-1999,
 * https://www.ceas3.uc.edu/sdrluff/files/58.asc). A dataset sits between two
 * lines holding "-1" (columns 1-6) and starts with a line holding its number:
 *
 *   records 1-5   ID lines (80A1), free text
 *   record 6      Format(2(I5,I10),2(1X,10A1,I10,I4)): function type
 *                 (4 FRF, 5 transmissibility, 6 coherence, 26 multiple
 *                 coherence ...; an exporter's own coherence type may be
 *                 named in the test description), function id, version, load case, response
 *                 entity, node, direction (±1 X, ±2 Y, ±3 Z translations,
 *                 ±4..±6 rotations), reference entity, node, direction
 *   record 7      Format(3I10,3E13.5): ordinate data type (2 real single,
 *                 4 real double, 5 complex single, 6 complex double), number
 *                 of points, abscissa spacing (0 uneven, 1 even), abscissa
 *                 minimum, increment, z-axis value
 *   records 8-11  Format(I10,3I5,2(1X,20A1)): specific data type (0 unknown,
 *                 1 general, 8 displacement, 9 reaction force, 11 velocity,
 *                 12 acceleration, 13 excitation force, 18 frequency ...),
 *                 length, force and temperature unit exponents, axis label,
 *                 axis units label; for the abscissa (8), the ordinate
 *                 numerator (9), the ordinate denominator (10), the z axis (11)
 *   record 12     the data: even spacing y values (complex: re, im pairs),
 *                 uneven spacing x, y (x, re, im) groups; E13.5 for single
 *                 and E20.12 for double precision, 6 or 4 fields a line.
 *
 * Record 6 is read in its fixed columns, falling back to blank-separated
 * fields for writers that do not keep the columns; records 7 and 12 are read
 * as blank-separated numbers (their E formats always leave a blank); records
 * 8-11 in their fixed columns.
 *
 * Binary 58b (UC-SDRL's "Binary 58 universal file format", adopted by SDRC;
 * the same SDRL description pages, as quoted in pyuff's documentation of
 * dataset 58): the ID line is "    58b" followed by Format(I6,I6,I12,I12,
 * I6,I6,I12,I12): byte ordering (1 little endian, 2 big endian), floating
 * point format (1 DEC VMS, 2 IEEE 754, 3 IBM 5/370), number of ASCII lines
 * following (11: records 1-11 as above), number of bytes following them,
 * four unused zeros. Record 12 is those bytes right after the newline of
 * record 11, the values in the order of the ASCII record 12, each in the
 * binary form of the ordinate data type (single: 4-byte floats, double:
 * 8-byte, the uneven abscissa included), no line breaks; the closing "-1"
 * follows them at once (a line break before it is accepted). Only IEEE 754
 * is read (DEC VMS and IBM floats are refused). Line numbers after binary
 * data count every newline byte of the file, as an editor does.
 *
 * Units: dataset 164 ("Units", the same SDRL description pages, file
 * 164.asc): record 1 Format(I10,20A1,I10) units code, description,
 * temperature mode; record 2 Format(3D25.17) the length, force and
 * temperature factors, "to convert from universal file units to SI divide by
 * the appropriate factor"; record 3 the temperature offset. A dataset 164
 * applies to the datasets 58 after it. A quantity of record 9 or 10 is then
 * in file units of length^a force^b (the record's exponents a, b), divided
 * by length_factor^a force_factor^b to SI; its units label, when it names
 * one we know, must agree. Without a dataset 164 the label alone gives the
 * units (SI when blank); for specific data type 0 or 1 (unknown, general)
 * the label alone says what the quantity is. Our own reading of the
 * descriptions; pyuff (openmodal/pyuff) was consulted for how writers lay
 * out the records. */
#include "rig_read.h"

#include <complex.h>
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define LINE_MAX_UFF 512
/* the most blank-separated fields a line of LINE_MAX_UFF - 1 characters holds */
#define FIELDS_MAX_UFF (LINE_MAX_UFF / 2)

/* The file's bytes and its lines: text is a copy with every line end (LF,
 * CR LF) a NUL, line i starting at text + off[i]; raw keeps the bytes for
 * binary records. */
typedef struct {
    char *raw, *text;
    size_t size;
    size_t *off;
    int n;
} text_lines;

static const char *line_of(const text_lines *t, int i) { return t->text + t->off[i]; }

static void lines_free(text_lines *t)
{
    free(t->raw);
    free(t->text);
    free(t->off);
}

static bool lines_read(const char *path, text_lines *t, bool *nomem)
{
    memset(t, 0, sizeof *t);
    *nomem = false;
    FILE *f = fopen(path, "rb");
    if (!f) return false;
    size_t cap = 0;
    for (;;) {
        if (t->size == cap) {
            cap = cap ? 2 * cap : 65536;
            char *b = realloc(t->raw, cap + 1);
            if (!b) { *nomem = true; break; }
            t->raw = b;
        }
        size_t got = fread(t->raw + t->size, 1, cap - t->size, f);
        t->size += got;
        if (got == 0) break;
    }
    fclose(f);
    if (*nomem) return true;
    int lines = 1;
    for (size_t i = 0; i < t->size; i++) lines += t->raw[i] == '\n';
    t->text = malloc(t->size + 1);
    t->off = malloc((size_t)lines * sizeof *t->off);
    if (!t->text || !t->off) { *nomem = true; return true; }
    memcpy(t->text, t->raw, t->size);
    t->text[t->size] = 0;
    size_t start = 0;
    for (size_t i = 0; i <= t->size; i++) {
        if (i < t->size && t->raw[i] != '\n') continue;
        if (i == t->size && start == t->size) break; /* no empty line after the last newline */
        t->off[t->n++] = start;
        t->text[i] = 0;
        if (i > start && t->text[i - 1] == '\r') t->text[i - 1] = 0;
        start = i + 1;
    }
    return true;
}

/* The index of the line holding byte `pos`. */
static int line_at(const text_lines *t, size_t pos)
{
    int lo = 0, hi = t->n - 1;
    while (lo < hi) {
        int mid = (lo + hi + 1) / 2;
        if (t->off[mid] <= pos) lo = mid;
        else hi = mid - 1;
    }
    return lo;
}

/* The mark of byte `pos`: its line and column. */
static rc_node byte_mark(const char *file, const text_lines *t, size_t pos)
{
    int i = line_at(t, pos);
    return rc_file_mark(file, i + 1, (int)(pos - t->off[i]) + 1);
}

rc_node rc_file_mark(const char *file, int line, int col)
{
    rc_node n;
    memset(&n, 0, sizeof n);
    n.file = file;
    n.line = line;
    n.col = col > 0 ? col : 1;
    return n;
}

rc_fn_record *rc_fn_list_add(rc_fn_list *l)
{
    if (l->n == l->cap) {
        int cap = l->cap ? 2 * l->cap : 16;
        rc_fn_record *r = realloc(l->rec, (size_t)cap * sizeof *r);
        if (!r) return NULL;
        l->rec = r;
        l->cap = cap;
    }
    rc_fn_record *r = &l->rec[l->n++];
    memset(r, 0, sizeof *r);
    return r;
}

void rc_fn_list_free(rc_fn_list *l)
{
    for (int i = 0; i < l->n; i++) {
        free(l->rec[i].x);
        free(l->rec[i].y);
    }
    free(l->rec);
    memset(l, 0, sizeof *l);
}

static const char *trimmed(const char *s, char *buf, size_t n)
{
    while (*s == ' ' || *s == '\t') s++;
    snprintf(buf, n, "%s", s);
    size_t l = strlen(buf);
    while (l > 0 && (buf[l - 1] == ' ' || buf[l - 1] == '\t')) buf[--l] = 0;
    return buf;
}

static bool is_delim(const char *s)
{
    char b[LINE_MAX_UFF];
    return !strcmp(trimmed(s, b, sizeof b), "-1");
}

/* Columns [a, b) of s (0-based) as an integer; blank is 0. */
static bool fixed_int(const char *s, int a, int b, int *out)
{
    size_t l = strlen(s);
    char f[32] = "";
    if ((size_t)a < l) snprintf(f, sizeof f, "%.*s", b - a, s + a);
    char *p = f, *end;
    while (*p == ' ') p++;
    if (!*p) { *out = 0; return true; }
    errno = 0;
    long v = strtol(p, &end, 10);
    while (*end == ' ') end++;
    if (*end || errno || v < -2147483647L || v > 2147483647L) return false;
    *out = (int)v;
    return true;
}

/* Blank-separated tokens of s into tok (at most max); returns the count. */
static int split(char *s, char **tok, int max)
{
    int n = 0;
    for (char *p = strtok(s, " \t"); p && n < max; p = strtok(NULL, " \t")) tok[n++] = p;
    return n;
}

static bool parse_int(const char *s, int *out)
{
    char *end;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (end == s || *end || errno || v < -2147483647L || v > 2147483647L) return false;
    *out = (int)v;
    return true;
}

static bool parse_real(const char *s, double *out)
{
    char *end;
    errno = 0;
    /* Fortran writers may use D for the exponent */
    char b[64];
    snprintf(b, sizeof b, "%s", s);
    for (char *p = b; *p; p++) if (*p == 'D' || *p == 'd') *p = 'E';
    double v = strtod(b, &end);
    if (end == b || *end || !isfinite(v)) return false;
    *out = v;
    return true;
}

/* Record 6: DOF identification. */
static bool record6(rc_loader *L, const char *file, int ln, const char *s, rc_fn_record *r)
{
    int f[4], rn, rd, fn, fd;
    bool ok = fixed_int(s, 0, 5, &f[0]) && fixed_int(s, 5, 15, &f[1]) && fixed_int(s, 15, 20, &f[2])
           && fixed_int(s, 20, 30, &f[3]) && fixed_int(s, 41, 51, &rn) && fixed_int(s, 51, 55, &rd)
           && fixed_int(s, 66, 76, &fn) && fixed_int(s, 76, 80, &fd) && strlen(s) >= 55;
    if (!ok) {
        char b[LINE_MAX_UFF], *tok[16];
        snprintf(b, sizeof b, "%s", s);
        int n = split(b, tok, 16);
        ok = n == 10 && parse_int(tok[0], &f[0]) && parse_int(tok[1], &f[1]) && parse_int(tok[2], &f[2])
          && parse_int(tok[3], &f[3]) && parse_int(tok[5], &rn) && parse_int(tok[6], &rd)
          && parse_int(tok[8], &fn) && parse_int(tok[9], &fd);
    }
    if (!ok) {
        rc_node m = rc_file_mark(file, ln, 1);
        rc_err(L, &m, "UFF 58 record 6: expected function type, id, version, load case, response entity, node, "
               "direction, reference entity, node, direction (Format(2(I5,I10),2(1X,10A1,I10,I4))), found '%s'", s);
        return false;
    }
    r->ftype = f[0];
    r->resp_node = rn;
    r->resp_dir = rd;
    r->ref_node = fn;
    r->ref_dir = fd;
    return true;
}

/* One axis of records 8-11. */
typedef struct {
    int type;            /* specific data type */
    int exp_len, exp_force;
    char units[32];      /* the axis units label, trimmed */
} axis_info;

/* Records 8-11: specific data type, unit exponents and the units label. */
static bool axis_record(rc_loader *L, const char *file, int ln, const char *s, axis_info *a)
{
    int e3;
    if (!fixed_int(s, 0, 10, &a->type) || !fixed_int(s, 10, 15, &a->exp_len) || !fixed_int(s, 15, 20, &a->exp_force)
        || !fixed_int(s, 20, 25, &e3)) {
        rc_node m = rc_file_mark(file, ln, 1);
        rc_err(L, &m, "UFF 58 data characteristics: expected Format(I10,3I5,2(1X,20A1)), found '%s'", s);
        return false;
    }
    char b[LINE_MAX_UFF], u[32] = "";
    if (strlen(s) > 47) snprintf(u, sizeof u, "%.20s", s + 47);
    snprintf(a->units, sizeof a->units, "%s", trimmed(u, b, sizeof b));
    return true;
}

/* The units system of the last dataset 164. */
typedef struct {
    bool present;
    int line;              /* of its number */
    double length, force;  /* file units per SI unit */
} units164;

static void lower_nospace(const char *in, char *out, size_t n)
{
    size_t k = 0;
    for (; *in && k + 1 < n; in++)
        if (*in != ' ') out[k++] = (char)tolower((unsigned char)*in);
    out[k] = 0;
}

/* The quantity of specific data type `type` in `units`; false when not one we convert. */
static bool quantity_label(int type, const char *units, rc_qty *q)
{
    char u[32];
    lower_nospace(units, u, sizeof u);
    struct { int type; const char *units; rc_qty_kind kind; int order; double scale; } table[] = {
        { 8, "", RC_QTY_MOTION, 0, 1 }, { 8, "m", RC_QTY_MOTION, 0, 1 }, { 8, "mm", RC_QTY_MOTION, 0, 1e-3 },
        { 11, "", RC_QTY_MOTION, 1, 1 }, { 11, "m/s", RC_QTY_MOTION, 1, 1 }, { 11, "mm/s", RC_QTY_MOTION, 1, 1e-3 },
        { 12, "", RC_QTY_MOTION, 2, 1 }, { 12, "m/s^2", RC_QTY_MOTION, 2, 1 }, { 12, "m/s2", RC_QTY_MOTION, 2, 1 },
        { 12, "m/s**2", RC_QTY_MOTION, 2, 1 }, { 12, "mm/s^2", RC_QTY_MOTION, 2, 1e-3 },
        { 12, "g", RC_QTY_MOTION, 2, 9.80665 },
        { 9, "", RC_QTY_FORCE, 0, 1 }, { 9, "n", RC_QTY_FORCE, 0, 1 }, { 9, "kn", RC_QTY_FORCE, 0, 1e3 },
        { 13, "", RC_QTY_FORCE, 0, 1 }, { 13, "n", RC_QTY_FORCE, 0, 1 }, { 13, "kn", RC_QTY_FORCE, 0, 1e3 },
    };
    /* an unknown (0) or general (1) data type is read from its units label alone */
    bool by_label = (type == 0 || type == 1) && u[0];
    for (size_t i = 0; i < sizeof table / sizeof *table; i++)
        if ((table[i].type == type || (by_label && table[i].type != 13)) && !strcmp(table[i].units, u)) {
            q->kind = table[i].kind;
            q->order = table[i].order;
            q->scale = table[i].scale;
            return true;
        }
    return false;
}

static const char *type_name(int t)
{
    switch (t) {
    case 0: return "unknown"; case 1: return "general"; case 8: return "displacement";
    case 9: return "reaction force"; case 11: return "velocity"; case 12: return "acceleration";
    case 13: return "excitation force"; case 17: return "time"; case 18: return "frequency";
    default: return "other";
    }
}

/* The quantity of record 9 or 10 (`rec`) by its label and, after a dataset 164, its unit exponents and the
 * system's factors; false with an error. */
static bool quantity(rc_loader *L, const char *file, int ln, int rec, const axis_info *a, const units164 *u, rc_qty *q)
{
    rc_node m = rc_file_mark(file, ln, 1);
    if (!quantity_label(a->type, a->units, q)) {
        if (rec == 9)
            rc_err(L, &m, "UFF 58 record 9: expected an acceleration (m/s^2, mm/s^2, g), velocity (m/s, mm/s), displacement "
                   "(m, mm) or force (N, kN) numerator, found type %d (%s) in '%s'", a->type, type_name(a->type), a->units);
        else
            rc_err(L, &m, "UFF 58 record 10: expected a displacement (m, mm), velocity (m/s, mm/s), acceleration (m/s^2, "
                   "mm/s^2, g) or force (N, kN) denominator, found type %d (%s) in '%s'", a->type, type_name(a->type), a->units);
        return false;
    }
    if (!u->present) return true;
    bool force = q->kind == RC_QTY_FORCE, no_exp = a->exp_len == 0 && a->exp_force == 0;
    const char *what = force ? "a force" : "a motion";
    if (no_exp && a->units[0]) return true; /* the label says the units */
    if (!no_exp && (a->exp_len != !force || a->exp_force != force)) {
        rc_err(L, &m, "UFF 58 record %d: expected the unit exponents of %s (length %d, force %d), found length %d, force %d",
               rec, what, !force, force, a->exp_len, a->exp_force);
        return false;
    }
    double factor = force ? u->force : u->length, scale = 1 / factor;
    if (no_exp) {
        if (fabs(factor - 1) > 1e-12) {
            rc_err(L, &m, "UFF 58 record %d: expected a units label or the unit exponents of %s (the units of dataset 164 at "
                   "line %d are not SI: %s factor %g), found neither", rec, what, u->line, force ? "force" : "length", factor);
            return false;
        }
        return true;
    }
    if (a->units[0] && fabs(q->scale - scale) > 1e-9 * scale) {
        rc_err(L, &m, "UFF 58 record %d: expected a units label agreeing with dataset 164 at line %d (%s factor %g: x %g to "
               "SI), found '%s' (x %g to SI)", rec, u->line, force ? "force" : "length", factor, scale, a->units, q->scale);
        return false;
    }
    q->scale = scale;
    return true;
}

/* Record 12 values between lines [a, b): count them, then store. */
static bool data_values(rc_loader *L, const char *file, const text_lines *t, int a, int b, int r7_line,
                        int need, double *v)
{
    int k = 0;
    for (int i = a; i < b; i++) {
        char buf[LINE_MAX_UFF], *tok[FIELDS_MAX_UFF];
        snprintf(buf, sizeof buf, "%s", line_of(t, i));
        int n = split(buf, tok, FIELDS_MAX_UFF);
        for (int j = 0; j < n; j++) {
            double x;
            if (!parse_real(tok[j], &x)) {
                rc_node m = rc_file_mark(file, i + 1, (int)(tok[j] - buf) + 1);
                rc_err(L, &m, "UFF 58 record 12: expected a finite number, found '%s'", tok[j]);
                return false;
            }
            if (k < need) v[k] = x;
            k++;
        }
    }
    if (k != need) {
        rc_node m = rc_file_mark(file, k < need ? (b < t->n ? b + 1 : b) : r7_line, 1);
        rc_err(L, &m, "UFF 58 record 12: expected %d values for the points of record 7 (line %d), found %d", need, r7_line, k);
        return false;
    }
    return true;
}

/* Where value k of record 12 is: ASCII lines [a, b), or binary bytes from data_off of `size` each. */
typedef struct {
    const char *file;
    const text_lines *t;
    bool binary;
    int a, b;
    size_t data_off;
    int size;
} value_loc;

/* The line and column of value k of record 12. */
static rc_node value_mark(const value_loc *w, int k)
{
    if (w->binary) return byte_mark(w->file, w->t, w->data_off + (size_t)k * (size_t)w->size);
    int c = 0;
    for (int i = w->a; i < w->b; i++) {
        char buf[LINE_MAX_UFF], *tok[FIELDS_MAX_UFF];
        snprintf(buf, sizeof buf, "%s", line_of(w->t, i));
        int n = split(buf, tok, FIELDS_MAX_UFF);
        if (k < c + n) return rc_file_mark(w->file, i + 1, (int)(tok[k - c] - buf) + 1);
        c += n;
    }
    return rc_file_mark(w->file, w->a + 1, 1);
}

/* Records 6-11 of a dataset 58 read: the record's identification and units, and record 7. */
typedef struct {
    rc_fn_record r;
    int r7;            /* line of record 7 */
    int dtype, n, spacing, per;
    double xmin, dx;
    bool cplx;
    bool skip;         /* a function we do not read */
} header58;

static bool record7(rc_loader *L, const char *file, const text_lines *t, header58 *h)
{
    char buf[LINE_MAX_UFF], *tok[16];
    const char *s = line_of(t, h->r7 - 1);
    snprintf(buf, sizeof buf, "%s", s);
    int nt = split(buf, tok, 16);
    rc_node m = rc_file_mark(file, h->r7, 1);
    if (nt < 5 || !parse_int(tok[0], &h->dtype) || !parse_int(tok[1], &h->n) || !parse_int(tok[2], &h->spacing)
        || !parse_real(tok[3], &h->xmin) || !parse_real(tok[4], &h->dx)) {
        rc_err(L, &m, "UFF 58 record 7: expected ordinate data type, number of points, spacing, abscissa minimum "
               "and increment (Format(3I10,3E13.5)), found '%s'", s);
        return false;
    }
    if (h->dtype != 2 && h->dtype != 4 && h->dtype != 5 && h->dtype != 6) {
        rc_err(L, &m, "UFF 58 record 7: expected ordinate data type 2, 4 (real) or 5, 6 (complex), found %d", h->dtype);
        return false;
    }
    if (h->n < 2 || h->n > 1000000 || (h->spacing != 0 && h->spacing != 1)) {
        rc_err(L, &m, "UFF 58 record 7: expected 2 to 1000000 points and spacing 0 (uneven) or 1 (even), found %d points, spacing %d",
               h->n, h->spacing);
        return false;
    }
    if (h->spacing == 1 && !(h->dx > 0)) {
        rc_err(L, &m, "UFF 58 record 7: expected a positive abscissa increment (frequency increasing), found %g", h->dx);
        return false;
    }
    h->cplx = h->dtype == 5 || h->dtype == 6;
    h->per = (h->cplx ? 2 : 1) + (h->spacing == 0 ? 1 : 0);
    return true;
}

/* Records 6-11 of the dataset whose number is on line index `start`; false after an error. */
static bool header58_read(rc_loader *L, const char *file, const text_lines *t, int start, int coh_type, const units164 *u,
                          header58 *h)
{
    memset(h, 0, sizeof *h);
    rc_fn_record *r = &h->r;
    r->file = file;
    r->line = start + 7;
    h->r7 = start + 8;
    if (!record6(L, file, start + 7, line_of(t, start + 6), r) || !record7(L, file, t, h)) return false;
    axis_info ax, num, den;
    if (!axis_record(L, file, start + 9, line_of(t, start + 8), &ax) || !axis_record(L, file, start + 10, line_of(t, start + 9), &num)
        || !axis_record(L, file, start + 11, line_of(t, start + 10), &den))
        return false;
    char lu[32];
    lower_nospace(ax.units, lu, sizeof lu);
    if (!((ax.type == 18 || ax.type == 0 || ax.type == 1) && (!strcmp(lu, "hz") || (ax.type == 18 && !lu[0])))) {
        rc_node m = rc_file_mark(file, start + 9, 1);
        rc_err(L, &m, "UFF 58 record 8: expected a frequency abscissa in Hz (specific data type 18), found type %d (%s) in '%s'",
               ax.type, type_name(ax.type), ax.units);
        return false;
    }
    bool coherence = r->ftype == 6 || r->ftype == 26 || (coh_type > 0 && r->ftype == coh_type);
    if (!coherence && r->ftype != 4 && r->ftype != 5) { h->skip = true; return true; } /* not a function we read */
    r->coherence = coherence;
    r->units_line = start + 10;
    rc_node m = rc_file_mark(file, h->r7, 1);
    if (coherence) {
        if (h->cplx) {
            rc_err(L, &m, "UFF 58 record 7: expected real ordinates (type 2 or 4) for a coherence, found %d", h->dtype);
            return false;
        }
        r->num.kind = r->den.kind = RC_QTY_NONE;
        return true;
    }
    if (!h->cplx) {
        rc_err(L, &m, "UFF 58 record 7: expected complex ordinates (type 5 or 6) for an FRF, found %d", h->dtype);
        return false;
    }
    return quantity(L, file, start + 10, 9, &num, u, &r->num) && quantity(L, file, start + 11, 10, &den, u, &r->den);
}

/* The abscissa and ordinates from the n * per values of record 12, checked; the record joins `out`. */
static void finish58(rc_loader *L, header58 *h, const double *v, const value_loc *w, bool mag_phase, rc_fn_list *out)
{
    rc_fn_record r = h->r;
    int n = h->n, per = h->per, spacing = h->spacing;
    bool cplx = h->cplx, ok = true;
    const char *rec12 = w->binary ? "UFF 58b record 12" : "UFF 58 record 12";
    r.x = malloc((size_t)n * sizeof *r.x);
    r.y = malloc((size_t)n * sizeof *r.y);
    if (!r.x || !r.y) {
        free(r.x); free(r.y);
        rc_nomem(L);
        return;
    }
    for (int i = 0; i < n && ok; i++) {
        const double *p = &v[(size_t)i * per];
        r.x[i] = spacing ? h->xmin + i * h->dx : p[0];
        const double *q = spacing ? p : p + 1;
        if (!cplx) r.y[i] = q[0];
        else if (mag_phase) r.y[i] = q[0] * cexp(I * q[1] * M_PI / 180);
        else r.y[i] = q[0] + I * q[1];
        if (!spacing && i > 0 && !(r.x[i] > r.x[i - 1])) {
            rc_node m = value_mark(w, i * per);
            rc_err(L, &m, "%s: expected increasing frequencies, found %g Hz after %g Hz", rec12, r.x[i], r.x[i - 1]);
            ok = false;
        }
        if (mag_phase && cplx && q[0] < 0) {
            rc_node m = value_mark(w, i * per + (spacing ? 0 : 1));
            rc_err(L, &m, "%s: expected a non-negative magnitude (ordinate: magnitude_phase), found %g", rec12, q[0]);
            ok = false;
        }
        if (r.coherence && !(creal(r.y[i]) >= 0 && creal(r.y[i]) <= 1 + 1e-6)) {
            rc_node m = value_mark(w, i * per + (spacing ? 0 : 1));
            rc_err(L, &m, "%s: expected a coherence in [0, 1], found %g", rec12, creal(r.y[i]));
            ok = false;
        }
    }
    if (!spacing && ok && !(r.x[0] >= 0)) {
        rc_node m = value_mark(w, 0);
        rc_err(L, &m, "%s: expected non-negative frequencies, found %g Hz", rec12, r.x[0]);
        ok = false;
    }
    if (spacing && !(h->xmin >= 0)) {
        rc_node m = rc_file_mark(r.file, h->r7, 1);
        rc_err(L, &m, "UFF 58 record 7: expected a non-negative abscissa minimum, found %g Hz", h->xmin);
        ok = false;
    }
    r.n = n;
    rc_fn_record *slot = ok ? rc_fn_list_add(out) : NULL;
    if (ok && !slot) rc_nomem(L); /* the record is not dropped silently */
    if (slot) *slot = r;
    else { free(r.x); free(r.y); }
}

typedef struct {
    bool mag_phase;
    int coh_type;
    units164 units;
} read_opts;

/* A line of [a, b) longer than LINE_MAX_UFF - 2 characters (read as text, it would be cut short): an error
 * at the first. Binary record 12 is not a text line and is not checked. */
static bool long_line(rc_loader *L, const char *file, const text_lines *t, int a, int b)
{
    for (int i = a; i < b && i < t->n; i++)
        if (strlen(line_of(t, i)) > LINE_MAX_UFF - 2) {
            rc_node m = rc_file_mark(file, i + 1, LINE_MAX_UFF - 1);
            rc_err(L, &m, "UFF: expected lines of at most %d characters, found a longer one", LINE_MAX_UFF - 2);
            return true;
        }
    return false;
}

/* The index of the closing "-1" line of a dataset (searched from line
 * `from`), the lines from `first` on checked for length; t->n, with the error
 * naming the dataset by `what`, when a line is too long or the file ends
 * before the closing line. */
static int dataset_close(rc_loader *L, const char *file, const text_lines *t, int first, int from, const char *what)
{
    int end = from;
    while (end < t->n && !is_delim(line_of(t, end))) end++;
    if (long_line(L, file, t, first, end)) return t->n;
    if (end >= t->n) {
        rc_node m = rc_file_mark(file, t->n, 1);
        rc_err(L, &m, "%s: expected a closing -1 line, found the end of the file (truncated)", what);
    }
    return end;
}

/* One ASCII dataset 58 whose number is on line `start` (0-based); returns the
 * index of its closing "-1" line, or t->n when missing. */
static int dataset58(rc_loader *L, const char *file, const text_lines *t, int start, const read_opts *o, rc_fn_list *out)
{
    char what[64];
    snprintf(what, sizeof what, "UFF 58 dataset starting at line %d", start + 1);
    int end = dataset_close(L, file, t, start, start + 1, what);
    if (end >= t->n) return t->n;
    if (end - start < 12) {
        rc_node m = rc_file_mark(file, end + 1, 1);
        rc_err(L, &m, "UFF 58 dataset starting at line %d: expected records 1 to 12, found %d lines (truncated record)",
               start + 1, end - start - 1);
        return end;
    }
    header58 h;
    if (!header58_read(L, file, t, start, o->coh_type, &o->units, &h) || h.skip) return end;
    double *v = malloc((size_t)h.n * h.per * sizeof *v);
    if (!v) {
        rc_nomem(L);
        return end;
    }
    value_loc w = { .file = file, .t = t, .a = start + 12, .b = end };
    if (data_values(L, file, t, start + 12, end, h.r7, h.n * h.per, v)) finish58(L, &h, v, &w, o->mag_phase, out);
    free(v);
    return end;
}

/* The 58b ID line: byte ordering, floating point format, ASCII lines, bytes. */
static bool id58b(rc_loader *L, const char *file, const text_lines *t, int start, bool *big, long long *bytes)
{
    char b[LINE_MAX_UFF], *tok[16];
    const char *s = line_of(t, start);
    snprintf(b, sizeof b, "%s", s);
    char *p = strchr(b, 'b');
    if (!p) p = strchr(b, 'B');
    int n = p ? split(p + 1, tok, 16) : 0, order = 0, fp = 0, ascii = 0;
    rc_node m = rc_file_mark(file, start + 1, 1);
    char *end;
    if (n >= 4) { errno = 0; *bytes = strtoll(tok[3], &end, 10); }
    if (n < 4 || !parse_int(tok[0], &order) || !parse_int(tok[1], &fp) || !parse_int(tok[2], &ascii) || *end || errno) {
        rc_err(L, &m, "UFF 58b ID line: expected 58b, byte ordering, floating point format, number of ASCII lines and of "
               "bytes (Format(I6,1A1,I6,I6,I12,I12,I6,I6,I12,I12)), found '%s'", s);
        return false;
    }
    if (order != 1 && order != 2) {
        rc_err(L, &m, "UFF 58b ID line: expected byte ordering 1 (little endian) or 2 (big endian), found %d", order);
        return false;
    }
    if (fp != 2) {
        rc_err(L, &m, "UFF 58b ID line: expected floating point format 2 (IEEE 754), found %d (%s; export IEEE 754 or ASCII)",
               fp, fp == 1 ? "DEC VMS floats are not read" : fp == 3 ? "IBM 5/370 floats are not read" : "not a format of 58b");
        return false;
    }
    if (ascii != 11) {
        rc_err(L, &m, "UFF 58b ID line: expected 11 ASCII lines (records 1 to 11) before the binary data, found %d", ascii);
        return false;
    }
    *big = order == 2;
    return true;
}

/* Value k of `size` bytes (4: float, 8: double) at p in the file's byte order. */
static double binary_value(const unsigned char *p, int size, bool big)
{
    uint64_t u = 0;
    for (int i = 0; i < size; i++) u = (u << 8) | p[big ? i : size - 1 - i];
    if (size == 4) {
        uint32_t w = (uint32_t)u;
        float f;
        memcpy(&f, &w, sizeof f);
        return f;
    }
    double d;
    memcpy(&d, &u, sizeof d);
    return d;
}

/* The closing -1 right after the binary data at byte p (a line break before it accepted); the index of
 * its line, or -1 with an error. */
static int close58b(rc_loader *L, const char *file, const text_lines *t, size_t p, size_t bytes)
{
    if (p < t->size && t->raw[p] == '\r' && p + 1 < t->size && t->raw[p + 1] == '\n') p += 2;
    else if (p < t->size && t->raw[p] == '\n') p++;
    char found[24];
    size_t k = 0;
    for (size_t q = p; q < t->size && t->raw[q] != '\n' && k + 1 < sizeof found; q++)
        found[k++] = isprint((unsigned char)t->raw[q]) ? t->raw[q] : '?';
    found[k] = 0;
    char b[32];
    if (!strcmp(trimmed(found, b, sizeof b), "-1") && (p + k >= t->size || t->raw[p + k] == '\n' || t->raw[p + k] == '\r'))
        return line_at(t, p);
    rc_node m = byte_mark(file, t, p);
    if (p >= t->size) rc_err(L, &m, "UFF 58b: expected the closing -1 right after the %zu bytes of record 12, found the end of the file", bytes);
    else rc_err(L, &m, "UFF 58b: expected the closing -1 right after the %zu bytes of record 12, found '%s'", bytes, found);
    return -1;
}

/* One binary dataset 58b whose ID line is line `start`; returns the index of
 * its closing "-1" line, or t->n when the structure is lost. */
static int dataset58b(rc_loader *L, const char *file, const text_lines *t, int start, const read_opts *o, rc_fn_list *out)
{
    bool big;
    long long bytes;
    if (long_line(L, file, t, start, start + 12)) return t->n;
    if (!id58b(L, file, t, start, &big, &bytes)) return t->n;
    if (start + 11 >= t->n) {
        rc_node m = rc_file_mark(file, t->n, 1);
        rc_err(L, &m, "UFF 58b dataset starting at line %d: expected records 1 to 11 in ASCII, found the end of the file "
               "(truncated)", start + 1);
        return t->n;
    }
    header58 h;
    if (!header58_read(L, file, t, start, o->coh_type, &o->units, &h)) return t->n;
    /* record 12 starts after the line break of record 11 */
    const char *nl = memchr(t->raw + t->off[start + 11], '\n', t->size - t->off[start + 11]);
    size_t data = nl ? (size_t)(nl - t->raw) + 1 : t->size;
    int size = h.dtype == 2 || h.dtype == 5 ? 4 : 8;
    size_t need = (size_t)h.n * (size_t)h.per * (size_t)size;
    if (bytes != (long long)need) {
        rc_node m = rc_file_mark(file, start + 1, 1);
        rc_err(L, &m, "UFF 58b ID line: expected %zu bytes of data (record 7, line %d: %d points x %d values x %d bytes), "
               "found %lld", need, h.r7, h.n, h.per, size, bytes);
        return t->n;
    }
    if (data + need > t->size) {
        rc_node m = byte_mark(file, t, data < t->size ? data : t->size);
        rc_err(L, &m, "UFF 58b record 12: expected %zu bytes of binary data, found %zu before the end of the file (truncated)",
               need, t->size > data ? t->size - data : 0);
        return t->n;
    }
    int end = close58b(L, file, t, data + need, need);
    if (end < 0) return t->n;
    if (h.skip) return end;
    double *v = malloc((size_t)h.n * h.per * sizeof *v);
    if (!v) {
        rc_nomem(L);
        return end;
    }
    value_loc w = { .file = file, .t = t, .binary = true, .data_off = data, .size = size };
    bool ok = true;
    for (int k = 0; k < h.n * h.per && ok; k++) {
        v[k] = binary_value((const unsigned char *)t->raw + data + (size_t)k * size, size, big);
        if (!isfinite(v[k])) {
            rc_node m = value_mark(&w, k);
            rc_err(L, &m, "UFF 58b record 12: expected a finite number, found %g", v[k]);
            ok = false;
        }
    }
    if (ok) finish58(L, &h, v, &w, o->mag_phase, out);
    free(v);
    return end;
}

/* A units dataset 164 whose number is on line `start`; returns its closing line. */
static int dataset164(rc_loader *L, const char *file, const text_lines *t, int start, units164 *u)
{
    char what[64];
    snprintf(what, sizeof what, "UFF 164 dataset starting at line %d", start + 1);
    int end = dataset_close(L, file, t, start, start + 1, what);
    if (end >= t->n) return t->n;
    char b[LINE_MAX_UFF], *tok[8];
    const char *s = end - start >= 4 ? line_of(t, start + 2) : "";
    snprintf(b, sizeof b, "%s", s);
    int n = split(b, tok, 8);
    double f[3];
    bool ok = end - start >= 4 && n >= 3;
    for (int i = 0; i < 3 && ok; i++) ok = parse_real(tok[i], &f[i]) && f[i] > 0;
    if (!ok) {
        rc_node m = rc_file_mark(file, end - start >= 4 ? start + 3 : end + 1, 1);
        if (end - start < 4)
            rc_err(L, &m, "UFF 164 dataset starting at line %d: expected records 1 to 3 (units, factors, temperature offset), "
                   "found %d lines", start + 1, end - start - 1);
        else rc_err(L, &m, "UFF 164 record 2: expected the positive length, force and temperature factors (Format(3D25.17)), "
                    "found '%s'", s);
        return end;
    }
    u->present = true;
    u->line = start + 1;
    u->length = f[0];
    u->force = f[1];
    return end;
}

/* The end of a dataset we skip. */
static int skip_dataset(rc_loader *L, const char *file, const text_lines *t, int i, const char *num)
{
    char what[LINE_MAX_UFF + 64];
    snprintf(what, sizeof what, "UFF dataset %s at line %d", num, i + 2);
    return dataset_close(L, file, t, i, i + 2, what);
}

void rc_uff58_read(rc_loader *L, const char *path, bool mag_phase, int coh_type, rc_fn_list *out)
{
    text_lines t;
    bool nomem;
    if (!lines_read(path, &t, &nomem)) {
        rc_err(L, NULL, "%s: expected a readable UFF file, found %s", path, strerror(errno));
        return;
    }
    if (nomem) {
        lines_free(&t);
        rc_nomem(L);
        return;
    }
    const char *file = rc_intern_file(L, path);
    read_opts o = { .mag_phase = mag_phase, .coh_type = coh_type };
    int found = 0;
    for (int i = 0; i < t.n; i++) {
        char b[LINE_MAX_UFF];
        if (long_line(L, file, &t, i, i + 2)) break;
        if (!trimmed(line_of(&t, i), b, sizeof b)[0]) continue;
        if (!is_delim(line_of(&t, i))) {
            if (L->errors) break; /* the structure was lost in an earlier error */
            rc_node m = rc_file_mark(file, i + 1, 1);
            rc_err(L, &m, "UFF: expected a dataset opening with -1, found '%s'", line_of(&t, i));
            break;
        }
        if (i + 1 >= t.n) {
            rc_node m = rc_file_mark(file, i + 1, 1);
            rc_err(L, &m, "UFF: expected a dataset number after -1, found the end of the file (truncated)");
            break;
        }
        char num[LINE_MAX_UFF];
        trimmed(line_of(&t, i + 1), num, sizeof num);
        bool is58 = !strncmp(num, "58", 2) && (!num[2] || isspace((unsigned char)num[2]));
        bool is58b = !strncmp(num, "58", 2) && (num[2] == 'b' || num[2] == 'B');
        if (!strncmp(num, "58", 2) && !is58 && !is58b) {
            rc_node m = rc_file_mark(file, i + 2, 1);
            rc_err(L, &m, "UFF: expected a dataset 58 or 58b, found '%s'", num);
            break;
        }
        int end;
        if (is58 || is58b) {
            end = is58 ? dataset58(L, file, &t, i + 1, &o, out) : dataset58b(L, file, &t, i + 1, &o, out);
            found++;
        } else if (!strcmp(num, "164")) end = dataset164(L, file, &t, i + 1, &o.units);
        else end = skip_dataset(L, file, &t, i, num);
        i = end;
    }
    if (!found && !L->errors) {
        rc_node m = rc_file_mark(file, t.n > 0 ? t.n : 1, 1);
        rc_err(L, &m, "UFF: expected at least one dataset 58, found none");
    }
    lines_free(&t);
}
