/* SPDX-License-Identifier: GPL-3.0-or-later */
/* "%.Pg" by scaling in long double: |x| times an exact power of ten (10^k is
 * exact in the x87 format's 64-bit significand for k <= 27) is rounded once,
 * so the scaled value is within 2^-64 of its own size (at most 6e-5 for the
 * 10^15 of 15 digits) of the exact one; when its fraction is within 16
 * times that of a half, the digits are left to snprintf, which decides from
 * the exact binary value (and so is everything where long double is not
 * the x87 format or wider). */
#include "numfmt.h"

#include <float.h>
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <string.h>

#define MAX_POW 27

static const long double pow10l_[MAX_POW + 1] = {
    1e0L,  1e1L,  1e2L,  1e3L,  1e4L,  1e5L,  1e6L,  1e7L,  1e8L,  1e9L,  1e10L, 1e11L, 1e12L, 1e13L,
    1e14L, 1e15L, 1e16L, 1e17L, 1e18L, 1e19L, 1e20L, 1e21L, 1e22L, 1e23L, 1e24L, 1e25L, 1e26L, 1e27L,
};

/* a (finite, > 0) times 10^k; false when 10^k is not exact. */
static bool scaled(double a, int k, long double *y)
{
    if (k > MAX_POW || k < -MAX_POW) return false;
    *y = k >= 0 ? (long double)a * pow10l_[k] : (long double)a / pow10l_[-k];
    return true;
}

/* Whether long double arithmetic really carries 64 significant bits at run
 * time: valgrind, for one, computes x87 operations in double precision. */
static bool extended_at_run_time(void)
{
    volatile long double one = 1.0L, tiny = 0x1p-63L;
    return one + tiny != one;
}

/* The prec digits of a rounded to nearest and its decimal exponent; false
 * when the rounding is too close to call (or out of the exact range). */
static bool digits_of(double a, int prec, uint64_t *n, int *x10)
{
    if (LDBL_MANT_DIG < 64 || !extended_at_run_time()) return false;
    const long double lo = pow10l_[prec - 1], hi = pow10l_[prec];
    int X = (int)floor(ilogb(a) * 0.30102999566398120); /* floor(log10 a) or one less */
    long double y;
    for (int tries = 0;; tries++) {
        if (tries > 3 || !scaled(a, prec - 1 - X, &y)) return false;
        if (y >= hi) X++;
        else if (y < lo) X--;
        else break;
    }
    long double whole = floorl(y), frac = y - whole;
    if (fabsl(frac - 0.5L) < hi * 0x1p-60L) return false; /* 16 times the scaling's error */
    uint64_t d = (uint64_t)whole + (frac > 0.5L);
    if ((long double)d >= hi) { d /= 10; X++; } /* 9.99..95 up to 10.0..0 */
    *n = d;
    *x10 = X;
    return true;
}

/* Digits s[0..len) without the zeros at their end (at least one kept). */
static int trimmed(const char *s, int len)
{
    while (len > 1 && s[len - 1] == '0') len--;
    return len;
}

int rc_fmt_g(char *out, size_t n, int prec, double x)
{
    uint64_t d;
    int X;
    if (prec < 1 || prec > 15 || n < 32 || !isfinite(x) || x == 0 || !digits_of(fabs(x), prec, &d, &X))
        return snprintf(out, n, "%.*g", prec, x);
    char dig[16];
    for (int i = prec - 1; i >= 0; i--) { dig[i] = (char)('0' + d % 10); d /= 10; }
    char *p = out;
    if (signbit(x)) *p++ = '-';
    if (X < -4 || X >= prec) { /* d.ddde+XX */
        int len = trimmed(dig, prec);
        *p++ = dig[0];
        if (len > 1) { *p++ = '.'; memcpy(p, dig + 1, (size_t)len - 1); p += len - 1; }
        int e = X < 0 ? -X : X;
        *p++ = 'e';
        *p++ = X < 0 ? '-' : '+';
        if (e >= 100) *p++ = (char)('0' + e / 100);
        *p++ = (char)('0' + e / 10 % 10);
        *p++ = (char)('0' + e % 10);
    } else if (X >= 0) { /* ddd.ddd */
        memcpy(p, dig, (size_t)X + 1);
        p += X + 1;
        int len = trimmed(dig, prec);
        if (len > X + 1) { *p++ = '.'; memcpy(p, dig + X + 1, (size_t)(len - X - 1)); p += len - X - 1; }
    } else { /* 0.000ddd */
        int len = trimmed(dig, prec);
        *p++ = '0';
        *p++ = '.';
        for (int z = 0; z < -X - 1; z++) *p++ = '0';
        memcpy(p, dig, (size_t)len);
        p += len;
    }
    *p = 0;
    return (int)(p - out);
}

void rc_put_g(FILE *f, int prec, double x)
{
    char b[40];
    rc_fmt_g(b, sizeof b, prec, x);
    fputs(b, f);
}
