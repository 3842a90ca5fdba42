/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sweep files. sweep.csv is streamed; sweep.json and the figures are made
 * from the finished sweep.csv alone (and the sweep's description), which is
 * what makes a merge of shards byte-identical to a single run. */
#include "sweep_io.h"

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "numfmt.h"
#include "output.h"
#include "plot.h"
#include "text.h"

/* ---- identity ---- */

static uint64_t fnv1a(uint64_t h, const void *p, size_t n)
{
    const unsigned char *b = p;
    for (size_t i = 0; i < n; i++) { h ^= b[i]; h *= 0x100000001b3ULL; }
    return h;
}

#define FNV_BASIS 0xcbf29ce484222325ULL

int rc_sweep_hash_file(const char *path, char out[17])
{
    FILE *f = fopen(path, "rb");
    if (!f) return -1;
    uint64_t h = FNV_BASIS;
    unsigned char buf[65536];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, f)) > 0) h = fnv1a(h, buf, n);
    int bad = ferror(f);
    fclose(f);
    snprintf(out, 17, "%016llx", (unsigned long long)h);
    return bad ? -1 : 0;
}

static uint64_t hash_str(uint64_t h, const char *s) { return fnv1a(h, s, strlen(s) + 1); }

static uint64_t hash_num(uint64_t h, double x)
{
    char b[40];
    snprintf(b, sizeof b, "%a", x);
    return hash_str(h, b);
}

void rc_sweep_meta_identify(rc_sweep_meta *m)
{
    uint64_t h = hash_str(FNV_BASIS, m->tool);
    for (int i = 0; i < m->n_inputs; i++) h = hash_str(h, m->input_hash[i]);
    for (int k = 0; k < m->n_missions; k++) {
        h = hash_str(hash_str(h, m->mission[k]), m->mission_hash[k]);
        if (m->mission_log[k][0]) h = hash_str(h, m->mission_log_hash[k]);
    }
    h = hash_num(hash_num(hash_num(h, m->frf_speed), m->fmax), m->df);
    for (int a = 0; a < m->n_axes; a++) {
        h = hash_str(h, m->path[a]);
        for (int k = 0; k < m->n[a]; k++) h = hash_num(h, m->values[a][k]);
    }
    snprintf(m->id, sizeof m->id, "%016llx", (unsigned long long)h);
}

void rc_sweep_meta_clear(rc_sweep_meta *m)
{
    for (int a = 0; a < m->n_axes; a++) free(m->values[a]);
    memset(m, 0, sizeof *m);
}

/* ---- text ---- */

/* The shortest decimal text of 15 to 17 digits that reads back as exactly x. */
static void exact(double x, char *out, size_t n)
{
    rc_fmt_g(out, n, 15, x == 0 ? 0.0 : x);
    if (strtod(out, NULL) == x) return;
    for (int prec = 16; prec <= 17; prec++) {
        snprintf(out, n, "%.*g", prec, x == 0 ? 0.0 : x);
        if (strtod(out, NULL) == x) return;
    }
}

static void json_str(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"' || *s == '\\') fprintf(f, "\\%c", *s);
        else if ((unsigned char)*s < 0x20) fprintf(f, "\\u%04x", *s);
        else fputc(*s, f);
    }
    fputc('"', f);
}

static void json_num(FILE *f, double x)
{
    char b[40];
    exact(x, b, sizeof b);
    fputs(b, f);
}

char *rc_sweep_meta_text(const rc_sweep_meta *m)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (!f) return NULL;
    fprintf(f, "  \"sweep\": {\n    \"id\": \"%s\",\n    \"tool\": ", m->id);
    json_str(f, m->tool);
    fputs(",\n    \"vehicle\": ", f);
    json_str(f, m->vehicle);
    fputs(",\n    \"inputs\": [\n", f);
    for (int i = 0; i < m->n_inputs; i++) {
        fputs("      {\"file\": ", f);
        json_str(f, m->input[i]);
        fprintf(f, ", \"fnv1a64\": \"%s\"}%s\n", m->input_hash[i], i + 1 < m->n_inputs ? "," : "");
    }
    fputs("    ],\n    \"missions\": [\n", f);
    for (int k = 0; k < m->n_missions; k++) {
        fputs("      {\"name\": ", f);
        json_str(f, m->mission[k]);
        fputs(", \"file\": ", f);
        json_str(f, m->mission_file[k]);
        fprintf(f, ", \"fnv1a64\": \"%s\"", m->mission_hash[k]);
        if (m->mission_log[k][0]) {
            fputs(", \"speed_log\": ", f);
            json_str(f, m->mission_log[k]);
            fprintf(f, ", \"speed_log_fnv1a64\": \"%s\"", m->mission_log_hash[k]);
        }
        fprintf(f, "}%s\n", k + 1 < m->n_missions ? "," : "");
    }
    fputs("    ],\n    \"frf_speed_mps\": ", f);
    json_num(f, m->frf_speed);
    fputs(",\n    \"fmax_hz\": ", f);
    json_num(f, m->fmax);
    fputs(",\n    \"df_hz\": ", f);
    json_num(f, m->df);
    fprintf(f, ",\n    \"designs\": %ld,\n    \"parameters\": [\n", m->designs);
    for (int a = 0; a < m->n_axes; a++) {
        fputs("      {\"path\": ", f);
        json_str(f, m->path[a]);
        fputs(", \"unit\": ", f);
        json_str(f, m->unit[a]);
        fputs(", \"reference\": ", f);
        if (m->has_ref[a]) json_num(f, m->ref[a]);
        else fputs("null", f);
        fputs(", \"values\": [", f);
        for (int k = 0; k < m->n[a]; k++) {
            if (k) fputs(", ", f);
            json_num(f, m->values[a][k]);
        }
        fprintf(f, "]}%s\n", a + 1 < m->n_axes ? "," : "");
    }
    fputs("    ]\n  }", f);
    if (fclose(f) != 0) { free(buf); return NULL; }
    return buf;
}

