/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Ticks (1-2-5 linear, logarithmic, multiples of pi) and the palette. */
#include "plot_internal.h"

void rc_palette(int index, double rgb[3])
{
    /* Okabe & Ito (2008): black, orange, sky blue, bluish green, vermillion,
     * blue, reddish purple, yellow (yellow last: weak on white) */
    static const unsigned char c[8][3] = {
        { 0, 0, 0 }, { 230, 159, 0 }, { 86, 180, 233 }, { 0, 158, 115 },
        { 213, 94, 0 }, { 0, 114, 178 }, { 204, 121, 167 }, { 240, 228, 66 },
    };
    int i = ((index % 8) + 8) % 8;
    for (int k = 0; k < 3; k++) rgb[k] = c[i][k] / 255.0;
}

static double nice_step(double raw)
{
    double mag = pow(10, floor(log10(raw))), norm = raw / mag;
    double s = norm < 1.5 ? 1 : norm < 3 ? 2 : norm < 7 ? 5 : 10;
    return s * mag;
}

void rc_plot_format_number(double v, double step, char *out, size_t n)
{
    int dec = step >= 1 ? 0 : (int)ceil(-log10(step) - 1e-9);
    if (dec > 6) dec = 6;
    if (fabs(v) < step * 1e-9) v = 0;
    char buf[40];
    snprintf(buf, sizeof buf, "%.*f", dec, fabs(v));
    snprintf(out, n, "%s%s", v < 0 ? "\u2212" : "", buf);
}

void rc_ticks_linear(double lo, double hi, int target, bool expand, rc_ticks *t)
{
    memset(t, 0, sizeof *t);
    if (!(hi > lo)) { hi = lo + 1; lo -= 1; }
    double step = nice_step((hi - lo) / (target > 0 ? target : 5));
    if (expand) {
        lo = floor(lo / step + 1e-9) * step;
        hi = ceil(hi / step - 1e-9) * step;
    }
    t->lo = lo;
    t->hi = hi;
    double m1 = step / (nice_step(step) == step && fmod(step / pow(10, floor(log10(step))), 2) == 0 ? 4 : 5);
    double first = ceil(lo / step - 1e-9) * step;
    for (double v = first; v <= hi + step * 1e-9 && t->n_major < 64; v += step) {
        t->major[t->n_major] = fabs(v) < step * 1e-9 ? 0 : v;
        rc_plot_format_number(v, step, t->label[t->n_major], sizeof t->label[0]);
        t->n_major++;
    }
    double mf = ceil(lo / m1 - 1e-9) * m1;
    for (double v = mf; v <= hi + m1 * 1e-9 && t->n_minor < 256; v += m1) {
        double r = v / step;
        if (fabs(r - round(r)) > 1e-6) t->minor[t->n_minor++] = v;
    }
}

void rc_ticks_log(double lo, double hi, bool expand, rc_ticks *t)
{
    memset(t, 0, sizeof *t);
    if (!(lo > 0)) lo = 1e-12;
    if (!(hi > lo)) hi = lo * 10;
    int d0 = (int)floor(log10(lo) + 1e-9), d1 = (int)ceil(log10(hi) - 1e-9);
    if (expand) { lo = pow(10, d0); hi = pow(10, d1); }
    t->lo = lo;
    t->hi = hi;
    int span = d1 - d0, every = span > 8 ? 2 : 1;
    bool plain_numbers = d0 >= -2 && d1 <= 3;
    for (int d = d0; d <= d1 && t->n_major < 64; d++) {
        double v = pow(10, d);
        if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9) && (d % every) == 0) {
            t->major[t->n_major] = v;
            if (plain_numbers) rc_plot_format_number(v, v < 1 ? v : 1, t->label[t->n_major], sizeof t->label[0]);
            else snprintf(t->label[t->n_major], sizeof t->label[0], "10<sup>%s%d</sup>", d < 0 ? "\u2212" : "", abs(d));
            t->n_major++;
        }
        for (int k = 2; k <= 9 && span <= 8; k++) {
            double m = k * v;
            if (m >= lo && m <= hi && t->n_minor < 256) t->minor[t->n_minor++] = m;
        }
    }
}

void rc_ticks_pi(double lo, double hi, rc_ticks *t)
{
    memset(t, 0, sizeof *t);
    static const char *const names[] = { "\u22122\u03c0", "\u22123\u03c0/2", "\u2212\u03c0", "\u2212\u03c0/2", "0",
                                         "\u03c0/2", "\u03c0", "3\u03c0/2", "2\u03c0" };
    t->lo = lo;
    t->hi = hi;
    for (int k = -4; k <= 4; k++) {
        double v = k * M_PI / 2;
        if (v < lo - 1e-9 || v > hi + 1e-9) continue;
        t->major[t->n_major] = v;
        snprintf(t->label[t->n_major], sizeof t->label[0], "%s", names[k + 4]);
        t->n_major++;
    }
    for (int k = -16; k <= 16; k++) {
        double v = k * M_PI / 8;
        if (v > lo && v < hi && k % 4 != 0 && t->n_minor < 256) t->minor[t->n_minor++] = v;
    }
}
