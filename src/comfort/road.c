/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "ridecomfort/road.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

rc_status rc_road_from_class(const char *name, rc_road *out)
{
    static const struct { const char *name; double S0; } paper[] = {
        { "very_good", 4e-6 }, { "good", 16e-6 }, { "average", 64e-6 },
        { "poor", 256e-6 }, { "very_poor", 1024e-6 },
    };
    memset(out, 0, sizeof *out);
    for (size_t i = 0; i < sizeof paper / sizeof *paper; i++)
        if (!strcmp(name, paper[i].name)) {
            snprintf(out->name, sizeof out->name, "%s", name);
            out->S0 = paper[i].S0;
            out->k0 = 1;
            out->n1 = 2;
            out->n2 = 1.5;
            return RC_OK;
        }
    if (name[0] >= 'A' && name[0] <= 'H' && name[1] == 0) {
        /* Gd(n0) = 16e-6 * 4^i m^3 at n0 = 0.1 cycle/m; S(k) = Gd(n) / (2 pi) */
        double Gd = 16e-6 * pow(4, name[0] - 'A');
        snprintf(out->name, sizeof out->name, "ISO 8608 class %s", name);
        out->S0 = Gd / (2 * M_PI);
        out->k0 = 2 * M_PI * 0.1;
        out->n1 = out->n2 = 2;
        return RC_OK;
    }
    return RC_ERR_INPUT;
}

double rc_road_spatial_psd(const rc_road *r, double k)
{
    double n = k <= r->k0 ? r->n1 : r->n2;
    return r->S0 * pow(k / r->k0, -n);
}

double rc_road_psd_hz(const rc_road *r, double freq_hz, double speed_mps)
{
    if (freq_hz <= 0) return 0;
    return 2 * M_PI * rc_road_spatial_psd(r, 2 * M_PI * freq_hz / speed_mps) / speed_mps;
}