/* The JSON string starting at the quote *p into out; advances *p. */
static int read_str(const char **p, char *out, size_t n)
{
    const char *s = *p;
    if (*s != '"') return -1;
    size_t k = 0;
    for (s++; *s && *s != '"'; s++) {
        if (*s == '\\' && s[1]) s++;
        if (k + 1 >= n) return -1;
        out[k++] = *s;
    }
    if (*s != '"') return -1;
    out[k] = 0;
    *p = s + 1;
    return 0;
}

/* The string value of "key": on line l. */
static int str_after(const char *l, const char *key, char *out, size_t n)
{
    const char *p = strstr(l, key);
    if (!p) return -1;
    p += strlen(key);
    while (*p == ' ') p++;
    return read_str(&p, out, n);
}

static int parse_parameter(const char *l, rc_sweep_meta *m)
{
    if (m->n_axes >= RC_STUDY_MAX_AXES) return -1;
    int a = m->n_axes;
    if (str_after(l, "\"path\":", m->path[a], sizeof m->path[a]) ||
        str_after(l, "\"unit\":", m->unit[a], sizeof m->unit[a]))
        return -1;
    const char *r = strstr(l, "\"reference\": ");
    const char *v = strstr(l, "\"values\": [");
    if (!r || !v) return -1;
    r += 13;
    m->has_ref[a] = strncmp(r, "null", 4) != 0;
    if (m->has_ref[a]) m->ref[a] = strtod(r, NULL);
    v += 11;
    int cap = 1;
    for (const char *c = v; *c && *c != ']'; c++) cap += *c == ',';
    m->values[a] = malloc((size_t)cap * sizeof *m->values[a]);
    if (!m->values[a]) return -1;
    m->n_axes++;
    m->n[a] = 0;
    for (char *end; *v && *v != ']'; v = end) {
        while (*v == ' ' || *v == ',') v++;
        double x = strtod(v, &end);
        if (end == v || m->n[a] >= cap) return -1;
        m->values[a][m->n[a]++] = x;
    }
    return 0;
}

int rc_sweep_meta_parse(const char *text, rc_sweep_meta *m)
{
    memset(m, 0, sizeof *m);
    int section = 0; /* 1 inputs, 2 missions, 3 parameters */
    int bad = 0;
    for (const char *l = text; l && *l && !bad; l = strchr(l, '\n') ? strchr(l, '\n') + 1 : NULL) {
        if (strstr(l, "\"inputs\": [") == l + 4) section = 1;
        else if (strstr(l, "\"missions\": [") == l + 4) section = 2;
        else if (strstr(l, "\"parameters\": [") == l + 4) section = 3;
        else if (!strncmp(l, "    \"id\": ", 10)) bad = str_after(l, "\"id\":", m->id, sizeof m->id);
        else if (!strncmp(l, "    \"tool\": ", 12)) bad = str_after(l, "\"tool\":", m->tool, sizeof m->tool);
        else if (!strncmp(l, "    \"vehicle\": ", 15)) bad = str_after(l, "\"vehicle\":", m->vehicle, sizeof m->vehicle);
        else if (!strncmp(l, "    \"frf_speed_mps\": ", 21)) m->frf_speed = strtod(l + 21, NULL);
        else if (!strncmp(l, "    \"fmax_hz\": ", 15)) m->fmax = strtod(l + 15, NULL);
        else if (!strncmp(l, "    \"df_hz\": ", 13)) m->df = strtod(l + 13, NULL);
        else if (!strncmp(l, "    \"designs\": ", 15)) m->designs = strtol(l + 15, NULL, 10);
        else if (!strncmp(l, "      {", 7) && section == 1 && m->n_inputs < RC_SWEEP_MAX_INPUTS) {
            bad = str_after(l, "\"file\":", m->input[m->n_inputs], sizeof m->input[0]) ||
                  str_after(l, "\"fnv1a64\":", m->input_hash[m->n_inputs], sizeof m->input_hash[0]);
            m->n_inputs++;
        } else if (!strncmp(l, "      {", 7) && section == 2 && m->n_missions < RC_STUDY_MAX_MISSIONS) {
            int k = m->n_missions++;
            bad = str_after(l, "\"name\":", m->mission[k], sizeof m->mission[k]) ||
                  str_after(l, "\"file\":", m->mission_file[k], sizeof m->mission_file[k]) ||
                  str_after(l, "\"fnv1a64\":", m->mission_hash[k], sizeof m->mission_hash[k]);
            if (!bad && strstr(l, "\"speed_log\":"))
                bad = str_after(l, "\"speed_log\":", m->mission_log[k], sizeof m->mission_log[k]) ||
                      str_after(l, "\"speed_log_fnv1a64\":", m->mission_log_hash[k], sizeof m->mission_log_hash[k]);
        } else if (!strncmp(l, "      {", 7) && section == 3) bad = parse_parameter(l, m);
    }
    if (!bad && (!m->id[0] || m->n_axes < 1 || m->designs < 1)) bad = -1;
    if (bad) rc_sweep_meta_clear(m);
    return bad ? -1 : 0;
}

