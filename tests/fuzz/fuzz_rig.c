/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer harness: a rig test description (YAML) through rc_config_load_rig.
 * The measurement files it may name are there: once per process, every UFF
 * and CSV file of tests/data/rig and tests/data/bad-rig (RC_FUZZ_RIG_DATA, the
 * directories the seed descriptions come from) is linked into the scratch
 * directory under its own name, and a small valid data.csv is written, so a
 * mutated description goes on to read real data and assemble the test. */
#include <dirent.h>

#include "fuzz.h"
#include "ridecomfort/rig.h"

#ifndef RC_FUZZ_RIG_DATA
#define RC_FUZZ_RIG_DATA ""
#endif

/* Link every *.uff and *.csv of dir into the scratch directory. */
static void link_data(const char *dir)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    while (d && (e = readdir(d))) {
        size_t l = strlen(e->d_name);
        if (l < 5 || (strcmp(e->d_name + l - 4, ".uff") && strcmp(e->d_name + l - 4, ".csv"))) continue;
        char from[4096], to[4096];
        snprintf(from, sizeof from, "%s/%s", dir, e->d_name);
        snprintf(to, sizeof to, "%s/%s", fuzz_dir(), e->d_name);
        if (symlink(from, to) != 0) abort();
    }
    if (d) closedir(d);
}

static void prepare(void)
{
    char path[300];
    static const char csv[] = "frequency_hz,saddle_z_front_re,saddle_z_front_im\n1,0.1,0\n2,0.4,0.1\n3,0.9,0.2\n";
    fuzz_write("data.csv", (const uint8_t *)csv, sizeof csv - 1, path, sizeof path);
    char dirs[] = RC_FUZZ_RIG_DATA; /* directories separated by ':' */
    for (char *p = strtok(dirs, ":"); p; p = strtok(NULL, ":")) link_data(p);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static int ready;
    char path[300];
    if (!ready) {
        prepare();
        ready = 1;
    }
    rc_rig_test t;
    memset(&t, 0, sizeof t);
    fuzz_write("input.yaml", data, size, path, sizeof path);
    rc_diag_list d = { 0 };
    fuzz_check(rc_config_load_rig(path, &t, &d), &d);
    rc_rig_test_free(&t);
    return 0;
}
