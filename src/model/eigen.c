/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Eigenvalues and right eigenvectors of a small real matrix without LAPACK's
 * per-call overhead: diagonal balancing by powers of 2 (exact, EISPACK
 * balanc without permutations), Householder reduction to Hessenberg form
 * (orthes) and the Francis double-shift QR with back-substitution (hqr2), as
 * in the public-domain JAMA EigenvalueDecomposition. Only for distinct
 * eigenvalues, each eigenpair checked against the original matrix; the
 * caller falls back to dgeev when either check or the iteration limit fails. */
#include "eigen.h"

#include <math.h>
#include <string.h>

#define EPS 0x1p-52
#define N RC_NS_MAX
#define MAX_ITER_PER_ROOT 60

typedef struct {
    int n;
    double H[N][N];
    double V[N][N]; /* transposed: V[j][i] is component i of column j, so
                     * that the column operations run over contiguous rows */
    double d[N], e[N], ort[N], scale[N];
    /* hqr's iteration, resumable (hqr_next, hqr_reflect): active rows
     * 0..hn, its QR step on rows sl..hn from row sm, next reflection sk,
     * the step's first p, q, r (sp, sq, sr), the reflection's x, y, z, q, r (c) */
    int hn, iter, total, sl, sm, sk;
    double norm, exshift, sp, sq, sr, c[5];
} eig;

/* EISPACK balanc, scaling only: B = D^-1 A D with D a diagonal of powers of 2. */
static void balance(eig *s)
{
    const int n = s->n;
    for (int i = 0; i < n; i++) s->scale[i] = 1;
    for (int sweep = 0; sweep < 100; sweep++) {
        bool noconv = false;
        for (int i = 0; i < n; i++) {
            double c = 0, r = 0;
            for (int j = 0; j < n; j++)
                if (j != i) { c += fabs(s->H[j][i]); r += fabs(s->H[i][j]); }
            if (c == 0 || r == 0) continue;
            double g = r / 2, f = 1, sum = c + r;
            while (c < g) { f *= 2; c *= 4; }
            g = r * 2;
            while (c >= g) { f /= 2; c /= 4; }
            if ((c + r) / f < 0.95 * sum) {
                s->scale[i] *= f;
                noconv = true;
                for (int j = 0; j < n; j++) s->H[i][j] /= f;
                for (int j = 0; j < n; j++) s->H[j][i] *= f;
            }
        }
        if (!noconv) break;
    }
}

/* Householder reduction to upper Hessenberg form, transformations in V. */
static void orthes(eig *s)
{
    const int n = s->n, high = n - 1;
    double (*H)[N] = s->H, (*V)[N] = s->V, *ort = s->ort;
    for (int m = 1; m <= high - 1; m++) {
        double scale = 0;
        for (int i = m; i <= high; i++) scale += fabs(H[i][m - 1]);
        if (scale == 0) continue;
        double h = 0;
        for (int i = high; i >= m; i--) {
            ort[i] = H[i][m - 1] / scale;
            h += ort[i] * ort[i];
        }
        double g = sqrt(h);
        if (ort[m] > 0) g = -g;
        h -= ort[m] * g;
        ort[m] -= g;
        for (int j = m; j < n; j++) {
            double f = 0;
            for (int i = high; i >= m; i--) f += ort[i] * H[i][j];
            f /= h;
            for (int i = m; i <= high; i++) H[i][j] -= f * ort[i];
        }
        for (int i = 0; i <= high; i++) {
            double f = 0;
            for (int j = high; j >= m; j--) f += ort[j] * H[i][j];
            f /= h;
            for (int j = m; j <= high; j++) H[i][j] -= f * ort[j];
        }
        ort[m] *= scale;
        H[m][m - 1] = scale * g;
    }
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) V[j][i] = i == j ? 1.0 : 0.0;
    for (int m = high - 1; m >= 1; m--) {
        if (H[m][m - 1] == 0) continue;
        for (int i = m + 1; i <= high; i++) ort[i] = H[i][m - 1];
        for (int j = m; j <= high; j++) {
            double g = 0;
            for (int i = m; i <= high; i++) g += ort[i] * V[j][i];
            g = (g / ort[m]) / H[m][m - 1]; /* double division avoids underflow */
            for (int i = m; i <= high; i++) V[j][i] += g * ort[i];
        }
    }
}