/* ---- sweep.csv ---- */

static void csv_str(FILE *f, const char *s)
{
    if (!strpbrk(s, ",\"\n\r")) { fputs(s, f); return; }
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"') fputc('"', f);
        fputc(*s == '\n' || *s == '\r' ? ' ' : *s, f);
    }
    fputc('"', f);
}

static const char *const mission_cols[6] = { "I [m/s^2]", "I0 [m/s^2/sqrt(m^3)]", "Q [m/s^2 Hz^-1/4]", "Q0",
                                             "adhesion_front", "adhesion_rear" };

void rc_sweep_axis_label(const rc_sweep_meta *m, int a, char *out, size_t n)
{
    snprintf(out, n, "%s [%s]", m->path[a], m->unit[a]);
}

void rc_sweep_csv_header(FILE *f, const rc_sweep_meta *m)
{
    fputs("design", f);
    for (int a = 0; a < m->n_axes; a++) {
        char h[RC_MAX_PATH_LEN + 40];
        rc_sweep_axis_label(m, a, h, sizeof h);
        fputc(',', f);
        csv_str(f, h);
    }
    fputs(",status", f);
    for (int k = 0; k < RC_STUDY_N_MODES; k++)
        fprintf(f, ",%s_frequency [Hz],%s_damping_ratio", rc_study_mode_name(k), rc_study_mode_name(k));
    for (int k = 0; k < m->n_missions; k++)
        for (int c = 0; c < 6; c++) {
            char h[160];
            snprintf(h, sizeof h, "%s_%s", m->mission[k], mission_cols[c]);
            fputc(',', f);
            csv_str(f, h);
        }
    fputs(",message\n", f);
}

static void num(FILE *f, double x)
{
    char b[40];
    b[0] = ',';
    rc_fmt_g(b + 1, sizeof b - 1, 10, x == 0 ? 0.0 : x);
    fputs(b, f);
}

void rc_sweep_csv_row(FILE *f, const rc_sweep_meta *m, long i, const double *x, const rc_study_result *r)
{
    fprintf(f, "%ld", i);
    for (int a = 0; a < m->n_axes; a++) {
        char b[40];
        exact(x[a], b, sizeof b);
        fputc(',', f);
        fputs(b, f);
    }
    fputc(',', f);
    fputs(rc_study_status_name(r->status), f);
    bool ok = r->status == RC_OK;
    for (int k = 0; k < RC_STUDY_N_MODES; k++) {
        if (ok && r->has_mode[k]) { num(f, r->mode_freq_hz[k]); num(f, r->mode_damping[k]); }
        else fputs(",,", f);
    }
    for (int k = 0; k < m->n_missions; k++) {
        const rc_study_mission *s = &r->mission[k];
        if (!ok) { fputs(",,,,,,", f); continue; }
        num(f, s->index_I); num(f, s->index_I0); num(f, s->index_Q); num(f, s->index_Q0);
        num(f, s->adhesion[0]); num(f, s->adhesion[1]);
    }
    fputc(',', f);
    csv_str(f, r->message);
    fputc('\n', f);
}

/* ---- shard.json ---- */

int rc_sweep_write_shard(const char *dir, const char *meta_text, int k, int n, long first, long count)
{
    rc_outfile o;
    if (rc_out_open(&o, dir, "shard.json") != 0) return -1;
    fprintf(o.f, "{\n  \"format\": \"ridecomfort sweep shard 1\",\n  \"shard\": %d,\n  \"shards\": %d,\n"
                 "  \"first\": %ld,\n  \"count\": %ld,\n%s\n}\n", k, n, first, count, meta_text);
    return rc_out_commit(&o);
}

static char *slurp(const char *path, size_t max)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    char *buf = malloc(max + 1);
    size_t n = buf ? fread(buf, 1, max + 1, f) : 0;
    fclose(f);
    if (!buf || n > max) { free(buf); return NULL; }
    buf[n] = 0;
    return buf;
}

