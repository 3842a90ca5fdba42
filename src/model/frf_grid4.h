/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The chunk sums of grid_chunk for four selected outputs (the design
 * engine's), included by frf.c once per vector width: GRID4_NAME the
 * function, GRID4_W its lanes, GRID4_ATTR its target, GRID4_FMA(a, b, c) =
 * a b + c and GRID4_FNMA(a, b, c) = c - a b rounded once, GRID4_SET1 a
 * broadcast, GRID4_JW the outputs × inputs summed per pass (registers).
 * Per block of GRID4_W frequencies the modes' factors g first, then the sums
 * over the modes; each lane does the operations of grid_single and
 * grid_pair in their order, so the same bits (a single mode's terms as a
 * pair's with c2 = 0: c0 - om^2 0 = c0 exactly). */
#define GRID4_CAT_(a, b) a##b
#define GRID4_CAT(a, b) GRID4_CAT_(a, b)
#define GRID4_V GRID4_CAT(GRID4_NAME, _vec)
#define GRID4_G GRID4_CAT(GRID4_NAME, _g)

typedef double GRID4_V __attribute__((vector_size(GRID4_W * sizeof(double))));

/* g = 1 / (i om - lam) of a single mode and 1 / D of a pair (grid_single,
 * grid_pair), for each term (a mode alone or a pair) in order. */
GRID4_ATTR static inline int GRID4_G(const rc_frf *f, const grid_terms *t, GRID4_V om, GRID4_V *gr, GRID4_V *gi,
                                     int *at)
{
    int nt = 0;
    for (int k = 0; k < f->ns; k++, nt++) {
        double a = -creal(f->lam[k]), li = cimag(f->lam[k]);
        at[nt] = k;
        if (t->pair[k]) {
            GRID4_V dr = a * a + (li - om) * (li + om), di = 2 * a * om, r = 1 / (dr * dr + di * di);
            gr[nt] = dr * r;
            gi[nt] = -di * r;
            k++;
        } else {
            GRID4_V b = om - li, r = 1 / (a * a + b * b);
            gr[nt] = a * r;
            gi[nt] = -b * r;
        }
    }
    return nt;
}

GRID4_ATTR static void GRID4_NAME(const rc_frf *f, const grid_terms *t, int m, const double *om_all,
                                  double hr[][2][GRID_CHUNK], double hi[][2][GRID_CHUNK])
{
    for (int i0 = 0; i0 < m; i0 += GRID4_W) { /* the blocks that hold the m frequencies */
        GRID4_V om, gr[RC_NS_MAX], gi[RC_NS_MAX], zero = { 0 };
        int at[RC_NS_MAX];
        memcpy(&om, &om_all[i0], sizeof om);
        const GRID4_V om2 = om * om;
        const int nt = GRID4_G(f, t, om, gr, gi, at);
        for (int jw0 = 0; jw0 < 8; jw0 += GRID4_JW) {
            GRID4_V xr[GRID4_JW], xi[GRID4_JW];
            GRID_UNROLL
            for (int q = 0; q < GRID4_JW; q++) xr[q] = xi[q] = zero;
            for (int n = 0; n < nt; n++) {
                const int k = at[n];
                if (t->pair[k]) {
                    GRID_UNROLL
                    for (int q = 0; q < GRID4_JW; q++) {
                        const int j = (jw0 + q) >> 1, w = (jw0 + q) & 1;
                        GRID4_V nr = GRID4_FNMA(om, GRID4_SET1(t->bi[j][w][k]),
                                                GRID4_FNMA(om2, GRID4_SET1(t->cr[j][w][k]), GRID4_SET1(t->ar[j][w][k])));
                        GRID4_V ni = GRID4_FMA(om, GRID4_SET1(t->br[j][w][k]),
                                               GRID4_FNMA(om2, GRID4_SET1(t->ci[j][w][k]), GRID4_SET1(t->ai[j][w][k])));
                        xr[q] = GRID4_FNMA(ni, gi[n], GRID4_FMA(nr, gr[n], xr[q]));
                        xi[q] = GRID4_FMA(ni, gr[n], GRID4_FMA(nr, gi[n], xi[q]));
                    }
                } else {
                    GRID_UNROLL
                    for (int q = 0; q < GRID4_JW; q++) {
                        const int j = (jw0 + q) >> 1, w = (jw0 + q) & 1;
                        GRID4_V pr = GRID4_FNMA(om, GRID4_SET1(t->sbi[j][w][k]), GRID4_SET1(t->sar[j][w][k]));
                        GRID4_V pi = GRID4_FMA(om, GRID4_SET1(t->sbr[j][w][k]), GRID4_SET1(t->sai[j][w][k]));
                        xr[q] = GRID4_FNMA(pi, gi[n], GRID4_FMA(pr, gr[n], xr[q]));
                        xi[q] = GRID4_FMA(pi, gr[n], GRID4_FMA(pr, gi[n], xi[q]));
                    }
                }
            }
            GRID_UNROLL
            for (int q = 0; q < GRID4_JW; q++) {
                memcpy(&hr[(jw0 + q) >> 1][(jw0 + q) & 1][i0], &xr[q], sizeof om);
                memcpy(&hi[(jw0 + q) >> 1][(jw0 + q) & 1][i0], &xi[q], sizeof om);
            }
        }
    }
}

#undef GRID4_G
#undef GRID4_V
#undef GRID4_CAT
#undef GRID4_CAT_