static void cdiv(double xr, double xi, double yr, double yi, double *qr, double *qi)
{
    if (fabs(yr) > fabs(yi)) {
        double r = yi / yr, d = yr + r * yi;
        *qr = (xr + r * xi) / d;
        *qi = (xi - r * xr) / d;
    } else {
        double r = yr / yi, d = yi + r * yr;
        *qr = (r * xr + xi) / d;
        *qi = (r * xi - xr) / d;
    }
}

/* A real pair of roots at (n-1, n): rotate it to upper triangular form. */
static void real_pair(eig *s, int n, double p, double w, double z, double x)
{
    double (*H)[N] = s->H, (*V)[N] = s->V;
    const int nn = s->n;
    z = p >= 0 ? p + z : p - z;
    s->d[n - 1] = x + z;
    s->d[n] = z != 0 ? x - w / z : s->d[n - 1];
    s->e[n - 1] = s->e[n] = 0;
    x = H[n][n - 1];
    double sc = fabs(x) + fabs(z), pp = x / sc, q = z / sc, r = sqrt(pp * pp + q * q);
    pp /= r;
    q /= r;
    for (int j = n - 1; j < nn; j++) {
        z = H[n - 1][j];
        H[n - 1][j] = q * z + pp * H[n][j];
        H[n][j] = q * H[n][j] - pp * z;
    }
    for (int i = 0; i <= n; i++) {
        z = H[i][n - 1];
        H[i][n - 1] = q * z + pp * H[i][n];
        H[i][n] = q * H[i][n] - pp * z;
    }
    for (int i = 0; i < nn; i++) {
        z = V[n - 1][i];
        V[n - 1][i] = q * z + pp * V[n][i];
        V[n][i] = q * V[n][i] - pp * z;
    }
}

/* The reflection of step k of qr_step applied to columns k..k+2 (k..k+1
 * when last) of the transformations, over contiguous rows of s->V. */
static void reflect_v(eig *s, int k, bool notlast, double x, double y, double z, double q, double r)
{
    const int nn = s->n;
    double *v0 = s->V[k], *v1 = s->V[k + 1], *v2 = s->V[k + 2 < N ? k + 2 : k];
    if (notlast)
        for (int i = 0; i < nn; i++) {
            double p = x * v0[i] + y * v1[i];
            p += z * v2[i];
            v2[i] -= p * r;
            v0[i] -= p;
            v1[i] -= p * q;
        }
    else
        for (int i = 0; i < nn; i++) {
            double p = x * v0[i] + y * v1[i];
            v0[i] -= p;
            v1[i] -= p * q;
        }
}

/* The start of a double-shift QR step on rows l..n (shifts from x, y, w):
 * the row sm where it begins and its first reflection's p, q, r. */
static void qr_start(eig *s, int l, int n, double x, double y, double w)
{
    double (*H)[N] = s->H;
    double p = 0, q = 0, r = 0, z;
    int m = n - 2;
    for (;; m--) {
        z = H[m][m];
        r = x - z;
        double sv = y - z;
        p = (r * sv - w) / H[m + 1][m] + H[m][m + 1];
        q = H[m + 1][m + 1] - z - r - sv;
        r = H[m + 2][m + 1];
        sv = fabs(p) + fabs(q) + fabs(r);
        p /= sv;
        q /= sv;
        r /= sv;
        if (m == l) break;
        if (fabs(H[m][m - 1]) * (fabs(q) + fabs(r)) <
            EPS * (fabs(p) * (fabs(H[m - 1][m - 1]) + fabs(z) + fabs(H[m + 1][m + 1]))))
            break;
    }
    for (int i = m + 2; i <= n; i++) {
        H[i][i - 2] = 0;
        if (i > m + 2) H[i][i - 3] = 0;
    }
    s->sl = l;
    s->sm = s->sk = m;
    s->sp = p;
    s->sq = q;
    s->sr = r;
}

/* The coefficients of reflection sk of the current QR step into s->c
 * (x, y, z, q, r); false when it is skipped (a zero column). */
