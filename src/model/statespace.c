/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "statespace.h"

#include <math.h>
#include <string.h>
#include <lapacke.h>

rc_status rc_statespace_build(const rc_linear *lin, rc_statespace *ss)
{
    memset(ss, 0, sizeof *ss);
    const int n = RC_NQ;
    for (int i = 0; i < n; i++)
        if (!rc_coord_is_cyclic(i)) ss->pos[ss->np++] = i;
    const int np = ss->np, ns = np + n, nb = 2 * n + 4;
    ss->ns = ns;
    /* M^-1 [K C K_road C_road] by Cholesky, which also proves M SPD */
    double L[RC_NQ * RC_NQ], B[RC_NQ * (2 * RC_NQ + 4)];
    memcpy(L, lin->M, sizeof L);
    for (int r = 0; r < n; r++) {
        for (int c = 0; c < n; c++) {
            double a = lin->M[r * n + c], b = lin->M[c * n + r];
            if (fabs(a - b) > 1e-12 * (fabs(a) + fabs(b)) + 1e-300) return RC_ERR_NOT_SPD;
            B[r * nb + c] = lin->K[r * n + c];
            B[r * nb + n + c] = lin->C[r * n + c];
        }
        for (int w = 0; w < 2; w++) {
            B[r * nb + 2 * n + w] = lin->K_road[r * 2 + w];
            B[r * nb + 2 * n + 2 + w] = lin->C_road[r * 2 + w];
        }
    }
    if (LAPACKE_dpotrf(LAPACK_ROW_MAJOR, 'L', n, L, n) != 0) return RC_ERR_NOT_SPD;
    if (LAPACKE_dpotrs(LAPACK_ROW_MAJOR, 'L', n, nb, L, n, B, nb) != 0) return RC_ERR_NOT_SPD;
    for (int i = 0; i < np; i++) ss->A[i * ns + np + ss->pos[i]] = 1;
    for (int r = 0; r < n; r++) {
        for (int c = 0; c < np; c++) ss->A[(np + r) * ns + c] = -B[r * nb + ss->pos[c]];
        for (int c = 0; c < n; c++) ss->A[(np + r) * ns + np + c] = -B[r * nb + n + c];
        for (int w = 0; w < 2; w++) {
            ss->B0[(np + r) * 2 + w] = B[r * nb + 2 * n + w];
            ss->B1[(np + r) * 2 + w] = B[r * nb + 2 * n + 2 + w];
        }
    }
    return RC_OK;
}

rc_status rc_statespace_eigen(const rc_statespace *ss, double complex *lam, double complex *V)
{
    const int ns = ss->ns;
    double A[RC_NS_MAX * RC_NS_MAX], wr[RC_NS_MAX], wi[RC_NS_MAX], vr[RC_NS_MAX * RC_NS_MAX], vl[1];
    memcpy(A, ss->A, (size_t)(ns * ns) * sizeof *A);
    if (LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'V', ns, A, ns, wr, wi, vl, 1, vr, ns) != 0)
        return RC_ERR_EIGEN;
    for (int j = 0; j < ns; j++) {
        lam[j] = wr[j] + I * wi[j];
        for (int k = 0; k < ns; k++) {
            if (wi[j] == 0) V[k * ns + j] = vr[k * ns + j];
            else if (wi[j] > 0) V[k * ns + j] = vr[k * ns + j] + I * vr[k * ns + j + 1];
            else V[k * ns + j] = vr[k * ns + j - 1] - I * vr[k * ns + j];
        }
    }
    return RC_OK;
}
