/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The road PSD's body, inline for the mission weights' inner loop
 * (mission.c) and behind rc_road_spatial_psd/rc_road_psd_hz (road.c): one
 * definition, so the same operations and bits in both. */
#ifndef RC_COMFORT_ROAD_PRIVATE_H
#define RC_COMFORT_ROAD_PRIVATE_H

#include <math.h>

#include "ridecomfort/road.h"

static inline double rc_road_spatial_psd_inline(const rc_road *r, double n)
{
    if (!(n > 0)) return 0;
    double w = n <= r->n0 ? r->n1 : r->n2;
    return r->S0 * pow(n / r->n0, -w);
}

static inline double rc_road_psd_hz_inline(const rc_road *r, double freq_hz, double speed_mps)
{
    if (freq_hz <= 0) return 0;
    return rc_road_spatial_psd_inline(r, freq_hz / speed_mps) / speed_mps;
}

#endif
