/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Minimal test helpers: every check states its own tolerance. */
#ifndef RC_TEST_CHECK_H
#define RC_TEST_CHECK_H

#include <math.h>
#include <stdio.h>

static int check_failures;

#define CHECK(cond, ...) do { \
    if (!(cond)) { check_failures++; fprintf(stderr, "%s:%d: FAIL: %s: ", __FILE__, __LINE__, #cond); \
                   fprintf(stderr, __VA_ARGS__); fputc('\n', stderr); } } while (0)

/* |got - want| <= atol + rtol*|want| */
#define CHECK_NEAR(got, want, rtol, atol) do { \
    double g_ = (got), w_ = (want); \
    if (!(fabs(g_ - w_) <= (atol) + (rtol) * fabs(w_))) { check_failures++; \
        fprintf(stderr, "%s:%d: FAIL: %s = %.12g, expected %.12g (rtol %g, atol %g)\n", \
                __FILE__, __LINE__, #got, g_, w_, (double)(rtol), (double)(atol)); } } while (0)

#define CHECK_DONE() (check_failures ? (fprintf(stderr, "%d check(s) failed\n", check_failures), 1) : 0)

#endif
