// SPDX-License-Identifier: GPL-3.0-or-later
// The umbrella header from C++: every declaration has C linkage, so these
// calls link against the C library.
#include <ridecomfort/ridecomfort.h>

#include <cstdio>
#include <cstring>

int main()
{
    int fails = 0;
    // rc_status_str(RC_OK) is "ok" (src/model/status.c)
    if (std::strcmp(rc_status_str(RC_OK), "ok") != 0) fails++;
    rc_mission m = rc_mission_defaults();
    // defaults documented in mission.h: kx = 1.4, kz = 1, 20 Hz
    if (m.kx != 1.4 || m.kz != 1.0 || m.freq_max != 20.0) fails++;
    char v[32];
    std::snprintf(v, sizeof v, "%d.%d.%d", RC_VERSION_MAJOR, RC_VERSION_MINOR, RC_VERSION_PATCH);
    if (std::strcmp(v, RC_VERSION_STRING) != 0) fails++;
    if (fails) std::fprintf(stderr, "%d check(s) failed\n", fails);
    return fails != 0;
}
