/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The chunk sums of grid_chunk for four selected outputs (the design
 * engine's), included by frf.c once per vector width: GRID4_NAME the
 * function, GRID4_W its lanes, GRID4_ATTR its target. The sums of a block of
 * GRID4_W frequencies stay in registers over all modes (grid_chunk reloads
 * and stores them for every mode); each lane does the same operations in the
 * same order as grid_single and grid_pair, so the same bits. */
#define GRID4_CAT_(a, b) a##b
#define GRID4_CAT(a, b) GRID4_CAT_(a, b)
#define GRID4_V GRID4_CAT(GRID4_NAME, _vec)

typedef double GRID4_V __attribute__((vector_size(GRID4_W * sizeof(double))));

GRID4_ATTR static void GRID4_NAME(const rc_frf *f, const grid_terms *t, const double *om_all,
                                  double hr[][2][GRID_CHUNK], double hi[][2][GRID_CHUNK])
{
    for (int i0 = 0; i0 < GRID_CHUNK; i0 += GRID4_W) {
        GRID4_V om, zero = { 0 };
        memcpy(&om, &om_all[i0], sizeof om);
        GRID4_V om2 = om * om, xr[4][2], xi[4][2];
        GRID_UNROLL
        for (int j = 0; j < 4; j++) xr[j][0] = xr[j][1] = xi[j][0] = xi[j][1] = zero;
        for (int k = 0; k < f->ns; k++) {
            double a = -creal(f->lam[k]), li = cimag(f->lam[k]);
            if (t->pair[k]) {
                GRID4_V dr = a * a + (li - om) * (li + om), di = 2 * a * om, d = dr * dr + di * di;
                GRID4_V gr = dr / d, gi = -di / d;
                GRID_UNROLL
                for (int jw = 0; jw < 8; jw++) {
                    int j = jw >> 1, w = jw & 1;
                    double C0r = t->ar[j][w][k], C0i = t->ai[j][w][k], C1r = t->br[j][w][k], C1i = t->bi[j][w][k];
                    double C2r = t->cr[j][w][k], C2i = t->ci[j][w][k];
                    GRID4_V nr = (C0r - om2 * C2r) - om * C1i, ni = (C0i - om2 * C2i) + om * C1r;
                    xr[j][w] += nr * gr - ni * gi;
                    xi[j][w] += nr * gi + ni * gr;
                }
                k++;
            } else {
                GRID4_V b = om - li, d = a * a + b * b;
                GRID4_V gr = a / d, gi = -b / d;
                GRID_UNROLL
                for (int jw = 0; jw < 8; jw++) {
                    int j = jw >> 1, w = jw & 1;
                    double Ar = t->ar[j][w][k], Ai = t->ai[j][w][k], Br = t->br[j][w][k], Bi = t->bi[j][w][k];
                    GRID4_V pr = Ar - om * Bi, pi = Ai + om * Br;
                    xr[j][w] += pr * gr - pi * gi;
                    xi[j][w] += pr * gi + pi * gr;
                }
            }
        }
        GRID_UNROLL
        for (int jw = 0; jw < 8; jw++) {
            memcpy(&hr[jw >> 1][jw & 1][i0], &xr[jw >> 1][jw & 1], sizeof om);
            memcpy(&hi[jw >> 1][jw & 1][i0], &xi[jw >> 1][jw & 1], sizeof om);
        }
    }
}

#undef GRID4_V
#undef GRID4_CAT
#undef GRID4_CAT_
