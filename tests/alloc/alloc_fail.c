/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Allocation-failure injection (-Dalloc_fail=true): ridecomfort-allocfail is
 * linked from our static libraries with -Wl,--wrap=malloc,calloc,realloc,strdup,
 * so every allocation in OUR objects comes here, while the shared libraries
 * (libyaml, Cairo, Pango, GSL, ...) keep the real allocator. With
 * RC_ALLOC_FAIL=N the Nth allocation (counted from 1, in every thread) returns
 * NULL; every other one succeeds. RC_ALLOC_COUNT=1 prints the number of
 * allocations at exit ("allocations: K"), to size a sweep; with it,
 * RC_ALLOC_IN=f,g,... also prints "allocations in f,g,...: " and the numbers
 * of the allocations made while one of these (exported) functions is on the
 * stack, as ranges (1-5,9), so that a sweep can fail every allocation of a
 * loader. The build has no sibling-call optimisation (tests/meson.build), so
 * the loader's frame stays on the stack. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <execinfo.h>
#include <pthread.h>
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

static const char *in_list;      /* RC_ALLOC_IN, or NULL */
static long *in_at;               /* numbers of the allocations inside in_list, ascending */
static size_t n_in, cap_in;
static pthread_mutex_t in_lock = PTHREAD_MUTEX_INITIALIZER;

/* True when the symbol name is one of the comma-separated in_list. */
static int listed(const char *name)
{
    size_t len = strlen(name);
    for (const char *p = in_list; *p;) {
        const char *e = strchr(p, ',');
        size_t l = e ? (size_t)(e - p) : strlen(p);
        if (l == len && !strncmp(p, name, l)) return 1;
        if (!e) break;
        p = e + 1;
    }
    return 0;
}

/* Records allocation k when a listed function is on the stack. */
static void note_in(long k)
{
    void *frames[64];
    int n = backtrace(frames, 64);
    for (int i = 2; i < n; i++) {
        Dl_info d;
        if (!dladdr(frames[i], &d) || !d.dli_sname || !listed(d.dli_sname)) continue;
        pthread_mutex_lock(&in_lock);
        if (n_in == cap_in) {
            cap_in = cap_in ? 2 * cap_in : 256;
            in_at = __real_realloc(in_at, cap_in * sizeof *in_at);
        }
        if (in_at) in_at[n_in++] = k;
        pthread_mutex_unlock(&in_lock);
        return;
    }
}

static int cmp_long(const void *a, const void *b)
{
    long x = *(const long *)a, y = *(const long *)b;
    return (x > y) - (x < y);
}

static void report_count(void)
{
    fprintf(stderr, "allocations: %ld\n", atomic_load(&count));
    if (!in_list) return;
    qsort(in_at, n_in, sizeof *in_at, cmp_long);
    fprintf(stderr, "allocations in %s: ", in_list);
    for (size_t i = 0; i < n_in;) {
        size_t j = i;
        while (j + 1 < n_in && in_at[j + 1] == in_at[j] + 1) j++;
        fprintf(stderr, i ? ",%ld" : "%ld", in_at[i]);
        if (j > i) fprintf(stderr, "-%ld", in_at[j]);
        i = j + 1;
    }
    fputc('\n', stderr);
}

/* True when this allocation is the one to fail. */
static int fail_now(void)
{
    if (fail_at < 0) {
        const char *e = getenv("RC_ALLOC_FAIL");
        fail_at = e ? atol(e) : 0;
        const char *c = getenv("RC_ALLOC_COUNT");
        if (c && *c == '1') {
            atexit(report_count);
            in_list = getenv("RC_ALLOC_IN");
        }
    }
    long k = atomic_fetch_add(&count, 1) + 1;
    if (in_list) note_in(k);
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
