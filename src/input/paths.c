/* SPDX-License-Identifier: GPL-3.0-or-later */
#define _GNU_SOURCE
#include "paths.h"

#include <dlfcn.h>
#include <limits.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ridecomfort/config.h"

/* Set by meson: the build root, where the data live in the source tree, and
 * the install layout relative to the library's directory. */
#ifndef RC_BUILD_ROOT
#error "RC_BUILD_ROOT must be defined by the build"
#endif

static const char own_dir_anchor = 0; /* an object of this library, for dladdr */

/* Directory of the object this function is linked into (the shared
 * library, or an executable linking the static libraries), resolved. */

static int own_dir(char *out, size_t n)
{
    Dl_info info;
    if (!dladdr(&own_dir_anchor, &info) || !info.dli_fname) return -1;
    char *real = realpath(info.dli_fname, NULL);
    if (!real) return -1;
    char *slash = strrchr(real, '/');
    if (slash) *slash = 0;
    int ok = snprintf(out, n, "%s", real) < (int)n;
    free(real);
    return ok ? 0 : -1;
}

static int in_build_tree(const char *dir)
{
    size_t k = strlen(RC_BUILD_ROOT);
    return !strncmp(dir, RC_BUILD_ROOT, k) && (dir[k] == '/' || dir[k] == 0);
}

char *rc_install_path(const char *env, const char *build_dir, const char *rel, char *out, size_t n)
{
    const char *e = env ? getenv(env) : NULL;
    if (e && *e) return snprintf(out, n, "%s", e) < (int)n ? out : NULL;
    char dir[PATH_MAX];
    if (own_dir(dir, sizeof dir)) return NULL;
    if (in_build_tree(dir)) return snprintf(out, n, "%s", build_dir) < (int)n ? out : NULL;
    char joined[PATH_MAX + 256];
    if (snprintf(joined, sizeof joined, "%s/%s", dir, rel) >= (int)sizeof joined) return NULL;
    char *real = realpath(joined, NULL);  /* NULL when not installed there */
    int ok = snprintf(out, n, "%s", real ? real : joined) < (int)n;
    free(real);
    return ok ? out : NULL;
}

static char data_dir[PATH_MAX];
static pthread_once_t data_once = PTHREAD_ONCE_INIT;

static void find_data_dir(void)
{
    if (!rc_install_path("RIDECOMFORT_DATA_DIR", RC_SOURCE_DATA_DIR, RC_LIB_TO_DATA, data_dir, sizeof data_dir))
        snprintf(data_dir, sizeof data_dir, "%s", RC_INSTALLED_DATA_DIR);
}

const char *rc_data_dir(void)
{
    pthread_once(&data_once, find_data_dir);
    return data_dir;
}
