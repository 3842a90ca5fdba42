/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Plotting: tick generation, log scales, contour extraction on analytic
 * fields, a rendered figure against a reference image, and SVGs begun
 * ahead (rc_figure_svg_begin) against SVGs written one after another. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <cairo.h>

#include "check.h"
#include "numfmt.h"
#include "output.h"
#include "plot.h"

static void test_ticks(void)
{
    rc_ticks t;
    /* 0..20 with about 5 intervals: steps of 5 (1-2-5 rule) */
    rc_ticks_linear(0, 20, 5, false, &t);
    CHECK(t.n_major == 5, "n_major %d", t.n_major);
    for (int i = 0; i < t.n_major; i++) CHECK_NEAR(t.major[i], 5 * i, 0, 1e-12);
    CHECK(!strcmp(t.label[2], "10"), "label '%s'", t.label[2]);
    /* minor ticks every 1 (5 per step of 5), majors excluded: 16 of them */
    CHECK(t.n_minor == 16, "n_minor %d", t.n_minor);
    /* auto range 0.03..0.61 expands to 0..0.7 in steps of 0.1 with one decimal */
    rc_ticks_linear(0.03, 0.61, 6, true, &t);
    CHECK_NEAR(t.lo, 0, 0, 1e-12);
    CHECK_NEAR(t.hi, 0.7, 0, 1e-12);
    CHECK(t.n_major == 8 && !strcmp(t.label[3], "0.3"), "labels %d '%s'", t.n_major, t.label[3]);
    /* negative values use the Unicode minus */
    rc_ticks_linear(-1, 1, 4, false, &t);
    CHECK(!strcmp(t.label[0], "\u22121.0") || !strcmp(t.label[0], "\u22121"), "minus '%s'", t.label[0]);
    /* log 0.1..20: decades 0.1, 1, 10 labelled plainly; minors 0.2..0.9, 2..9, 20 */
    rc_ticks_log(0.1, 20, false, &t);
    CHECK(t.n_major == 3, "log majors %d", t.n_major);
    CHECK_NEAR(t.major[2], 10, 1e-12, 0);
    CHECK(!strcmp(t.label[0], "0.1") && !strcmp(t.label[1], "1"), "log labels '%s' '%s'", t.label[0], t.label[1]);
    CHECK(t.n_minor == 17, "log minors %d", t.n_minor);
    /* wide log range: powers of ten as superscripts */
    rc_ticks_log(1e-7, 1e-2, true, &t);
    CHECK(t.n_major == 6 && strstr(t.label[0], "<sup>") != NULL, "log sup %d '%s'", t.n_major, t.label[0]);
    /* phase axis: multiples of pi/2 */
    rc_ticks_pi(-M_PI, M_PI, &t);
    CHECK(t.n_major == 5, "pi ticks %d", t.n_major);
    CHECK(!strcmp(t.label[4], "\u03c0") && !strcmp(t.label[2], "0"), "pi labels");
}

static void test_contours(void)
{
    enum { N = 41 };
    double x[N], y[N], z[N * N], zl[N * N];
    for (int i = 0; i < N; i++) x[i] = y[i] = -1 + 2.0 * i / (N - 1);
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++) {
            z[j * N + i] = x[i] * x[i] + y[j] * y[j]; /* circles */
            zl[j * N + i] = 3 * x[i] - 0.5;           /* straight lines x = (level + 0.5)/3 */
        }
    rc_segment seg[4 * N * N];
    /* level 0.49: a circle of radius 0.7; linear interpolation of r^2 on a
     * 0.05 grid errs by at most h^2/(8 r) ~ 5e-4 in radius */
    int n = rc_contour_segments(N, N, x, y, z, 0.49, seg, 4 * N * N);
    CHECK(n > 40, "circle segments %d", n);
    double len = 0;
    for (int k = 0; k < n; k++) {
        CHECK_NEAR(hypot(seg[k].x0, seg[k].y0), 0.7, 0, 6e-4);
        len += hypot(seg[k].x1 - seg[k].x0, seg[k].y1 - seg[k].y0);
    }
    CHECK_NEAR(len, 2 * M_PI * 0.7, 2e-3, 0); /* circumference; inscribed chords are shorter by ~h^2 */
    /* a linear field is interpolated exactly */
    n = rc_contour_segments(N, N, x, y, zl, 1.0, seg, 4 * N * N);
    CHECK(n == N - 1, "line segments %d", n);
    for (int k = 0; k < n; k++) {
        CHECK_NEAR(seg[k].x0, 0.5, 0, 1e-12);
        CHECK_NEAR(seg[k].x1, 0.5, 0, 1e-12);
    }
    /* a saddle cell gives two segments; a level outside the field none */
    double sx[2] = { 0, 1 }, sy[2] = { 0, 1 }, sz[4] = { 1, 0, 0, 1 };
    CHECK(rc_contour_segments(2, 2, sx, sy, sz, 0.5, seg, 8) == 2, "saddle");
    CHECK(rc_contour_segments(N, N, x, y, z, 5, seg, 4 * N * N) == 0, "outside");
}

