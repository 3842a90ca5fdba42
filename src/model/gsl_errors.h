/* SPDX-License-Identifier: GPL-3.0-or-later */
/* GSL's error handler, off once for the whole process (gsl_errors.c). */
#ifndef RC_GSL_ERRORS_H
#define RC_GSL_ERRORS_H

/* GSL's error handler off for the rest of the process, set once (any
 * thread, any number of times): GSL's default prints and aborts, and the
 * solvers read GSL's status codes instead. Setting and restoring it around
 * each solve raced between threads (a restored default could abort another
 * thread's solve) and made them share the handler's cache line. */
void rc_gsl_errors_off(void);

#endif