static bool reflect_coef(eig *s)
{
    double (*H)[N] = s->H;
    const int n = s->hn, k = s->sk, m = s->sm;
    const bool notlast = k != n - 1;
    double p = s->sp, q = s->sq, r = s->sr, x = 0;
    if (k != m) {
        p = H[k][k - 1];
        q = H[k + 1][k - 1];
        r = notlast ? H[k + 2][k - 1] : 0.0;
        x = fabs(p) + fabs(q) + fabs(r);
        if (x == 0) return false;
        p /= x;
        q /= x;
        r /= x;
    }
    double sv = sqrt(p * p + q * q + r * r);
    if (p < 0) sv = -sv;
    if (sv == 0) return false;
    if (k != m) H[k][k - 1] = -sv * x;
    else if (s->sl != m) H[k][k - 1] = -H[k][k - 1];
    p += sv;
    s->c[0] = p / sv;
    s->c[1] = q / sv;
    s->c[2] = r / sv;
    s->c[3] = q / p;
    s->c[4] = r / p;
    return true;
}

/* Reflection sk applied to the rows and columns of H and to V. */
static void reflect_apply(eig *s)
{
    double (*H)[N] = s->H;
    const int nn = s->n, n = s->hn, k = s->sk;
    const bool notlast = k != n - 1;
    const double x = s->c[0], y = s->c[1], z = s->c[2], q = s->c[3], r = s->c[4];
    for (int j = k; j < nn; j++) {
        double p = H[k][j] + q * H[k + 1][j];
        if (notlast) {
            p += r * H[k + 2][j];
            H[k + 2][j] -= p * z;
        }
        H[k][j] -= p * x;
        H[k + 1][j] -= p * y;
    }
    int top = n < k + 3 ? n : k + 3;
    for (int i = 0; i <= top; i++) {
        double p = x * H[i][k] + y * H[i][k + 1];
        if (notlast) {
            p += z * H[i][k + 2];
            H[i][k + 2] -= p * r;
        }
        H[i][k] -= p;
        H[i][k + 1] -= p * q;
    }
    reflect_v(s, k, notlast, x, y, z, q, r);
}

/* Past reflection sk: false when the step is done. */
static bool reflect_next(eig *s) { return s->sk++ != s->hn - 1; }

/* Reflection sk of the current QR step; false when the step is done. */
static bool hqr_reflect(eig *s)
{
    if (reflect_coef(s)) reflect_apply(s);
    return reflect_next(s);
}

/* Shifts of the next QR step on rows l..n (exceptional ones at 10, 30). */
static void qr_shift(eig *s, int l, int n)
{
    double (*H)[N] = s->H;
    double x = H[n][n], y = H[n - 1][n - 1], w = H[n][n - 1] * H[n - 1][n];
    if (s->iter == 10) { /* Wilkinson's ad hoc shift */
        s->exshift += x;
        for (int i = 0; i <= n; i++) H[i][i] -= x;
        double sv = fabs(H[n][n - 1]) + fabs(H[n - 1][n - 2]);
        x = y = 0.75 * sv;
        w = -0.4375 * sv * sv;
    }
    if (s->iter == 30) { /* MATLAB's ad hoc shift */
        double sv = (y - x) / 2;
        sv = sv * sv + w;
        if (sv > 0) {
            sv = sqrt(sv);
            if (y < x) sv = -sv;
            sv = x - w / ((y - x) / 2 + sv);
            for (int i = 0; i <= n; i++) H[i][i] -= sv;
            s->exshift += sv;
            x = y = w = 0.964;
        }
    }
    s->iter++;
    qr_start(s, l, n, x, y, w);
}

/* Two roots at (n-1, n): a real pair rotated to triangular form, or a complex one. */
static void deflate_pair(eig *s, int n)
{
    double (*H)[N] = s->H;
    double w = H[n][n - 1] * H[n - 1][n], p = (H[n - 1][n - 1] - H[n][n]) / 2, q = p * p + w;
    double z = sqrt(fabs(q));
    H[n][n] += s->exshift;
    H[n - 1][n - 1] += s->exshift;
    double x = H[n][n];
    if (q >= 0) {
        real_pair(s, n, p, w, z, x);
    } else {
        s->d[n - 1] = s->d[n] = x + p;
        s->e[n - 1] = z;
        s->e[n] = -z;
    }
}

static void hqr_init(eig *s, double norm)
{
    s->hn = s->n - 1;
    s->iter = s->total = 0;
    s->exshift = 0;
    s->norm = norm;
}

/* Francis QR to quasi-triangular form, eigenvalues in d + i e: the roots
 * that split off at the bottom, until a QR step is due (1, set up for
 * hqr_reflect), all roots are found (0) or the iteration limit is hit (-1). */