int rc_sweep_read_shard(const char *path, char **meta_text, int *k, int *n, long *first, long *count,
                        char *why, size_t nwhy)
{
    *meta_text = NULL;
    char *t = slurp(path, 64 << 20);
    if (!t) { snprintf(why, nwhy, "cannot read it"); return -1; }
    const char *s = strstr(t, "\n  \"sweep\": {");
    if (strncmp(t, "{\n  \"format\": \"ridecomfort sweep shard 1\",\n", 43) || !s ||
        sscanf(t + 43, "  \"shard\": %d,\n  \"shards\": %d,\n  \"first\": %ld,\n  \"count\": %ld,", k, n, first, count) != 4) {
        snprintf(why, nwhy, "expected a shard description written by ridecomfort sweep --shard, found something else");
        free(t);
        return -1;
    }
    const char *e = strstr(s, "\n  }\n}");
    if (!e) { snprintf(why, nwhy, "expected a complete shard description, found it cut short"); free(t); return -1; }
    size_t len = (size_t)(e + 4 - (s + 1));
    char *m = malloc(len + 1);
    if (!m) { free(t); snprintf(why, nwhy, "out of memory"); return -1; }
    memcpy(m, s + 1, len);
    m[len] = 0;
    free(t);
    *meta_text = m;
    return 0;
}

/* ---- reading sweep.csv back ---- */

/* Split a CSV line in place into at most max fields (quotes honoured). */
static int split_csv(char *l, char **field, int max)
{
    int n = 0;
    char *w = l;
    while (n < max) {
        field[n++] = w;
        char *r = w;
        bool q = *r == '"';
        if (q) r++;
        for (; *r; r++) {
            if (q && *r == '"' && r[1] == '"') { *w++ = '"'; r++; continue; }
            if (q && *r == '"') { q = false; continue; }
            if (!q && (*r == ',' || *r == '\n' || *r == '\r')) break;
            *w++ = *r;
        }
        char c = *r;
        *w = 0;
        if (c != ',') break;
        w = r + 1;
    }
    return n;
}

static double field_num(const char *s) { return *s ? strtod(s, NULL) : NAN; }

/* What the summary and the figures need, accumulated row by row. */
typedef struct {
    const rc_sweep_meta *m;
    long rows, ok;
    long status_count[16];
    char status_name[16][32];
    int n_status;
    double min[RC_STUDY_MAX_MISSIONS], max[RC_STUDY_MAX_MISSIONS];
    long at_min[RC_STUDY_MAX_MISSIONS], at_max[RC_STUDY_MAX_MISSIONS];
    double x_min[RC_STUDY_MAX_MISSIONS][RC_STUDY_MAX_AXES];
    /* figures: the effective axes (more than one value) */
    int n_eff, eff[RC_STUDY_MAX_AXES];
    int fixed[RC_STUDY_MAX_AXES];  /* index of the other axes shown (nearest the reference) */
    int n_panels, panel_value[12]; /* small multiples: values of eff[2] shown */
    double *z;                     /* n_missions × panels × ny × nx (I0), NAN when failed */
} summary;

static int nearest(const rc_sweep_meta *m, int a)
{
    if (!m->has_ref[a]) return m->n[a] / 2;
    int best = 0;
    for (int k = 1; k < m->n[a]; k++)
        if (fabs(m->values[a][k] - m->ref[a]) < fabs(m->values[a][best] - m->ref[a])) best = k;
    return best;
}

static int summary_init(summary *s, const rc_sweep_meta *m)
{
    memset(s, 0, sizeof *s);
    s->m = m;
    for (int k = 0; k < m->n_missions; k++) { s->min[k] = INFINITY; s->max[k] = -INFINITY; s->at_min[k] = s->at_max[k] = -1; }
    for (int a = 0; a < m->n_axes; a++) {
        if (m->n[a] > 1) s->eff[s->n_eff++] = a;
        s->fixed[a] = nearest(m, a);
    }
    if (s->n_eff == 0) return 0;
    s->n_panels = 1;
    if (s->n_eff >= 3) {
        int nv = m->n[s->eff[2]];
        s->n_panels = nv < 12 ? nv : 12;
        for (int p = 0; p < s->n_panels; p++)
            s->panel_value[p] = s->n_panels == nv ? p : (int)lround(p * (nv - 1.0) / (s->n_panels - 1));
    }
    size_t nx = (size_t)m->n[s->eff[0]], ny = s->n_eff >= 2 ? (size_t)m->n[s->eff[1]] : 1;
    size_t total = (size_t)m->n_missions * s->n_panels * nx * ny;
    if (total > (size_t)64 << 20) return -1;
    s->z = malloc((total ? total : 1) * sizeof *s->z);
    if (!s->z) return -1;
    for (size_t i = 0; i < total; i++) s->z[i] = NAN;
    return 0;
}