static rc_figure *sample_figure(const char *name)
{
    rc_figure *f = rc_figure_create(name, 360, 240, 1, 2);
    enum { N = 200 };
    double x[N], a[N], b[N], lx[N], ly[N];
    for (int i = 0; i < N; i++) {
        x[i] = 0.1 * i;
        a[i] = 1 + sin(x[i]);
        b[i] = 0.05 * x[i] * x[i];
        lx[i] = 0.1 * pow(200, i / (N - 1.0));
        ly[i] = 1e-4 / (lx[i] * lx[i]);
    }
    rc_panel *p = rc_figure_panel(f, 0, 0);
    rc_panel_title(p, "a) linear");
    rc_panel_x_axis(p, "Frequency [Hz]", "f [Hz]", RC_SCALE_LINEAR, 0, 20);
    rc_panel_y_axis(p, "|<i>H</i><sub>z,f</sub>| [m/s<sup>2</sup>]", "H", RC_SCALE_LINEAR, NAN, NAN);
    rc_panel_series(p, "sine", N, x, a, -1, RC_LINE_SOLID);
    rc_panel_series(p, "parabola", N, x, b, -1, RC_LINE_DASHED);
    rc_panel_vline(p, 2.7, "bounce");
    p = rc_figure_panel(f, 0, 1);
    rc_panel_title(p, "b) log");
    rc_panel_x_axis(p, "Frequency [Hz]", "f [Hz]", RC_SCALE_LOG, 0.1, 20);
    rc_panel_y_axis(p, "PSD [m<sup>2</sup>/Hz]", "G [m^2/Hz]", RC_SCALE_LOG, NAN, NAN);
    rc_panel_series(p, "road", N, lx, ly, -1, RC_LINE_SOLID);
    return f;
}

/* Rendered PNG against tests/data/golden/sample.png: the same fonts and
 * cairo give nearly identical pixels; tolerance: under 0.5 % of the pixels
 * differ by more than 64 levels in any channel (antialiasing, font
 * rasterisation differences). RC_REGEN_GOLDEN=1 rewrites the reference. */
static void test_render(void)
{
    char dir[] = "/tmp/rc-plot-XXXXXX";
    CHECK(mkdtemp(dir) != NULL, "mkdtemp");
    rc_figure *f = sample_figure("sample");
    CHECK(rc_figure_write(f, dir, 100) == 0, "write");
    rc_figure_destroy(f);
    char png[256], golden[1024];
    snprintf(png, sizeof png, "%s/sample.png", dir);
    snprintf(golden, sizeof golden, "%s/tests/data/golden/sample.png", RC_SOURCE_DIR);
    if (getenv("RC_REGEN_GOLDEN")) {
        char cmd[1400];
        snprintf(cmd, sizeof cmd, "cp %s %s", png, golden);
        CHECK(system(cmd) == 0, "copy golden");
    }
    cairo_surface_t *a = cairo_image_surface_create_from_png(png), *b = cairo_image_surface_create_from_png(golden);
    CHECK(cairo_surface_status(a) == CAIRO_STATUS_SUCCESS && cairo_surface_status(b) == CAIRO_STATUS_SUCCESS, "png");
    int w = cairo_image_surface_get_width(a), h = cairo_image_surface_get_height(a);
    CHECK(w == 500 && h == 334, "size %dx%d (360x240 pt at 100 dpi)", w, h);
    CHECK(w == cairo_image_surface_get_width(b) && h == cairo_image_surface_get_height(b), "golden size");
    if (w == cairo_image_surface_get_width(b) && h == cairo_image_surface_get_height(b)) {
        const unsigned char *pa = cairo_image_surface_get_data(a), *pb = cairo_image_surface_get_data(b);
        int sa = cairo_image_surface_get_stride(a), sb = cairo_image_surface_get_stride(b), bad = 0, ink = 0;
        for (int yy = 0; yy < h; yy++)
            for (int xx = 0; xx < w; xx++) {
                int worst = 0;
                for (int c = 0; c < 3; c++) {
                    int d = abs(pa[yy * sa + 4 * xx + c] - pb[yy * sb + 4 * xx + c]);
                    if (d > worst) worst = d;
                }
                bad += worst > 64;
                ink += pa[yy * sa + 4 * xx] < 128;
            }
        CHECK(bad < 0.005 * w * h, "%d pixels differ", bad);
        CHECK(ink > 0.01 * w * h, "figure nearly blank: %d dark pixels", ink);
    }
    cairo_surface_destroy(a);
    cairo_surface_destroy(b);
    /* the CSV holds exactly the drawn points: 3 series of 200 and a marker */
    char csv[256];
    snprintf(csv, sizeof csv, "%s/sample.csv", dir);
    FILE *fc = fopen(csv, "r");
    int lines = 0;
    char buf[512];
    while (fc && fgets(buf, sizeof buf, fc)) lines++;
    if (fc) fclose(fc);
    CHECK(lines == 1 + 600 + 1, "csv lines %d", lines);
    char cmd[512];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    CHECK(system(cmd) == 0, "cleanup");
}