static int hqr_next(eig *s)
{
    double (*H)[N] = s->H;
    while (s->hn >= 0) {
        const int n = s->hn;
        int l = n;
        for (; l > 0; l--) {
            double sv = fabs(H[l - 1][l - 1]) + fabs(H[l][l]);
            if (sv == 0) sv = s->norm;
            if (fabs(H[l][l - 1]) < EPS * sv) break;
        }
        if (l == n) {
            H[n][n] += s->exshift;
            s->d[n] = H[n][n];
            s->e[n] = 0;
            s->hn--;
            s->iter = 0;
        } else if (l == n - 1) {
            deflate_pair(s, n);
            s->hn -= 2;
            s->iter = 0;
        } else {
            if (++s->total > MAX_ITER_PER_ROOT * s->n) return -1;
            qr_shift(s, l, n);
            return 1;
        }
    }
    return 0;
}

static bool hqr(eig *s, double norm)
{
    hqr_init(s, norm);
    int st;
    while ((st = hqr_next(s)) > 0)
        while (hqr_reflect(s)) continue;
    return st == 0;
}

/* hqr of cnt problems side by side: one reflection of each in turn, so that
 * their independent chains of divisions and roots overlap; each problem's
 * operations are those of hqr alone, in its order. ok[i] as hqr's answer. */
static void hqr_n(int cnt, eig *const *s, const double *norm, bool *ok)
{
    int st[RC_EIGEN_BATCH_MAX], live = 0;
    for (int i = 0; i < cnt; i++) {
        hqr_init(s[i], norm[i]);
        st[i] = hqr_next(s[i]);
        live += st[i] > 0;
    }
    bool apply[RC_EIGEN_BATCH_MAX];
    while (live > 0) {
        for (int i = 0; i < cnt; i++) apply[i] = st[i] > 0 && reflect_coef(s[i]);
        for (int i = 0; i < cnt; i++)
            if (apply[i]) reflect_apply(s[i]);
        for (int i = 0; i < cnt; i++)
            if (st[i] > 0 && !reflect_next(s[i]) && (st[i] = hqr_next(s[i])) <= 0) live--;
    }
    for (int i = 0; i < cnt; i++) ok[i] = st[i] == 0;
}

/* Back-substitution of the real eigenvector of root n in the triangular form. */
static void back_real(eig *s, int n, double norm)
{
    double (*H)[N] = s->H;
    double p = s->d[n], z = 0, sv = 0;
    int l = n;
    H[n][n] = 1;
    for (int i = n - 1; i >= 0; i--) {
        double w = H[i][i] - p, r = 0;
        for (int j = l; j <= n; j++) r += H[i][j] * H[j][n];
        if (s->e[i] < 0) {
            z = w;
            sv = r;
            continue;
        }
        l = i;
        if (s->e[i] == 0) {
            H[i][n] = w != 0 ? -r / w : -r / (EPS * norm);
        } else {
            double x = H[i][i + 1], y = H[i + 1][i];
            double q = (s->d[i] - p) * (s->d[i] - p) + s->e[i] * s->e[i];
            double t = (x * sv - z * r) / q;
            H[i][n] = t;
            H[i + 1][n] = fabs(x) > fabs(z) ? (-r - w * t) / x : (-sv - y * t) / z;
        }
        double t = fabs(H[i][n]);
        if ((EPS * t) * t > 1)
            for (int j = i; j <= n; j++) H[j][n] /= t;
    }
}