/* Where design i's I0 goes in z (per mission stride), or -1 if not shown. */
static long z_slot(const summary *s, long i)
{
    const rc_sweep_meta *m = s->m;
    int idx[RC_STUDY_MAX_AXES];
    for (int a = m->n_axes - 1; a >= 0; a--) { idx[a] = (int)(i % m->n[a]); i /= m->n[a]; }
    int panel = 0;
    for (int a = 0; a < m->n_axes; a++) {
        bool shown = (s->n_eff > 0 && a == s->eff[0]) || (s->n_eff > 1 && a == s->eff[1]);
        if (s->n_eff > 2 && a == s->eff[2]) {
            int p = 0;
            while (p < s->n_panels && s->panel_value[p] != idx[a]) p++;
            if (p == s->n_panels) return -1;
            panel = p;
        } else if (!shown && idx[a] != s->fixed[a]) return -1;
    }
    long nx = m->n[s->eff[0]], ny = s->n_eff >= 2 ? m->n[s->eff[1]] : 1;
    long iy = s->n_eff >= 2 ? idx[s->eff[1]] : 0;
    return ((long)panel * ny + iy) * nx + idx[s->eff[0]];
}

/* Design i (rows in order): its status token, and when ok its parameter
 * values x[] and each mission's I0. */
static void summary_add(summary *s, long i, const char *st, const double *x, const double *I0)
{
    const rc_sweep_meta *m = s->m;
    s->rows++;
    int j = 0;
    while (j < s->n_status && strcmp(s->status_name[j], st)) j++;
    if (j == s->n_status && j < 16) snprintf(s->status_name[s->n_status++], 32, "%s", st);
    if (j < 16) s->status_count[j]++;
    if (strcmp(st, "ok")) return;
    s->ok++;
    long slot = s->z ? z_slot(s, i) : -1;
    size_t stride = s->z ? (size_t)s->n_panels * m->n[s->eff[0]] * (s->n_eff >= 2 ? m->n[s->eff[1]] : 1) : 0;
    for (int k = 0; k < m->n_missions; k++) {
        if (I0[k] < s->min[k]) {
            s->min[k] = I0[k];
            s->at_min[k] = i;
            for (int a = 0; a < m->n_axes; a++) s->x_min[k][a] = x[a];
        }
        if (I0[k] > s->max[k]) { s->max[k] = I0[k]; s->at_max[k] = i; }
        if (slot >= 0) s->z[k * stride + (size_t)slot] = I0[k];
    }
}

static int summary_row(summary *s, char **f, int nf)
{
    const rc_sweep_meta *m = s->m;
    int base = 1 + m->n_axes + 1 + 2 * RC_STUDY_N_MODES;
    if (nf != base + 6 * m->n_missions + 1) return -1;
    long i = strtol(f[0], NULL, 10);
    if (i != s->rows) return -1;
    double x[RC_STUDY_MAX_AXES], I0[RC_STUDY_MAX_MISSIONS];
    for (int a = 0; a < m->n_axes; a++) x[a] = field_num(f[1 + a]);
    for (int k = 0; k < m->n_missions; k++) I0[k] = field_num(f[base + 6 * k + 1]);
    summary_add(s, i, f[1 + m->n_axes], x, I0);
    return 0;
}

/* The next line of f into *line; 1, 0 at the end, -1 when out of memory. */
static int next_line(FILE *f, char **line, size_t *cap)
{
    errno = 0;
    if (getline(line, cap, f) >= 0) return 1;
    return errno == ENOMEM ? -1 : 0;
}

static int read_csv(const char *csv_path, summary *s, char *why, size_t nwhy)
{
    FILE *f = fopen(csv_path, "rb");
    if (!f) { snprintf(why, nwhy, "cannot read %s", csv_path); return -1; }
    char *line = NULL;
    size_t cap = 0;
    int nmax = 1 + s->m->n_axes + 1 + 2 * RC_STUDY_N_MODES + 6 * s->m->n_missions + 2;
    char **field = malloc((size_t)nmax * sizeof *field);
    int got = field ? next_line(f, &line, &cap) : -1; /* header */
    int bad = got <= 0;
    while (!bad && (got = next_line(f, &line, &cap)) > 0) {
        int nf = split_csv(line, field, nmax);
        if (summary_row(s, field, nf) != 0) {
            snprintf(why, nwhy, "%s: row %ld: expected design %ld with %d columns", csv_path, s->rows + 1, s->rows,
                     nmax - 1);
            bad = 1;
        }
    }
    if (got < 0) {
        snprintf(why, nwhy, "out of memory");
        rc_out_nomem();
        bad = 1;
    } else if (!bad && s->rows != s->m->designs) {
        snprintf(why, nwhy, "%s: expected %ld designs, found %ld", csv_path, s->m->designs, s->rows);
        bad = 1;
    } else if (bad && !why[0]) snprintf(why, nwhy, "%s: cannot be read", csv_path);
    free(field);
    free(line);
    fclose(f);
    return bad ? -1 : 0;
}