/* Shaded bands: the CSV has every point's value and each band's ends,
 * half-way to the unflagged neighbours (hand-computed below). */
/* DIR/NAME.svg into buf (NUL-terminated); its bytes, -1 when unreadable. */
static long read_svg(const char *dir, const char *name, char *buf, size_t n)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s.svg", dir, name);
    FILE *f = fopen(path, "rb");
    if (!f) return -1;
    size_t k = fread(buf, 1, n - 1, f);
    fclose(f);
    buf[k] = 0;
    return (long)k;
}

/* The number of the SVG's group (id="surfaceN"), replaced by 0 in buf; -1: none. */
static long take_group_number(char *buf)
{
    char *p = strstr(buf, "id=\"surface");
    if (!p) return -1;
    char *digits = p + strlen("id=\"surface"), *end;
    long v = strtol(digits, &end, 10);
    memmove(digits + 1, end, strlen(end) + 1);
    *digits = '0';
    return v;
}

/* Two SVGs begun in order, then drawn in the other order with another
 * surface made between, against the same two written one after another:
 * the files are the same but for the groups' numbers (Cairo's process-wide
 * count of surfaces), and those are one offset apart in both ways. Fails
 * when rc_figure_svg_begin leaves the count elsewhere than writing would. */
static void test_svg_begin(void)
{
    char dir[] = "/tmp/rc-plot-XXXXXX", serial[64], begun[64];
    CHECK(mkdtemp(dir) != NULL, "mkdtemp");
    snprintf(serial, sizeof serial, "%s/serial", dir);
    snprintf(begun, sizeof begun, "%s/begun", dir);
    rc_figure *a = sample_figure("first"), *b = sample_figure("second");
    rc_panel_title(rc_figure_panel(b, 0, 1), "b) log, second");
    CHECK(rc_out_mkdirs(serial) == 0 && rc_out_mkdirs(begun) == 0, "mkdirs");
    CHECK(rc_figure_write_parts(a, serial, 100, RC_FIGURE_SVG) == 0, "serial first");
    CHECK(rc_figure_write_parts(b, serial, 100, RC_FIGURE_SVG) == 0, "serial second");
    rc_figure_svg *ja = rc_figure_svg_begin(a, begun), *jb = rc_figure_svg_begin(b, begun);
    CHECK(ja && jb, "begin");
    cairo_surface_destroy(cairo_image_surface_create(CAIRO_FORMAT_RGB24, 10, 10));
    CHECK(jb && rc_figure_svg_end(jb) == 0, "end second");
    CHECK(ja && rc_figure_svg_end(ja) == 0, "end first");
    static char sa[1 << 20], sb[1 << 20], ba[1 << 20], bb[1 << 20];
    CHECK(read_svg(serial, "first", sa, sizeof sa) > 0 && read_svg(serial, "second", sb, sizeof sb) > 0 &&
          read_svg(begun, "first", ba, sizeof ba) > 0 && read_svg(begun, "second", bb, sizeof bb) > 0, "read");
    long nsa = take_group_number(sa), nsb = take_group_number(sb), nba = take_group_number(ba), nbb = take_group_number(bb);
    CHECK(nsa > 0 && nsb > nsa && nba > 0, "group numbers %ld %ld %ld %ld", nsa, nsb, nba, nbb);
    CHECK(nbb - nba == nsb - nsa, "spacing begun %ld, written one after another %ld", nbb - nba, nsb - nsa);
    CHECK(!strcmp(sa, ba) && !strcmp(sb, bb), "begun SVGs differ from those written one after another");
    rc_figure_destroy(a);
    rc_figure_destroy(b);
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    CHECK(system(cmd) == 0, "cleanup");
}