/* The same for the complex pair (n-1, n), q = e[n] < 0. */
static void back_complex(eig *s, int n, double norm)
{
    double (*H)[N] = s->H;
    double p = s->d[n], q = s->e[n], z = 0, r = 0, sv = 0;
    int l = n - 1;
    if (fabs(H[n][n - 1]) > fabs(H[n - 1][n])) {
        H[n - 1][n - 1] = q / H[n][n - 1];
        H[n - 1][n] = -(H[n][n] - p) / H[n][n - 1];
    } else {
        cdiv(0, -H[n - 1][n], H[n - 1][n - 1] - p, q, &H[n - 1][n - 1], &H[n - 1][n]);
    }
    H[n][n - 1] = 0;
    H[n][n] = 1;
    for (int i = n - 2; i >= 0; i--) {
        double ra = 0, sa = 0;
        for (int j = l; j <= n; j++) {
            ra += H[i][j] * H[j][n - 1];
            sa += H[i][j] * H[j][n];
        }
        double w = H[i][i] - p;
        if (s->e[i] < 0) {
            z = w;
            r = ra;
            sv = sa;
            continue;
        }
        l = i;
        if (s->e[i] == 0) {
            cdiv(-ra, -sa, w, q, &H[i][n - 1], &H[i][n]);
        } else {
            double x = H[i][i + 1], y = H[i + 1][i];
            double vr = (s->d[i] - p) * (s->d[i] - p) + s->e[i] * s->e[i] - q * q;
            double vi = (s->d[i] - p) * 2.0 * q;
            if (vr == 0 && vi == 0)
                vr = EPS * norm * (fabs(w) + fabs(q) + fabs(x) + fabs(y) + fabs(z));
            cdiv(x * r - z * ra + q * sa, x * sv - z * sa - q * ra, vr, vi, &H[i][n - 1], &H[i][n]);
            if (fabs(x) > fabs(z) + fabs(q)) {
                H[i + 1][n - 1] = (-ra - w * H[i][n - 1] + q * H[i][n]) / x;
                H[i + 1][n] = (-sa - w * H[i][n] - q * H[i][n - 1]) / x;
            } else {
                cdiv(-r - y * H[i][n - 1], -sv - y * H[i][n], z, q, &H[i + 1][n - 1], &H[i + 1][n]);
            }
        }
        double t = rc_fmax(fabs(H[i][n - 1]), fabs(H[i][n]));
        if ((EPS * t) * t > 1)
            for (int j = i; j <= n; j++) {
                H[j][n - 1] /= t;
                H[j][n] /= t;
            }
    }
}

/* Eigenvectors of the quasi-triangular form, transformed back by V. */
static void vectors(eig *s, double norm)
{
    const int nn = s->n;
    for (int n = nn - 1; n >= 0; n--) {
        if (s->e[n] == 0) back_real(s, n, norm);
        else if (s->e[n] < 0) back_complex(s, n, norm);
    }
    double (*H)[N] = s->H, (*V)[N] = s->V;
    for (int j = nn - 1; j >= 0; j--) {
        double z[N] = { 0 };
        for (int k = 0; k <= j; k++)
            for (int i = 0; i < nn; i++) z[i] += V[k][i] * H[k][j];
        for (int i = 0; i < nn; i++) V[j][i] = z[i];
    }
}

static double cnorm1(double complex z) { return fabs(creal(z)) + fabs(cimag(z)); }

/* |A v - lam v| small against |A| |v| for every pair (catches a failed QR);
 * |.| of a complex number as |re| + |im|, within a factor sqrt 2 of the
 * modulus. Row i of the residuals of all pairs at once: the real and
 * imaginary parts of the checked columns of V's row j side by side as
 * doubles, each sum in the order of the pair-by-pair loop, so that it
 * vectorises across pairs. The second of a conjugate pair is not checked:
 * rc_eigen_small makes its lam and v the exact conjugates of the first's,
 * so its residual is the exact conjugate of the first's (A real). */
static bool check(int n, const double *A, const double complex *lam, const double complex *V)
{
    double anorm = 0, vmax[N], rmax[N], W[N][2 * N];
    int col[N], nk = 0;
    for (int k = 0; k < n; k++)
        if (cimag(lam[k]) >= 0) col[nk++] = k;
    for (int i = 0; i < n; i++) {
        double r = 0;
        for (int j = 0; j < n; j++) r += fabs(A[i * n + j]);
        anorm = rc_fmax(anorm, r);
    }
    for (int c = 0; c < nk; c++) {
        vmax[c] = 0;
        rmax[c] = 0;
        for (int i = 0; i < n; i++) {
            double complex v = V[i * n + col[c]];
            vmax[c] = rc_fmax(vmax[c], cnorm1(v));
            W[i][2 * c] = creal(v);
            W[i][2 * c + 1] = cimag(v);
        }
        if (!(vmax[c] > 0) || !isfinite(vmax[c])) return false;
    }
    for (int i = 0; i < n; i++) {
        double acc[2 * N];
        for (int c = 0; c < nk; c++) {
            const double lr = creal(lam[col[c]]), li = cimag(lam[col[c]]), vr = W[i][2 * c], vi = W[i][2 * c + 1];
            acc[2 * c] = -(lr * vr - li * vi);
            acc[2 * c + 1] = -(lr * vi + li * vr);
        }
        for (int j = 0; j < n; j++) {
            const double a = A[i * n + j], *v = W[j];
            for (int c = 0; c < 2 * nk; c++) acc[c] += a * v[c];
        }
        for (int c = 0; c < nk; c++) rmax[c] = rc_fmax(rmax[c], fabs(acc[2 * c]) + fabs(acc[2 * c + 1]));
    }
    for (int c = 0; c < nk; c++)
        if (!(rmax[c] <= 1e-10 * (anorm + cnorm1(lam[col[c]])) * vmax[c])) return false;
    return true;
}