/* ---- sweep.json ---- */

static int write_json(const char *dir, const char *meta_text, const summary *s)
{
    const rc_sweep_meta *m = s->m;
    rc_outfile o;
    if (rc_out_open(&o, dir, "sweep.json") != 0) return -1;
    FILE *f = o.f;
    fprintf(f, "{\n  \"format\": \"ridecomfort sweep 1\",\n%s,\n  \"summary\": {\n", meta_text);
    fprintf(f, "    \"designs\": %ld,\n    \"ok\": %ld,\n    \"status\": {", s->rows, s->ok);
    for (int j = 0; j < s->n_status; j++) fprintf(f, "%s\"%s\": %ld", j ? ", " : "", s->status_name[j], s->status_count[j]);
    fputs("},\n    \"missions\": [\n", f);
    for (int k = 0; k < m->n_missions; k++) {
        fputs("      {\"name\": ", f);
        json_str(f, m->mission[k]);
        if (s->at_min[k] < 0) fputs(", \"I0_min\": null, \"design_at_min\": null, \"I0_max\": null, \"design_at_max\": null", f);
        else {
            fputs(", \"I0_min\": ", f);
            json_num(f, s->min[k]);
            fprintf(f, ", \"design_at_min\": %ld, \"parameters_at_min\": {", s->at_min[k]);
            for (int a = 0; a < m->n_axes; a++) {
                if (a) fputs(", ", f);
                json_str(f, m->path[a]);
                fputs(": ", f);
                json_num(f, s->x_min[k][a]);
            }
            fputs("}, \"I0_max\": ", f);
            json_num(f, s->max[k]);
            fprintf(f, ", \"design_at_max\": %ld", s->at_max[k]);
        }
        fprintf(f, "}%s\n", k + 1 < m->n_missions ? "," : "");
    }
    fputs("    ]\n  }\n}\n", f);
    return rc_out_commit(&o);
}

/* ---- figures ---- */

static void file_stem(const char *name, char *out, size_t n)
{
    size_t k = 0;
    for (const char *p = name; *p && k + 1 < n; p++)
        out[k++] = (*p >= 'a' && *p <= 'z') || (*p >= '0' && *p <= '9') || *p == '-' || *p == '_' ? *p
                 : (*p >= 'A' && *p <= 'Z') ? (char)(*p - 'A' + 'a') : '-';
    out[k] = 0;
}

static void markup(const char *in, char *out, size_t n)
{
    size_t k = 0;
    for (const char *p = in; *p && k + 6 < n; p++) {
        const char *e = *p == '&' ? "&amp;" : *p == '<' ? "&lt;" : *p == '>' ? "&gt;" : NULL;
        if (e) { memcpy(out + k, e, strlen(e)); k += strlen(e); }
        else out[k++] = *p;
    }
    out[k] = 0;
}

#define I0_LABEL "I<sub>0</sub> [m s<sup>-2</sup> m<sup>-3/2</sup>]"

/* One parameter: I0 of every mission against it (finite points only). */
static rc_figure *line_figure(const summary *s, const char *name, double w)
{
    const rc_sweep_meta *m = s->m;
    int a = s->eff[0], n = m->n[a];
    rc_figure *f = rc_figure_create(name, w, w * 320 / 480, 1, 1);
    double *x = malloc((size_t)n * sizeof *x), *y = malloc((size_t)n * sizeof *y);
    if (!f || !x || !y) { rc_figure_destroy(f); free(x); free(y); return NULL; }
    rc_panel *p = rc_figure_panel(f, 0, 0);
    char xl[300], xc[200];
    rc_sweep_axis_label(m, a, xc, sizeof xc);
    markup(xc, xl, sizeof xl);
    rc_panel_title(p, "I<sub>0</sub> over the sweep");
    rc_panel_x_axis(p, xl, xc, RC_SCALE_LINEAR, NAN, NAN);
    rc_panel_y_axis(p, I0_LABEL, "I0 [m/s^2/sqrt(m^3)]", RC_SCALE_LINEAR, NAN, NAN);
    for (int k = 0; k < m->n_missions; k++) {
        int c = 0;
        for (int i = 0; i < n; i++)
            if (isfinite(s->z[(size_t)k * n + i])) { x[c] = m->values[a][i]; y[c++] = s->z[(size_t)k * n + i]; }
        char lab[160];
        markup(m->mission[k], lab, sizeof lab);
        if (c) rc_panel_series(p, lab, c, x, y, k % 8, RC_LINE_SOLID);
    }
    if (m->has_ref[a]) rc_panel_vline(p, m->ref[a], "reference");
    free(x);
    free(y);
    return f;
}

/* Levels at round numbers inside the range of the finite values. */
static int contour_levels(const double *z, size_t n, double *levels, int max)
{
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < n; i++)
        if (isfinite(z[i])) { lo = fmin(lo, z[i]); hi = fmax(hi, z[i]); }
    if (!(hi > lo)) return 0;
    rc_ticks t;
    rc_ticks_linear(lo, hi, 7, false, &t);
    int nl = 0;
    for (int k = 0; k < t.n_major && nl < max; k++)
        if (t.major[k] > lo && t.major[k] < hi) levels[nl++] = t.major[k];
    return nl;
}