static void test_flag_bands(void)
{
    rc_figure *f = rc_figure_create("bands", 200, 100, 1, 1);
    rc_panel *p = rc_figure_panel(f, 0, 0);
    /* flagged (v < 0.8): x = 0 (run at the start), 2 and 3, 6 (run at the end) */
    const double x[7] = { 0, 1, 2, 3, 4, 5, 6 }, v[7] = { 0.5, 0.9, 0.7, 0.1, 0.8, 0.95, 0.2 };
    rc_panel_flag_bands(p, "low", "coherence [1]", 7, x, v, 0.8);
    char *buf = NULL;
    size_t len = 0;
    FILE *o = open_memstream(&buf, &len);
    rc_figure_csv(f, o);
    fclose(o);
    /* bands [0, 0.5] (the first point to half-way to x = 1), [1.5, 3.5], [5.5, 6]
     * (0.8 itself is not below the threshold) */
    CHECK(strstr(buf, "0,coherence [1] below 0.8,0,0.5,,band end \n") != NULL, "first band:\n%s", buf);
    CHECK(strstr(buf, "0,coherence [1] below 0.8,1.5,3.5,,band end \n") != NULL, "middle band");
    CHECK(strstr(buf, "0,coherence [1] below 0.8,5.5,6,,band end \n") != NULL, "last band");
    CHECK(strstr(buf, "0,coherence [1],4,0.8,,coherence [1]\n") != NULL, "a value row");
    int rows = 0;
    for (char *c = buf; *c; c++) rows += *c == '\n';
    CHECK(rows == 1 + 7 + 3, "csv rows %d: header, 7 values, 3 bands", rows);
    CHECK(rc_figure_ok(f), "figure ok");
    free(buf);
    rc_figure_destroy(f);
}

/* rc_fmt_g against snprintf's "%.*g" itself (the text every result file
 * had from fprintf): the same string for every precision 1-15 of doubles
 * of every magnitude, of random bit patterns, near powers of ten, of
 * exact halves at the last digit (left to snprintf) and of the values of
 * a sweep's columns. */
static int fmt_mismatches;

static void fmt_one(double x, int prec)
{
    char want[64], got[64];
    snprintf(want, sizeof want, "%.*g", prec, x);
    int n = rc_fmt_g(got, sizeof got, prec, x);
    if ((strcmp(want, got) || n != (int)strlen(want)) && fmt_mismatches++ < 10)
        fprintf(stderr, "rc_fmt_g(%d, %a): '%s', snprintf '%s'\n", prec, x, got, want);
}

static uint64_t rng_state = 0x9e3779b97f4a7c15ULL;

static uint64_t rng(void) /* xorshift64*: the same sequence on every run */
{
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    return rng_state * 2685821657736338717ULL;
}

static void test_numfmt(void)
{
    for (int i = 0; i < 300000; i++) {
        uint64_t bits = rng();
        double x;
        memcpy(&x, &bits, sizeof x);            /* any double, NaN and infinities too */
        double m = ldexp((double)(rng() >> 11), -53) + 0.5;
        double y = ldexp(m, (int)(rng() % 160) - 80); /* 1e-24 .. 1e24 */
        fmt_one(x, 1 + i % 15);
        fmt_one(y, 1 + i % 15);
        fmt_one(-y, 10);
        fmt_one(y, 10);
        fmt_one(y, 15);
    }
    for (int e = -30; e <= 40; e++)
        for (int prec = 1; prec <= 15; prec++) {
            double p = pow(10, e);
            fmt_one(p, prec);
            fmt_one(nextafter(p, 0), prec);
            fmt_one(nextafter(p, INFINITY), prec);
            fmt_one(9.5 * p, prec);
            fmt_one(0.95 * p, prec);
        }
    /* halves: 0.5, 2.5, 1234567890.5 and their neighbours (ties to even in snprintf) */
    for (int k = 0; k < 2000; k++)
        for (int prec = 1; prec <= 15; prec++) {
            double h = (2 * k + 1) * 0.5;
            fmt_one(h, prec);
            fmt_one(nextafter(h, 0), prec);
            fmt_one(ldexp(h, -(k % 12)), prec);
            fmt_one(1234567890.5 + k, prec);
        }
    static const double special[] = { 0.0, -0.0, 1, -1, 0.1, 1e-5, 1e-4, 9.9999999995e-5, 123456789012, 1e15,
                                      4.35e-3, 1.0 / 3, 2.0 / 3, M_PI, 1e-310, 5e-324, 1.7976931348623157e308 };
    for (size_t k = 0; k < sizeof special / sizeof *special; k++)
        for (int prec = 1; prec <= 15; prec++) { fmt_one(special[k], prec); fmt_one(-special[k], prec); }
    CHECK(fmt_mismatches == 0, "%d texts differ from snprintf's", fmt_mismatches);
}

int main(void)
{
    test_numfmt();
    test_ticks();
    test_contours();
    test_render();
    test_svg_begin();
    test_flag_bands();
    return CHECK_DONE();
}