/* Every eigenvalue apart from the others by 1e-6 of the largest: then each
 * eigenvector is well determined and the modal solve well conditioned;
 * repeated or nearly repeated roots are left to dgeev. */
static bool distinct(const eig *s)
{
    double big = 0;
    for (int i = 0; i < s->n; i++) big = rc_fmax(big, fabs(s->d[i]) + fabs(s->e[i]));
    for (int i = 0; i < s->n; i++)
        for (int j = i + 1; j < s->n; j++)
            if (!(fabs(s->d[i] - s->d[j]) + fabs(s->e[i] - s->e[j]) > 1e-6 * big)) return false;
    return true;
}

/* Balanced Hessenberg form of A in *s and its norm; false for bad input. */
static bool prepare(eig *s, int n, const double *A, double *norm)
{
    if (n < 1 || n > N) return false;
    s->n = n;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            s->H[i][j] = A[i * n + j];
            if (!isfinite(s->H[i][j])) return false;
        }
    balance(s);
    orthes(s);
    *norm = 0;
    for (int i = 0; i < n; i++)
        for (int j = i > 0 ? i - 1 : 0; j < n; j++) *norm += fabs(s->H[i][j]);
    return true;
}

/* After hqr: the eigenvectors, scaled and checked, into lam and V. */
static bool finish(eig *s, double norm, const double *A, double complex *lam, double complex *V)
{
    const int n = s->n;
    if (norm == 0 || !distinct(s)) return false;
    vectors(s, norm);
    for (int j = 0; j < n; j++) {
        lam[j] = s->d[j] + I * s->e[j];
        for (int k = 0; k < n; k++) {
            double sc = s->scale[k];
            if (s->e[j] == 0) V[k * n + j] = sc * s->V[j][k];
            else if (s->e[j] > 0) V[k * n + j] = sc * s->V[j][k] + I * (sc * s->V[j + 1][k]);
            else V[k * n + j] = sc * s->V[j - 1][k] - I * (sc * s->V[j][k]);
        }
    }
    /* each vector scaled by a power of 2 (exactly) to a largest |re| + |im|
     * in [0.5, 1), as comparable in size as dgeev's unit vectors */
    for (int j = 0; j < n; j++) {
        double big = 0;
        for (int k = 0; k < n; k++) big = rc_fmax(big, fabs(creal(V[k * n + j])) + fabs(cimag(V[k * n + j])));
        int e;
        if (!(big > 0) || !isfinite(big)) return false;
        frexp(big, &e);
        double sc = ldexp(1, -e); /* a power of 2: the products are exact */
        for (int k = 0; k < n; k++) V[k * n + j] = creal(V[k * n + j]) * sc + I * (cimag(V[k * n + j]) * sc);
    }
    return check(n, A, lam, V);
}

bool rc_eigen_small(int n, const double *A, double complex *lam, double complex *V)
{
    eig s;
    double norm;
    if (!prepare(&s, n, A, &norm) || !hqr(&s, norm)) return false;
    return finish(&s, norm, A, lam, V);
}

void rc_eigen_small_n(int cnt, const int *n, const double *const *A, double complex *const *lam,
                      double complex *const *V, bool *ok)
{
    eig s[RC_EIGEN_BATCH_MAX], *live[RC_EIGEN_BATCH_MAX];
    double norm[RC_EIGEN_BATCH_MAX];
    int idx[RC_EIGEN_BATCH_MAX], m = 0;
    bool conv[RC_EIGEN_BATCH_MAX];
    for (int i = 0; i < cnt; i++) {
        ok[i] = false;
        if (i < RC_EIGEN_BATCH_MAX && prepare(&s[i], n[i], A[i], &norm[m])) {
            live[m] = &s[i];
            idx[m++] = i;
        }
    }
    hqr_n(m, live, norm, conv);
    for (int j = 0; j < m; j++) {
        const int i = idx[j];
        ok[i] = conv[j] && finish(&s[i], norm[j], A[i], lam[i], V[i]);
    }
}
