/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Shared by the tests of rejected inputs (test_config, test_rig): every .yaml
 * in a folder of tests/data is loaded, must fail with RC_ERR_INPUT, and its
 * diagnostics (one per line, the folder's path removed) must equal its
 * .expected file; RC_REGEN_EXPECTED=1 rewrites the .expected files. Include
 * after check.h. */
#ifndef RC_TEST_BAD_INPUTS_H
#define RC_TEST_BAD_INPUTS_H

#include <dirent.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "ridecomfort/ridecomfort.h"

/* The whole file, NUL-terminated (NULL when it cannot be read). */
static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = malloc((size_t)n + 1);
    if (s && fread(s, 1, (size_t)n, f) != (size_t)n) { free(s); s = NULL; }
    if (s) s[n] = 0;
    fclose(f);
    return s;
}

static int cmp_str(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

/* All diagnostics, one per line, with the directory prefix removed. */
static char *messages(const rc_diag_list *d, const char *prefix)
{
    size_t cap = 1, pl = strlen(prefix);
    for (size_t i = 0; i < d->n; i++) cap += strlen(d->items[i].message) + strlen(d->items[i].file) + 32;
    char *out = calloc(1, cap);
    for (size_t i = 0; i < d->n; i++) {
        char *s = rc_diag_format(d, i);
        const char *t = s;
        while (strstr(t, prefix) == t) t += pl;
        strcat(out, t);
        strcat(out, "\n");
        free(s);
    }
    return out;
}

/* The names of the .yaml files in dir, sorted (strdup'ed), at most max; -1
 * when dir cannot be opened. */
static int yaml_names(const char *dir, char **names, int max)
{
    DIR *dd = opendir(dir);
    if (!dd) return -1;
    int n = 0;
    struct dirent *e;
    while ((e = readdir(dd)) && n < max) {
        size_t l = strlen(e->d_name);
        if (l > 5 && !strcmp(e->d_name + l - 5, ".yaml")) names[n++] = strdup(e->d_name);
    }
    closedir(dd);
    qsort(names, (size_t)n, sizeof *names, cmp_str);
    return n;
}

/* Loads the input at path into d's diagnostics; further checks of its own
 * (e.g. nothing left allocated) may CHECK under the file's name. */
typedef rc_status (*bad_input_load)(const char *path, const char *name, rc_diag_list *d, void *user);

/* Every .yaml of tests/data/<sub> (at least min_n of them) rejected by load
 * with exactly the messages of its .expected file. */
static void check_bad_inputs(const char *sub, int min_n, bad_input_load load, void *user)
{
    char dir[1024], prefix[1100];
    snprintf(dir, sizeof dir, "%s/tests/data/%s", RC_SOURCE_DIR, sub);
    snprintf(prefix, sizeof prefix, "%s/", dir);
    char *names[256];
    int n = yaml_names(dir, names, 256);
    CHECK(n >= 0, "no %s", dir);
    if (n < 0) return;
    CHECK(n >= min_n, "only %d bad inputs in %s", n, sub);
    for (int i = 0; i < n; i++) {
        char path[1400], exp_path[1400];
        snprintf(path, sizeof path, "%s%s", prefix, names[i]);
        snprintf(exp_path, sizeof exp_path, "%.*s.expected", (int)(strlen(path) - 5), path);
        rc_diag_list d = { 0 };
        rc_status st = load(path, names[i], &d, user);
        CHECK(st == RC_ERR_INPUT, "%s: status %s", names[i], rc_status_str(st));
        char *got = messages(&d, prefix);
        if (getenv("RC_REGEN_EXPECTED")) {
            FILE *f = fopen(exp_path, "wb");
            if (f) { fputs(got, f); fclose(f); }
        }
        char *want = slurp(exp_path);
        CHECK(want != NULL, "%s: no .expected file", names[i]);
        if (want) CHECK(!strcmp(got, want), "%s:\n--- got\n%s--- expected\n%s", names[i], got, want);
        free(got);
        free(want);
        rc_diag_list_clear(&d);
        free(names[i]);
    }
}

#endif
