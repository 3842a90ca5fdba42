/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "gsl_errors.h"

#include <pthread.h>
#include <gsl/gsl_errno.h>

static void errors_off(void) { gsl_set_error_handler_off(); }

void rc_gsl_errors_off(void)
{
    static pthread_once_t once = PTHREAD_ONCE_INIT;
    pthread_once(&once, errors_off);
}
