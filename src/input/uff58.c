/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Universal File Format dataset 58, "Function at Nodal DOF", ASCII form.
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
 * 8-11 in their fixed columns. Units come from the axis units label (SI when
 * blank: the dataset 164 units system is not read; for specific data type 0
 * or 1, unknown or general, the label alone says what it is); "58b" binary datasets are
 * refused. Our own reading of the description; pyuff (openmodal/pyuff) was
 * consulted for how writers lay out the records. */
#include "rig_read.h"

#include <complex.h>
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define LINE_MAX_UFF 512
/* the most blank-separated fields a line of LINE_MAX_UFF - 1 characters holds */
#define FIELDS_MAX_UFF (LINE_MAX_UFF / 2)

typedef struct {
    char **line;   /* n lines, without the newline */
    int n;
    int too_long;  /* the first line (1-based) longer than LINE_MAX_UFF - 2 characters; 0: none */
} text_lines;

static void lines_free(text_lines *t)
{
    for (int i = 0; i < t->n; i++) free(t->line[i]);
    free(t->line);
}

static bool lines_read(const char *path, text_lines *t)
{
    FILE *f = fopen(path, "rb");
    if (!f) return false;
    char buf[LINE_MAX_UFF];
    int cap = 0;
    t->n = 0;
    t->line = NULL;
    t->too_long = 0;
    while (fgets(buf, sizeof buf, f)) {
        size_t l = strlen(buf);
        if (l == sizeof buf - 1 && buf[l - 1] != '\n') {
            int c;
            while ((c = fgetc(f)) != EOF && c != '\n') {}
            if (!t->too_long) t->too_long = t->n + 1;
        }
        buf[strcspn(buf, "\r\n")] = 0;
        if (t->n == cap) {
            cap = cap ? 2 * cap : 256;
            char **nl = realloc(t->line, (size_t)cap * sizeof *nl);
            if (!nl) break;
            t->line = nl;
        }
        t->line[t->n] = strdup(buf);
        if (!t->line[t->n]) break;
        t->n++;
    }
    fclose(f);
    return true;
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

/* Records 8-11: specific data type and the units label. */
static bool axis_record(rc_loader *L, const char *file, int ln, const char *s, int *type, char *units, size_t n)
{
    int e[3];
    if (!fixed_int(s, 0, 10, type) || !fixed_int(s, 10, 15, &e[0]) || !fixed_int(s, 15, 20, &e[1])
        || !fixed_int(s, 20, 25, &e[2])) {
        rc_node m = rc_file_mark(file, ln, 1);
        rc_err(L, &m, "UFF 58 data characteristics: expected Format(I10,3I5,2(1X,20A1)), found '%s'", s);
        return false;
    }
    char b[LINE_MAX_UFF], u[32] = "";
    if (strlen(s) > 47) snprintf(u, sizeof u, "%.20s", s + 47);
    snprintf(units, n, "%s", trimmed(u, b, sizeof b));
    return true;
}

static void lower_nospace(const char *in, char *out, size_t n)
{
    size_t k = 0;
    for (; *in && k + 1 < n; in++)
        if (*in != ' ') out[k++] = (char)tolower((unsigned char)*in);
    out[k] = 0;
}

/* The quantity of specific data type `type` in `units`; false when not one we convert. */
static bool quantity(int type, const char *units, rc_qty *q)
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

/* Record 12 values between lines [a, b): count them, then store. */
static bool data_values(rc_loader *L, const char *file, text_lines *t, int a, int b, int r7_line,
                        int need, double *v)
{
    int k = 0;
    for (int i = a; i < b; i++) {
        char buf[LINE_MAX_UFF], *tok[FIELDS_MAX_UFF];
        snprintf(buf, sizeof buf, "%s", t->line[i]);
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

/* The line and column of value k of record 12 (for a non-monotone abscissa). */
static rc_node value_mark(const char *file, text_lines *t, int a, int b, int k)
{
    int c = 0;
    for (int i = a; i < b; i++) {
        char buf[LINE_MAX_UFF], *tok[FIELDS_MAX_UFF];
        snprintf(buf, sizeof buf, "%s", t->line[i]);
        int n = split(buf, tok, FIELDS_MAX_UFF);
        if (k < c + n) return rc_file_mark(file, i + 1, (int)(tok[k - c] - buf) + 1);
        c += n;
    }
    return rc_file_mark(file, a + 1, 1);
}

/* One dataset 58 whose number is on line `start` (0-based); returns the
 * index of its closing "-1" line, or t->n when missing. */
static int dataset58(rc_loader *L, const char *file, text_lines *t, int start, bool mag_phase, int coh_type,
                     rc_fn_list *out)
{
    int end = start + 1;
    while (end < t->n && !is_delim(t->line[end])) end++;
    if (end >= t->n) {
        rc_node m = rc_file_mark(file, t->n, 1);
        rc_err(L, &m, "UFF 58 dataset starting at line %d: expected a closing -1 line, found the end of the file (truncated)",
               start + 1);
        return t->n;
    }
    if (end - start < 12) {
        rc_node m = rc_file_mark(file, end + 1, 1);
        rc_err(L, &m, "UFF 58 dataset starting at line %d: expected records 1 to 12, found %d lines (truncated record)",
               start + 1, end - start - 1);
        return end;
    }
    rc_fn_record r;
    memset(&r, 0, sizeof r);
    r.file = file;
    r.line = start + 7;
    if (!record6(L, file, start + 7, t->line[start + 6], &r)) return end;
    /* record 7 */
    int r7 = start + 8, dtype, n, spacing;
    double xmin = 0, dx = 0;
    {
        char buf[LINE_MAX_UFF], *tok[16];
        snprintf(buf, sizeof buf, "%s", t->line[r7 - 1]);
        int nt = split(buf, tok, 16);
        if (nt < 5 || !parse_int(tok[0], &dtype) || !parse_int(tok[1], &n) || !parse_int(tok[2], &spacing)
            || !parse_real(tok[3], &xmin) || !parse_real(tok[4], &dx)) {
            rc_node m = rc_file_mark(file, r7, 1);
            rc_err(L, &m, "UFF 58 record 7: expected ordinate data type, number of points, spacing, abscissa minimum "
                   "and increment (Format(3I10,3E13.5)), found '%s'", t->line[r7 - 1]);
            return end;
        }
    }
    if (dtype != 2 && dtype != 4 && dtype != 5 && dtype != 6) {
        rc_node m = rc_file_mark(file, r7, 1);
        rc_err(L, &m, "UFF 58 record 7: expected ordinate data type 2, 4 (real) or 5, 6 (complex), found %d", dtype);
        return end;
    }
    if (n < 2 || n > 1000000 || (spacing != 0 && spacing != 1)) {
        rc_node m = rc_file_mark(file, r7, 1);
        rc_err(L, &m, "UFF 58 record 7: expected 2 to 1000000 points and spacing 0 (uneven) or 1 (even), found %d points, spacing %d",
               n, spacing);
        return end;
    }
    if (spacing == 1 && !(dx > 0)) {
        rc_node m = rc_file_mark(file, r7, 1);
        rc_err(L, &m, "UFF 58 record 7: expected a positive abscissa increment (frequency increasing), found %g", dx);
        return end;
    }
    /* records 8-10 */
    int xt, nt, dt;
    char xu[32], nu[32], du[32];
    if (!axis_record(L, file, start + 9, t->line[start + 8], &xt, xu, sizeof xu)
        || !axis_record(L, file, start + 10, t->line[start + 9], &nt, nu, sizeof nu)
        || !axis_record(L, file, start + 11, t->line[start + 10], &dt, du, sizeof du))
        return end;
    char lu[32];
    lower_nospace(xu, lu, sizeof lu);
    if (!((xt == 18 || xt == 0 || xt == 1) && (!strcmp(lu, "hz") || (xt == 18 && !lu[0])))) {
        rc_node m = rc_file_mark(file, start + 9, 1);
        rc_err(L, &m, "UFF 58 record 8: expected a frequency abscissa in Hz (specific data type 18), found type %d (%s) in '%s'",
               xt, type_name(xt), xu);
        return end;
    }
    bool coherence = r.ftype == 6 || r.ftype == 26 || (coh_type > 0 && r.ftype == coh_type);
    if (!coherence && r.ftype != 4 && r.ftype != 5) return end; /* not a function we read */
    r.coherence = coherence;
    r.units_line = start + 10;
    bool cplx = dtype == 5 || dtype == 6;
    if (coherence) {
        if (cplx) {
            rc_node m = rc_file_mark(file, r7, 1);
            rc_err(L, &m, "UFF 58 record 7: expected real ordinates (type 2 or 4) for a coherence, found %d", dtype);
            return end;
        }
        r.num.kind = r.den.kind = RC_QTY_NONE;
    } else {
        if (!cplx) {
            rc_node m = rc_file_mark(file, r7, 1);
            rc_err(L, &m, "UFF 58 record 7: expected complex ordinates (type 5 or 6) for an FRF, found %d", dtype);
            return end;
        }
        if (!quantity(nt, nu, &r.num)) {
            rc_node m = rc_file_mark(file, start + 10, 1);
            rc_err(L, &m, "UFF 58 record 9: expected an acceleration (m/s^2, mm/s^2, g), velocity (m/s, mm/s), displacement "
                   "(m, mm) or force (N, kN) numerator, found type %d (%s) in '%s'", nt, type_name(nt), nu);
            return end;
        }
        if (!quantity(dt, du, &r.den)) {
            rc_node m = rc_file_mark(file, start + 11, 1);
            rc_err(L, &m, "UFF 58 record 10: expected a displacement (m, mm), velocity (m/s, mm/s), acceleration (m/s^2, "
                   "mm/s^2, g) or force (N, kN) denominator, found type %d (%s) in '%s'", dt, type_name(dt), du);
            return end;
        }
    }
    /* record 12 */
    int per = (cplx ? 2 : 1) + (spacing == 0 ? 1 : 0);
    double *v = malloc((size_t)n * per * sizeof *v);
    r.x = malloc((size_t)n * sizeof *r.x);
    r.y = malloc((size_t)n * sizeof *r.y);
    if (!v || !r.x || !r.y) {
        free(v); free(r.x); free(r.y);
        rc_err(L, NULL, "out of memory reading %s", file);
        return end;
    }
    bool ok = data_values(L, file, t, start + 12, end, r7, n * per, v);
    for (int i = 0; i < n && ok; i++) {
        const double *p = &v[(size_t)i * per];
        r.x[i] = spacing ? xmin + i * dx : p[0];
        const double *q = spacing ? p : p + 1;
        if (!cplx) r.y[i] = q[0];
        else if (mag_phase) r.y[i] = q[0] * cexp(I * q[1] * M_PI / 180);
        else r.y[i] = q[0] + I * q[1];
        if (!spacing && i > 0 && !(r.x[i] > r.x[i - 1])) {
            rc_node m = value_mark(file, t, start + 12, end, i * per);
            rc_err(L, &m, "UFF 58 record 12: expected increasing frequencies, found %g Hz after %g Hz", r.x[i], r.x[i - 1]);
            ok = false;
        }
        if (mag_phase && cplx && q[0] < 0) {
            rc_node m = value_mark(file, t, start + 12, end, i * per + (spacing ? 0 : 1));
            rc_err(L, &m, "UFF 58 record 12: expected a non-negative magnitude (ordinate: magnitude_phase), found %g", q[0]);
            ok = false;
        }
        if (coherence && !(creal(r.y[i]) >= 0 && creal(r.y[i]) <= 1 + 1e-6)) {
            rc_node m = value_mark(file, t, start + 12, end, i * per + (spacing ? 0 : 1));
            rc_err(L, &m, "UFF 58 record 12: expected a coherence in [0, 1], found %g", creal(r.y[i]));
            ok = false;
        }
    }
    if (!spacing && ok && !(r.x[0] >= 0)) {
        rc_node m = value_mark(file, t, start + 12, end, 0);
        rc_err(L, &m, "UFF 58 record 12: expected non-negative frequencies, found %g Hz", r.x[0]);
        ok = false;
    }
    if (spacing && !(xmin >= 0)) {
        rc_node m = rc_file_mark(file, r7, 1);
        rc_err(L, &m, "UFF 58 record 7: expected a non-negative abscissa minimum, found %g Hz", xmin);
        ok = false;
    }
    free(v);
    r.n = n;
    rc_fn_record *slot = ok ? rc_fn_list_add(out) : NULL;
    if (slot) *slot = r;
    else { free(r.x); free(r.y); }
    return end;
}

void rc_uff58_read(rc_loader *L, const char *path, bool mag_phase, int coh_type, rc_fn_list *out)
{
    text_lines t;
    if (!lines_read(path, &t)) {
        rc_err(L, NULL, "%s: expected a readable UFF file, found %s", path, strerror(errno));
        return;
    }
    const char *file = rc_intern_file(L, path);
    if (t.too_long) {
        rc_node m = rc_file_mark(file, t.too_long, LINE_MAX_UFF - 1);
        rc_err(L, &m, "UFF: expected lines of at most %d characters, found a longer one", LINE_MAX_UFF - 2);
        lines_free(&t);
        return;
    }
    int found = 0;
    for (int i = 0; i < t.n; i++) {
        char b[LINE_MAX_UFF];
        if (!trimmed(t.line[i], b, sizeof b)[0]) continue;
        if (!is_delim(t.line[i])) {
            if (L->errors) break; /* the structure was lost in an earlier error */
            rc_node m = rc_file_mark(file, i + 1, 1);
            rc_err(L, &m, "UFF: expected a dataset opening with -1, found '%s'", t.line[i]);
            break;
        }
        if (i + 1 >= t.n) {
            rc_node m = rc_file_mark(file, i + 1, 1);
            rc_err(L, &m, "UFF: expected a dataset number after -1, found the end of the file (truncated)");
            break;
        }
        char num[LINE_MAX_UFF];
        trimmed(t.line[i + 1], num, sizeof num);
        if (!strncmp(num, "58", 2) && num[2] && !isspace((unsigned char)num[2])) {
            rc_node m = rc_file_mark(file, i + 2, 1);
            rc_err(L, &m, "UFF: expected an ASCII dataset 58, found '%s' (binary 58b is not read: export ASCII)", num);
            break;
        }
        int end;
        if (!strcmp(num, "58")) {
            end = dataset58(L, file, &t, i + 1, mag_phase, coh_type, out);
            found++;
        } else {
            end = i + 2;
            while (end < t.n && !is_delim(t.line[end])) end++;
            if (end >= t.n) {
                rc_node m = rc_file_mark(file, t.n, 1);
                rc_err(L, &m, "UFF dataset %s at line %d: expected a closing -1 line, found the end of the file (truncated)",
                       num, i + 2);
            }
        }
        i = end;
    }
    if (!found && !L->errors) {
        rc_node m = rc_file_mark(file, t.n > 0 ? t.n : 1, 1);
        rc_err(L, &m, "UFF: expected at least one dataset 58, found none");
    }
    lines_free(&t);
}