/* Two or more parameters: I0 maps of mission k, one panel per value of the third. */
static rc_figure *map_figure(const summary *s, int k, const char *name, double width)
{
    const rc_sweep_meta *m = s->m;
    int ax = s->eff[0], ay = s->eff[1], nx = m->n[ax], ny = m->n[ay];
    int np = s->n_panels, cols = np < 3 ? np : 3, rows = (np + cols - 1) / cols;
    double w = np == 1 ? 480 : 180 * cols, h = np == 1 ? 400 : 170 * rows;
    if (width > 0) { h *= width / w; w = width; }
    rc_figure *f = rc_figure_create(name, w, h, rows, cols);
    if (!f) return NULL;
    size_t per = (size_t)nx * ny;
    const double *zk = &s->z[(size_t)k * np * per];
    double levels[32];
    int nl = contour_levels(zk, per * np, levels, 32);
    char xl[300], yl[300], mn[160], xc[200], yc[200];
    rc_sweep_axis_label(m, ax, xc, sizeof xc);
    rc_sweep_axis_label(m, ay, yc, sizeof yc);
    markup(xc, xl, sizeof xl);
    markup(yc, yl, sizeof yl);
    markup(m->mission[k], mn, sizeof mn);
    for (int p = 0; p < np; p++) {
        rc_panel *pa = rc_figure_panel(f, p / cols, p % cols);
        char t[400];
        if (s->n_eff > 2) {
            char pn[300];
            markup(m->path[s->eff[2]], pn, sizeof pn);
            snprintf(t, sizeof t, "%s = %g", pn, m->values[s->eff[2]][s->panel_value[p]]);
        } else snprintf(t, sizeof t, "I<sub>0</sub>, %s mission", mn);
        rc_panel_title(pa, t);
        rc_panel_x_axis(pa, xl, xc, RC_SCALE_LINEAR, m->values[ax][0], m->values[ax][nx - 1]);
        rc_panel_y_axis(pa, yl, yc, RC_SCALE_LINEAR, m->values[ay][0], m->values[ay][ny - 1]);
        rc_panel_contour(pa, nx, ny, m->values[ax], m->values[ay], zk + p * per, nl, levels, "I0");
        if (m->has_ref[ax] && m->has_ref[ay]) rc_panel_point(pa, m->ref[ax], m->ref[ay], "reference");
    }
    return f;
}

/* The files of the figures as tasks: every PNG, then the SVGs (begun
 * before, see write_figures), the PDFs and the CSVs. The calling thread
 * takes them from the front, the others from the back: the PNGs' raster
 * glyphs are then drawn once, in one thread's font map, and the vector
 * files share another's. */
enum { TASK_KINDS = 4, TASK_SVG = 1 };
static const int task_part[TASK_KINDS] = { RC_FIGURE_PNG, RC_FIGURE_SVG, RC_FIGURE_PDF, RC_FIGURE_CSV };

typedef struct {
    const char *figdir;
    int n;
    rc_figure *f[RC_STUDY_MAX_MISSIONS];
    rc_figure_svg *svg[RC_STUDY_MAX_MISSIONS]; /* begun; NULL: failed */
    pthread_mutex_t lock;
    int front, back;             /* the tasks not yet taken: [front, back) */
    bool bad[RC_STUDY_MAX_MISSIONS][TASK_KINDS], nomem[RC_STUDY_MAX_MISSIONS][TASK_KINDS];
} figure_work;

/* Task `kind` of figure k; its failure recorded in its slot (one writer each). */
static void write_figure(figure_work *w, int k, int kind)
{
    if (kind == TASK_SVG && !w->svg[k]) { w->bad[k][kind] = true; return; } /* nomem set by begin_svgs */
    bool bad = kind == TASK_SVG ? rc_figure_svg_end(w->svg[k]) != 0
             : !w->f[k] || rc_figure_write_parts(w->f[k], w->figdir, 100, task_part[kind]) != 0;
    if (bad) w->nomem[k][kind] = !w->f[k] || !strcmp(rc_out_last_error(), "out of memory");
    w->bad[k][kind] = bad;
}

/* The next task from the front or the back; -1: none left. */
static int take_task(figure_work *w, bool front)
{
    pthread_mutex_lock(&w->lock);
    int t = w->front < w->back ? (front ? w->front++ : --w->back) : -1;
    pthread_mutex_unlock(&w->lock);
    return t;
}

static void work_from(figure_work *w, bool front)
{
    for (int t; (t = take_task(w, front)) >= 0;) write_figure(w, t % w->n, t / w->n);
}

static void *figure_worker(void *arg)
{
    work_from(arg, false);
    return NULL;
}

