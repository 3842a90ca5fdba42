/* SPDX-License-Identifier: GPL-3.0-or-later */
/* printf's "%.Pg" of a double, the same text, without printf's
 * multi-precision path for the numbers of result files. */
#ifndef RC_OUTPUT_NUMFMT_H
#define RC_OUTPUT_NUMFMT_H

#include <stddef.h>
#include <stdio.h>

/* What snprintf(out, n, "%.*g", prec, x) writes (prec 1 to 15, n at least
 * 32); its length. In the default rounding mode. */
int rc_fmt_g(char *out, size_t n, int prec, double x);

/* fputs of rc_fmt_g's text. */
void rc_put_g(FILE *f, int prec, double x);

#endif
