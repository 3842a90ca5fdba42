/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Road PSDs: the paper's Table 2 and ISO 8608 classes, slopes, continuity
 * at k0, and conservation of variance from wavenumber to frequency. */
#include <math.h>

#include "check.h"
#include "ridecomfort/road.h"

int main(void)
{
    rc_road r;
    CHECK(rc_road_from_class("average", &r) == RC_OK, "average");
    CHECK_NEAR(r.S0, 64e-6, 1e-15, 0); /* Table 2 */
    /* log-log slopes -2 below k0 = 1 rad/m and -1.5 above (eq. 18) */
    double s1 = log(rc_road_spatial_psd(&r, 0.2) / rc_road_spatial_psd(&r, 0.1)) / log(2);
    double s2 = log(rc_road_spatial_psd(&r, 8) / rc_road_spatial_psd(&r, 4)) / log(2);
    CHECK_NEAR(s1, -2, 1e-12, 0);
    CHECK_NEAR(s2, -1.5, 1e-12, 0);
    /* continuous at k0, where it equals S0 */
    CHECK_NEAR(rc_road_spatial_psd(&r, 1 - 1e-9), 64e-6, 1e-8, 0);
    CHECK_NEAR(rc_road_spatial_psd(&r, 1 + 1e-9), 64e-6, 1e-8, 0);
    static const char *const paper[] = { "very_good", "good", "average", "poor", "very_poor" };
    for (int i = 0; i < 5; i++) {
        CHECK(rc_road_from_class(paper[i], &r) == RC_OK, "%s", paper[i]);
        CHECK_NEAR(r.S0, 4e-6 * pow(4, i), 1e-12, 0); /* Table 2: 4, 16, 64, 256, 1024 e-6 */
    }
    /* ISO 8608 class C: Gd(n0 = 0.1 cycle/m) = 256e-6 m^3, slope -2 in n */
    CHECK(rc_road_from_class("C", &r) == RC_OK, "C");
    double n0 = 0.1, Gd = 2 * M_PI * rc_road_spatial_psd(&r, 2 * M_PI * n0); /* Gd(n) = 2 pi S(2 pi n) */
    CHECK_NEAR(Gd, 256e-6, 1e-12, 0);
    CHECK_NEAR(2 * M_PI * rc_road_spatial_psd(&r, 2 * M_PI * 0.2), 256e-6 / 4, 1e-12, 0);
    CHECK(rc_road_from_class("I", &r) == RC_ERR_INPUT, "class I does not exist");
    CHECK(rc_road_from_class("medium", &r) == RC_ERR_INPUT, "unknown name");

    /* variance: int_{f1}^{f2} G(f) df = int_{k1}^{k2} S(k) dk with k = 2 pi f / V;
     * closed form of the right side for n = 1.5 above k0:
     * S0 k0^1.5 * 2 (k1^-0.5 - k2^-0.5) */
    rc_road_from_class("average", &r);
    double V = 20, f1 = 5, f2 = 15, k1 = 2 * M_PI * f1 / V, k2 = 2 * M_PI * f2 / V;
    double exact = r.S0 * 2 * (1 / sqrt(k1) - 1 / sqrt(k2));
    double sum = 0;
    int n = 20000;
    for (int i = 0; i < n; i++) { /* midpoint rule, error ~ 1e-9 relative */
        double f = f1 + (i + 0.5) * (f2 - f1) / n;
        sum += rc_road_psd_hz(&r, f, V) * (f2 - f1) / n;
    }
    CHECK_NEAR(sum, exact, 1e-7, 0);
    /* the temporal PSD grows with speed (paper Fig. 5): at 1 Hz, n = 2 region for V > 6.3 m/s:
     * G = 2 pi S0 (2 pi f / V)^-2 / V, proportional to V */
    CHECK_NEAR(rc_road_psd_hz(&r, 1, 35) / rc_road_psd_hz(&r, 1, 20), 35.0 / 20, 1e-12, 0);
    CHECK_NEAR(rc_road_psd_hz(&r, 0, 20), 0, 0, 0);
    return CHECK_DONE();
}