/* The SVGs begun in order on this thread before any other surface exists
 * (Cairo numbers the SVGs' groups from its count of surfaces, plot.h); one
 * that fails to begin fails its SVG task. */
static void begin_svgs(figure_work *w)
{
    for (int k = 0; k < w->n; k++) {
        w->svg[k] = w->f[k] ? rc_figure_svg_begin(w->f[k], w->figdir) : NULL;
        if (!w->svg[k]) w->nomem[k][TASK_SVG] = !w->f[k] || !strcmp(rc_out_last_error(), "out of memory");
    }
}

/* The line plot of one parameter or each mission's I0 map. Once the SVGs
 * are begun, up to `jobs` threads (this one included) take the files one
 * at a time, each file alone, so the same bytes for any count. An
 * allocation failure in a thread is recorded in this one (rc_out_last_error). */
static int write_figures(const char *dir, const summary *s, int jobs, char *why, size_t nwhy)
{
    if (s->n_eff == 0 || !s->z) return 0;
    figure_work w = { .n = s->n_eff == 1 ? 1 : s->m->n_missions };
    char figdir[4200];
    snprintf(figdir, sizeof figdir, "%s/figures", dir);
    w.figdir = figdir;
    if (rc_out_mkdirs(figdir) != 0) { snprintf(why, nwhy, "cannot create %s", figdir); return -1; }
    for (int k = 0; k < w.n; k++) {
        char name[128], stem[80];
        file_stem(s->m->mission[k], stem, sizeof stem);
        snprintf(name, sizeof name, "sweep-I0-%s", stem);
        w.f[k] = s->n_eff == 1 ? line_figure(s, "sweep-I0", 480) : map_figure(s, k, name, 0);
    }
    rc_text_prepare_wait();
    begin_svgs(&w);
    pthread_mutex_init(&w.lock, NULL);
    w.back = TASK_KINDS * w.n;
    pthread_t th[RC_STUDY_MAX_MISSIONS];
    int nt = 0, want = jobs < TASK_KINDS * w.n ? jobs : TASK_KINDS * w.n;
    if (want > RC_STUDY_MAX_MISSIONS) want = RC_STUDY_MAX_MISSIONS;
    while (nt + 1 < want && pthread_create(&th[nt], NULL, figure_worker, &w) == 0) nt++;
    work_from(&w, true);
    for (int i = 0; i < nt; i++) pthread_join(th[i], NULL);
    pthread_mutex_destroy(&w.lock);
    int bad = 0;
    for (int k = 0; k < w.n; k++) {
        for (int j = 0; j < TASK_KINDS; j++)
            if (w.bad[k][j] && !bad) {
                if (w.nomem[k][j]) rc_out_nomem();
                snprintf(why, nwhy, "%s", w.nomem[k][j] ? "out of memory" : "cannot write the figures"); /* the caller names DIR */
                bad = -1;
            }
        rc_figure_destroy(w.f[k]);
    }
    return bad;
}

void rc_sweep_figures_prepare(void) { rc_text_prepare_start(); }
void rc_sweep_figures_prepared(void) { rc_text_prepare_wait(); }

int rc_sweep_finish(const char *dir, const char *csv_path, const char *meta_text, const rc_sweep_meta *m,
                    const char *date, int jobs, char *why, size_t nwhy)
{
    (void)date;
    why[0] = 0;
    summary s;
    if (summary_init(&s, m) != 0) { snprintf(why, nwhy, "out of memory"); free(s.z); return -1; }
    int bad = read_csv(csv_path, &s, why, nwhy);
    if (!bad) bad = write_figures(dir, &s, jobs, why, nwhy);
    if (!bad && write_json(dir, meta_text, &s) != 0) { snprintf(why, nwhy, "cannot write %s/sweep.json", dir); bad = -1; }
    free(s.z);
    return bad;
}

/* ---- a sweep evaluated in memory (a report's sweep figure) ---- */

struct rc_sweep_plot {
    summary s;
};

rc_sweep_plot *rc_sweep_plot_create(const rc_sweep_meta *m)
{
    rc_sweep_plot *p = calloc(1, sizeof *p);
    if (p && summary_init(&p->s, m) != 0) { free(p->s.z); free(p); return NULL; }
    return p;
}

void rc_sweep_plot_add(rc_sweep_plot *p, long i, const double *x, const rc_study_result *r)
{
    double I0[RC_STUDY_MAX_MISSIONS];
    for (int k = 0; k < p->s.m->n_missions; k++) I0[k] = r->mission[k].index_I0;
    summary_add(&p->s, i, rc_study_status_name(r->status), x, I0);
}

rc_figure *rc_sweep_plot_figure(const rc_sweep_plot *p, int k, const char *name, double w)
{
    if (p->s.n_eff == 0 || !p->s.z) return NULL;
    return p->s.n_eff == 1 ? line_figure(&p->s, name, w) : map_figure(&p->s, k, name, w);
}

void rc_sweep_plot_destroy(rc_sweep_plot *p)
{
    if (!p) return;
    free(p->s.z);
    free(p);
}
