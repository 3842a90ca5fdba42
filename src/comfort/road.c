/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Road roughness: one PSD model per cycle/m for the paper's classes, ISO 8608
 * and explicit parameters (conventions.md, Road). */
#include "ridecomfort/road.h"
#include "road_private.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static void set_road(rc_road *out, const char *name, double S0, double n0, double n1, double n2)
{
    snprintf(out->name, sizeof out->name, "%s", name);
    out->S0 = S0;
    out->n0 = n0;
    out->n1 = n1;
    out->n2 = n2;
}

rc_status rc_road_from_class(const char *name, rc_road *out)
{
    /* paper Table 2 (ISO/TC108 draft class centres), m^3 at 1/(2 pi) cycle/m */
    static const struct { const char *name; double S0; } paper[] = {
        { "very_good", 4e-6 }, { "good", 16e-6 }, { "average", 64e-6 },
        { "poor", 256e-6 }, { "very_poor", 1024e-6 },
    };
    memset(out, 0, sizeof *out);
    for (size_t i = 0; i < sizeof paper / sizeof *paper; i++)
        if (!strcmp(name, paper[i].name)) {
            set_road(out, name, paper[i].S0, RC_ROAD_OMEGA0, 2, 1.5);
            return RC_OK;
        }
    if (name[0] >= 'A' && name[0] <= 'H' && name[1] == 0) {
        char label[32];
        snprintf(label, sizeof label, "ISO 8608 class %s", name);
        /* ISO 8608 class centres Gd(n0) = 16e-6 * 4^i m^3 at n0 = 0.1 cycle/m */
        set_road(out, label, 16e-6 * pow(4, name[0] - 'A'), 0.1, 2, 2);
        return RC_OK;
    }
    return RC_ERR_INPUT;
}

double rc_road_spatial_psd(const rc_road *r, double n) { return rc_road_spatial_psd_inline(r, n); }

double rc_road_wavenumber_psd(const rc_road *r, double k)
{
    return rc_road_spatial_psd(r, k / (2 * M_PI)) / (2 * M_PI);
}

double rc_road_psd_hz(const rc_road *r, double freq_hz, double speed_mps)
{
    return rc_road_psd_hz_inline(r, freq_hz, speed_mps);
}

double rc_road_reference_level(const rc_road *r) { return rc_road_spatial_psd(r, RC_ROAD_OMEGA0); }
