/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Allocation-failure injection (-Dalloc_fail=true): ridecomfort-allocfail is
 * linked from our static libraries with -Wl,--wrap=malloc,calloc,realloc,strdup,
 * so every allocation in OUR objects comes here, while the shared libraries
 * (libyaml, Cairo, Pango, GSL, ...) keep the real allocator. With
 * RC_ALLOC_FAIL=N the Nth allocation (counted from 1, in every thread) returns
 * NULL; every other one succeeds. RC_ALLOC_COUNT=1 prints the number of
 * allocations at exit ("allocations: K"), to size a sweep. */
#include <execinfo.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void *__real_malloc(size_t n);
void *__real_calloc(size_t k, size_t n);
void *__real_realloc(void *p, size_t n);
char *__real_strdup(const char *s);
void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t k, size_t n);
void *__wrap_realloc(void *p, size_t n);
char *__wrap_strdup(const char *s);

static atomic_long count;
static long fail_at = -1; /* -1: not read yet; 0: never */

static void report_count(void) { fprintf(stderr, "allocations: %ld\n", atomic_load(&count)); }

/* True when this allocation is the one to fail. */
static int fail_now(void)
{
    if (fail_at < 0) {
        const char *e = getenv("RC_ALLOC_FAIL");
        fail_at = e ? atol(e) : 0;
        const char *c = getenv("RC_ALLOC_COUNT");
        if (c && *c == '1') atexit(report_count);
    }
    long k = atomic_fetch_add(&count, 1) + 1;
    if (fail_at > 0 && k == fail_at && getenv("RC_ALLOC_TRACE")) { /* where it fails, for debugging */
        void *frames[16];
        backtrace_symbols_fd(frames, backtrace(frames, 16), 2);
    }
    return fail_at > 0 && k == fail_at;
}

void *__wrap_malloc(size_t n) { return fail_now() ? NULL : __real_malloc(n); }
void *__wrap_calloc(size_t k, size_t n) { return fail_now() ? NULL : __real_calloc(k, n); }
void *__wrap_realloc(void *p, size_t n) { return fail_now() ? NULL : __real_realloc(p, n); }
char *__wrap_strdup(const char *s) { return fail_now() ? NULL : __real_strdup(s); }
