/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Mutated copies of the reference vehicle file (lines deleted, duplicated,
 * truncated, numbers replaced by bad values): every one is either accepted
 * or rejected with diagnostics that carry a file:line:col mark, and an
 * accepted one goes through trim and modes without crashing. */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "ridecomfort/ridecomfort.h"

static char *lines[512];
static int n_lines;

static void write_file(const char *path, int skip, int dup, int stop, int bad_line, const char *bad)
{
    FILE *f = fopen(path, "wb");
    for (int i = 0; i < n_lines && i < stop; i++) {
        if (i == skip) continue;
        if (i == bad_line) {
            /* replace the first number after ':' or '[' or ',' by `bad` */
            const char *l = lines[i];
            const char *p = l;
            while (*p && !((*p >= '0' && *p <= '9') && p > l && strchr(":[, ", p[-1]))) p++;
            if (*p) {
                const char *e = p;
                while (*e && strchr("0123456789.e+-", *e)) e++;
                fprintf(f, "%.*s%s%s", (int)(p - l), l, bad, e);
            } else {
                fputs(l, f);
            }
        } else {
            fputs(lines[i], f);
        }
        if (i == dup) fputs(lines[i], f);
    }
    fclose(f);
}

static int cases, accepted, rejected;

static void check_one(const char *path, const char *what)
{
    rc_vehicle v;
    rc_diag_list d = { 0 };
    rc_status st = rc_config_load_vehicle(path, &v, &d);
    cases++;
    if (st == RC_OK) {
        accepted++;
        rc_model *m;
        rc_trim t;
        rc_linear lin;
        rc_modes md;
        if (rc_model_create(&v, &m) == RC_OK) {
            if (rc_trim_solve(m, 20, &t) == RC_OK) {
                rc_linearize(m, &t, RC_LINEARIZE_STEP, &lin);
                rc_modes_compute(m, &t, &lin, &md);
            }
            rc_model_destroy(m);
        }
    } else {
        rejected++;
        CHECK(st == RC_ERR_INPUT, "%s: status %s", what, rc_status_str(st));
        CHECK(d.n > 0, "%s: no diagnostic", what);
        for (size_t i = 0; i < d.n; i++) {
            CHECK(d.items[i].line > 0 && d.items[i].column > 0, "%s: unmarked diagnostic '%s'", what,
                  d.items[i].message);
            CHECK(strstr(d.items[i].message, "expected") != NULL, "%s: '%s'", what, d.items[i].message);
        }
    }
    rc_diag_list_clear(&d);
}

int main(void)
{
    char src[1024];
    snprintf(src, sizeof src, "%s/vehicles/scooter150.yaml", RC_SOURCE_DIR);
    FILE *f = fopen(src, "rb");
    CHECK(f != NULL, "cannot open %s", src);
    if (!f) return 1;
    char buf[1024];
    while (n_lines < 512 && fgets(buf, sizeof buf, f)) lines[n_lines++] = strdup(buf);
    fclose(f);
    char path[] = "/tmp/rc-mutation-XXXXXX";
    int fd = mkstemp(path);
    CHECK(fd >= 0, "mkstemp");
    close(fd);
    static const char *const bad[] = { "abc", ".nan", "-.inf", "-1", "1e999", "\"3\"", "[1, 2]", "{a: 1}", "" };
    char what[128];
    for (int i = 0; i < n_lines; i++) {
        snprintf(what, sizeof what, "line %d deleted", i + 1);
        write_file(path, i, -1, n_lines, -1, NULL);
        check_one(path, what);
        snprintf(what, sizeof what, "line %d duplicated", i + 1);
        write_file(path, -1, i, n_lines, -1, NULL);
        check_one(path, what);
        snprintf(what, sizeof what, "truncated after line %d", i + 1);
        write_file(path, -1, -1, i + 1, -1, NULL);
        check_one(path, what);
        for (size_t b = 0; b < sizeof bad / sizeof *bad; b++) {
            snprintf(what, sizeof what, "line %d number -> '%s'", i + 1, bad[b]);
            write_file(path, -1, -1, n_lines, i, bad[b]);
            check_one(path, what);
        }
    }
    unlink(path);
    printf("%d mutated files: %d accepted, %d rejected\n", cases, accepted, rejected);
    CHECK(rejected > cases / 2, "too few rejections (%d of %d)", rejected, cases);
    return CHECK_DONE();
}
