/* SPDX-License-Identifier: GPL-3.0-or-later */
/* ISO 2631-1 Annex A filters: W = Hh Hl Ht Hs (conventions.md). */
#include <complex.h>
#include "ridecomfort/weighting.h"

#include <math.h>
#include <string.h>

typedef rc_weighting_params filter; /* Hz; 0 for a stage at infinity */

static const filter filters[RC_W_COUNT] = {
    [RC_WK] = { 0.4, 100, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91, 1 },
    [RC_WD] = { 0.4, 100, 2.0, 2.0, 0.63, 0, 0, 0, 0, 1 },
    [RC_WC] = { 0.4, 100, 8.0, 8.0, 0.63, 0, 0, 0, 0, 1 },
    [RC_WE] = { 0.4, 100, 1.0, 1.0, 0.63, 0, 0, 0, 0, 1 },
    [RC_WH] = { 6.310, 1258.9, 15.915, 15.915, 0.64, 0, 0, 0, 0, 1 },
};

const rc_weighting_params *rc_weighting_get_params(rc_weighting w)
{
    return (w > RC_W_NONE && w < RC_W_COUNT) ? &filters[w] : NULL;
}

double complex rc_weighting_eval(rc_weighting w, double freq_hz)
{
    if (w <= RC_W_NONE || w >= RC_W_COUNT) return 1;
    const filter *p = &filters[w];
    double complex s = I * 2 * M_PI * freq_hz;
    double w1 = 2 * M_PI * p->f1, w2 = 2 * M_PI * p->f2, w3 = 2 * M_PI * p->f3, w4 = 2 * M_PI * p->f4;
    double complex Hh = s * s / (s * s + M_SQRT2 * w1 * s + w1 * w1);
    double complex Hl = w2 * w2 / (s * s + M_SQRT2 * w2 * s + w2 * w2);
    double complex Ht = (1 + s / w3) / (1 + s / (p->Q4 * w4) + s * s / (w4 * w4));
    double complex Hs = 1;
    if (p->f5 > 0) {
        double w5 = 2 * M_PI * p->f5, w6 = 2 * M_PI * p->f6;
        Hs = (s * s + w5 * s / p->Q5 + w5 * w5) / (s * s + w6 * s / p->Q6 + w6 * w6);
    }
    return p->K * Hh * Hl * Ht * Hs;
}

double rc_weighting_mag(rc_weighting w, double freq_hz) { return cabs(rc_weighting_eval(w, freq_hz)); }

static const char *const names[RC_W_COUNT] = { "none", "Wk", "Wd", "Wc", "We", "Wh" };

const char *rc_weighting_name(rc_weighting w)
{
    return (w >= 0 && w < RC_W_COUNT) ? names[w] : "?";
}

bool rc_weighting_parse(const char *name, rc_weighting *w)
{
    for (int i = 0; i < RC_W_COUNT; i++)
        if (!strcmp(name, names[i])) { *w = (rc_weighting)i; return true; }
    return false;
}
