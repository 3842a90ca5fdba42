/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `ridecomfort merge`: the shards of one sweep (each DIR with shard.json and
 * its part of sweep.csv) joined into the files a single run writes. Every
 * shard is checked (same sweep, all of 1..N once, complete rows) before
 * anything is written. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "output.h"
#include "sweep_io.h"

#define MAX_SHARDS 4096

typedef struct {
    const char *dir;
    char *meta;
    int k, n;
    long first, count;
} shard;

static int fail(const char *where, const char *fmt, const char *a, const char *b)
{
    fprintf(stderr, "%s: error: ", where);
    fprintf(stderr, fmt, a, b);
    fputc('\n', stderr);
    return RC_EXIT_INPUT;
}

/* Check a shard's sweep.csv: the header, then `count` complete rows numbered from `first`. */
static int check_csv(const shard *s, char **header)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/sweep.csv", s->dir);
    FILE *f = fopen(path, "rb");
    if (!f) return fail(path, "expected the shard's rows, found no file%s%s", "", "");
    char *line = NULL;
    size_t cap = 0;
    ssize_t len = getline(&line, &cap, f);
    int rc = RC_EXIT_OK;
    if (len <= 0) rc = fail(path, "expected a header line, found an empty file%s%s", "", "");
    else if (!*header) *header = strdup(line);
    else if (strcmp(*header, line)) rc = fail(path, "expected the same columns as the other shards, found others%s%s", "", "");
    long rows = 0;
    while (!rc && (len = getline(&line, &cap, f)) > 0) {
        char *end;
        long i = strtol(line, &end, 10);
        if (line[len - 1] != '\n' || *end != ',' || i != s->first + rows) {
            char a[64], b[64];
            snprintf(a, sizeof a, "%ld", s->first + rows);
            snprintf(b, sizeof b, "%ld", rows + 2);
            rc = fail(path, "expected design %s complete on line %s (an incomplete or edited shard)", a, b);
        }
        rows++;
    }
    if (!rc && rows != s->count) {
        char a[96], b[64];
        snprintf(a, sizeof a, "%ld rows (designs %ld to %ld)", s->count, s->first, s->first + s->count - 1);
        snprintf(b, sizeof b, "%ld", rows);
        rc = fail(path, "expected %s, found %s (an incomplete shard)", a, b);
    }
    free(line);
    fclose(f);
    return rc;
}

/* Read every shard.json and check they are all of 1..N of one sweep. */
static int check_shards(shard *sh, int n_dirs, shard **by_k, rc_sweep_meta *meta)
{
    for (int i = 0; i < n_dirs; i++) {
        char path[4200], why[300];
        snprintf(path, sizeof path, "%s/shard.json", sh[i].dir);
        if (access(path, F_OK) != 0) return fail(sh[i].dir, "expected a shard of a sweep (ridecomfort sweep --shard K/N), found no shard.json%s%s", "", "");
        if (rc_sweep_read_shard(path, &sh[i].meta, &sh[i].k, &sh[i].n, &sh[i].first, &sh[i].count, why, sizeof why))
            return fail(path, "%s%s", why, "");
    }
    rc_sweep_meta m0, mi;
    if (rc_sweep_meta_parse(sh[0].meta, &m0)) return fail(sh[0].dir, "expected a readable sweep description in shard.json%s%s", "", "");
    int N = sh[0].n, rc = RC_EXIT_OK;
    if (N < 1 || N > MAX_SHARDS) rc = fail(sh[0].dir, "expected a sweep of 1 to 4096 shards, found another count%s%s", "", "");
    for (int i = 1; i < n_dirs && !rc; i++) {
        if (rc_sweep_meta_parse(sh[i].meta, &mi)) { rc = fail(sh[i].dir, "expected a readable sweep description in shard.json%s%s", "", ""); break; }
        if (strcmp(mi.id, m0.id)) {
            char a[200];
            snprintf(a, sizeof a, "%s (sweep %s)", sh[0].dir, m0.id);
            rc = fail(sh[i].dir, "expected a shard of the same sweep as %s, found sweep %s (other inputs, parameters or options)", a, mi.id);
        } else if (sh[i].n != N) {
            char a[64], b[64];
            snprintf(a, sizeof a, "%d", N);
            snprintf(b, sizeof b, "%d", sh[i].n);
            rc = fail(sh[i].dir, "expected a shard of %s, found one of %s", a, b);
        }
        rc_sweep_meta_clear(&mi);
    }
    for (int i = 0; i < n_dirs && !rc; i++) {
        long f, c;
        rc_study_shard_range(m0.designs, sh[i].k, N, &f, &c);
        if (sh[i].k < 1 || sh[i].k > N || f != sh[i].first || c != sh[i].count) rc = fail(sh[i].dir, "expected a shard description that matches its sweep, found another%s%s", "", "");
        else if (by_k[sh[i].k - 1]) {
            char a[16];
            snprintf(a, sizeof a, "%d", sh[i].k);
            rc = fail(sh[i].dir, "expected each shard once, found shard %s again (first in %s)", a, by_k[sh[i].k - 1]->dir);
        }
        else by_k[sh[i].k - 1] = &sh[i];
    }
    for (int k = 0; k < N && !rc; k++)
        if (!by_k[k]) {
            char a[64], b[64];
            snprintf(a, sizeof a, "%d", k + 1);
            snprintf(b, sizeof b, "%d", N);
            rc = fail("ridecomfort merge", "expected all shards of the sweep, missing shard %s of %s", a, b);
        }
    if (rc) rc_sweep_meta_clear(&m0);
    else *meta = m0;
    return rc;
}

