/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Shared by the libFuzzer harnesses: the loaders read files, so each input is
 * written to a file in a private scratch directory first (on tmpfs when
 * /dev/shm exists). The loaders never print; a harness only checks that a
 * load either succeeds or reports at least one diagnostic, and frees it. */
#ifndef RC_FUZZ_H
#define RC_FUZZ_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ridecomfort/ridecomfort.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static char fuzz_dir_path[256];

static void fuzz_cleanup(void)
{
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf %s", fuzz_dir_path);
    if (system(cmd) != 0) fprintf(stderr, "cannot remove %s\n", fuzz_dir_path);
}

/* The scratch directory, created once per process and removed at exit. */
static const char *fuzz_dir(void)
{
    char *dir = fuzz_dir_path;
    if (!dir[0]) {
        const char *base = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
        snprintf(dir, sizeof fuzz_dir_path, "%s/rc-fuzz-%ld", base, (long)getpid());
        char cmd[300];
        snprintf(cmd, sizeof cmd, "mkdir -p %s", dir);
        if (system(cmd) != 0) abort();
        atexit(fuzz_cleanup);
    }
    return dir;
}

/* Write data to DIR/name; its path in out. */
static void fuzz_write(const char *name, const uint8_t *data, size_t size, char *out, size_t n)
{
    snprintf(out, n, "%s/%s", fuzz_dir(), name);
    FILE *f = fopen(out, "wb");
    if (!f) abort();
    if (size && fwrite(data, 1, size, f) != size) abort();
    if (fclose(f) != 0) abort();
}

/* Every failed load explains itself; a successful one has no errors. */
static void fuzz_check(rc_status st, rc_diag_list *d)
{
    if (st != RC_OK && st != RC_ERR_NOMEM && d->n == 0) abort();
    for (size_t i = 0; i < d->n; i++) {
        char *s = rc_diag_format(d, i);
        if (!s) abort();
        free(s);
    }
    rc_diag_list_clear(d);
}

#endif
