/* SPDX-License-Identifier: GPL-3.0-or-later */
/* ISO 2631-1 weightings against the test values of conventions.md (ISO
 * 2631-1 Table 3, printed to 3 decimals: tolerance 1e-3 absolute). */
#include "check.h"
#include "ridecomfort/weighting.h"

int main(void)
{
    static const double f[] = { 0.5, 1, 2, 4, 5, 6.3, 8, 10, 16 };
    static const double wk[] = { 0.418, 0.482, 0.531, 0.967, 1.039, 1.054, 1.036, 0.988, 0.768 };
    for (int i = 0; i < 9; i++) CHECK_NEAR(rc_weighting_mag(RC_WK, f[i]), wk[i], 0, 1e-3);
    static const double fd[] = { 1, 2, 4, 8, 16 };
    static const double wd[] = { 1.011, 0.890, 0.512, 0.253, 0.125 };
    for (int i = 0; i < 5; i++) CHECK_NEAR(rc_weighting_mag(RC_WD, fd[i]), wd[i], 0, 1e-3);
    /* band limits: the 0.4 Hz high-pass and the 100 Hz low-pass of
     * Butterworth (Q = 1/sqrt 2) type are 1/sqrt 2 at their corners times
     * the other stages, and vanish far outside */
    CHECK_NEAR(rc_weighting_mag(RC_WD, 0.001), 0, 0, 1e-4);
    CHECK_NEAR(rc_weighting_mag(RC_WK, 1e4), 0, 0, 1e-4);
    /* Wh: ISO 5349-1 Table A.2 weighting factors (3 decimals; the table is
     * for one-third-octave band centres, so 5e-3 absolute) */
    static const double fh[] = { 8, 16, 31.5, 63 };
    static const double wh[] = { 0.873, 0.896, 0.519, 0.256 };
    for (int i = 0; i < 4; i++) CHECK_NEAR(rc_weighting_mag(RC_WH, fh[i]), wh[i], 0, 5e-3);
    CHECK_NEAR(rc_weighting_mag(RC_W_NONE, 3.7), 1, 0, 0);
    rc_weighting w;
    CHECK(rc_weighting_parse("Wk", &w) && w == RC_WK, "parse Wk");
    CHECK(!rc_weighting_parse("wk", &w), "parse is case-sensitive");
    return CHECK_DONE();
}