/* Copy a shard's rows (everything after the header) to out. */
static int copy_rows(const shard *s, FILE *out)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/sweep.csv", s->dir);
    FILE *f = fopen(path, "rb");
    if (!f) return -1;
    int c;
    while ((c = fgetc(f)) != EOF && c != '\n') {}
    char buf[65536];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, f)) > 0) fwrite(buf, 1, n, out);
    int bad = ferror(f) || ferror(out);
    fclose(f);
    return bad ? -1 : 0;
}

static int write_merged(const char *out, shard **by_k, int N, const char *header, const rc_sweep_meta *m)
{
    rc_outdir *od = NULL;
    if (rc_cli_outdir_begin(out, &od)) return RC_EXIT_FAIL;
    const char *dir = rc_outdir_path(od); /* staging: DIR changes only when all is written */
    rc_outfile csv;
    if (rc_out_open(&csv, dir, "sweep.csv") != 0) {
        fprintf(stderr, "ridecomfort merge: error: cannot write in %s: %s\n", out, rc_out_last_error());
        return rc_cli_outdir_end(od, RC_EXIT_FAIL);
    }
    fputs(header, csv.f);
    int bad = 0;
    for (int k = 0; k < N && !bad; k++) bad = copy_rows(by_k[k], csv.f);
    char why[600] = "cannot copy the rows";
    if (!bad) bad = fflush(csv.f) != 0 || rc_sweep_finish(dir, csv.tmp, by_k[0]->meta, m, NULL, 1, why, sizeof why) != 0;
    if (!bad) bad = rc_out_commit(&csv) != 0;
    else rc_out_abort(&csv);
    if (bad) fprintf(stderr, "ridecomfort merge: error: %s: %s\n", out, why);
    return rc_cli_outdir_end(od, bad ? RC_EXIT_FAIL : RC_EXIT_OK);
}

int rc_cli_merge(int argc, char **argv)
{
    static const char *dirs[MAX_SHARDS];
    const char *out = NULL;
    const rc_cli_option opts[] = {
        { .name = "output", .short_name = 'o', .type = RC_OPT_STRING, .to.str = &out, .metavar = "DIR",
          .help = "output directory (created): sweep.csv, sweep.json, figures/ as one run writes them" },
    };
    const rc_cli_command c = {
        "merge", "DIR1 DIR2 ... -o DIR",
        "Join the shards of one sweep (the DIRs of `ridecomfort sweep --shard K/N`, in any order)\n"
        "into the files a single run of the sweep writes, byte for byte. Refuses shards of\n"
        "different sweeps (inputs, parameters or options differ), missing or repeated shards and\n"
        "incomplete ones; nothing is written then.",
        opts, RC_CLI_COUNT(opts), 1, MAX_SHARDS, NULL,
    };
    int rc = rc_cli_parse(&c, argc, argv, dirs);
    if (rc) return rc == RC_CLI_HELP ? RC_EXIT_OK : rc;
    if (!out) { fprintf(stderr, "ridecomfort merge: error: expected -o DIR (see --help)\n"); return RC_EXIT_INPUT; }
    int n_dirs = 0;
    while (n_dirs < MAX_SHARDS && dirs[n_dirs]) n_dirs++;
    shard *sh = calloc((size_t)n_dirs, sizeof *sh);
    shard **by_k = calloc(MAX_SHARDS + 1, sizeof *by_k);
    if (!sh || !by_k) { free(sh); free(by_k); return RC_EXIT_FAIL; }
    for (int i = 0; i < n_dirs; i++) sh[i].dir = dirs[i];
    rc_sweep_meta meta = { 0 };
    char *header = NULL;
    rc = sh[0].dir ? check_shards(sh, n_dirs, by_k, &meta) : RC_EXIT_INPUT;
    for (int k = 0; !rc && k < sh[0].n; k++) rc = check_csv(by_k[k], &header);
    if (!rc) rc = write_merged(out, by_k, sh[0].n, header, &meta);
    rc_sweep_meta_clear(&meta);
    for (int i = 0; i < n_dirs; i++) free(sh[i].meta);
    free(header);
    free(sh);
    free(by_k);
    return rc;
}
