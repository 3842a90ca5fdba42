/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cblas.h>
#include <malloc.h>

#include "cli.h"
#include "rc_version.h"

/* OpenBLAS's own (no header declares it): stops its worker threads, which
 * otherwise spin on sched_yield for about 2^28 cycles after the library
 * loads, taking a core's share from our threads. Weak: absent in other BLAS. */
extern int blas_thread_shutdown_(void) __attribute__((weak));

typedef struct {
    const char *name;
    int (*run)(int argc, char **argv);
    const char *synopsis;  /* operands and main options */
    const char *summary;
} command;

static const command commands[] = {
    { "modes", rc_cli_modes, "VEHICLE.yaml [--speed V] [--json]", "modal table at speed V (m/s, default 20)" },
    { "linearize", rc_cli_linearize, "VEHICLE.yaml [--speed V]", "trim and linear matrices as JSON on stdout" },
    { "analyze", rc_cli_analyze, "VEHICLE.yaml | --frf TEST.yaml  --mission M.yaml ... -o DIR",
      "FRFs (model or measured), PSDs, mission means and comfort indices (results.json and CSV files)" },
    { "fit", rc_cli_fit, "VEHICLE.yaml --frf TEST.yaml --vary PATH=LO:HI ... -o DIR",
      "vehicle parameters fitted to a rig test: fitted.yaml (a variant), fit.json, fit-report.pdf" },
    { "report", rc_cli_report, "VEHICLE.yaml [--mission M.yaml ...] [--template T.yaml] -o DIR",
      "design-review report: report.pdf, figures/, results.json" },
    { "animate", rc_cli_animate, "VEHICLE.yaml -o DIR [--mode NAME] [--format gif|webp] ...",
      "mode-shape and forced-response animations" },
    { "compare", rc_cli_compare, "BASE.yaml VARIANT.yaml... [--mission M.yaml ...] [--thresholds T.yaml] -o DIR",
      "variants against a base: comparison.pdf, .json, .csv, summary.md, junit.xml" },
    { "simulate", rc_cli_simulate, "VEHICLE.yaml --mission M.yaml [--duration 60] [--seed N] [--road CLASS] -o DIR",
      "time-domain journey of the non-linear model: simulation.json, time history, Welch PSDs" },
    { "sweep", rc_cli_sweep, "VEHICLE.yaml --set PATH=LO:HI:N [--set ...] [--mission M.yaml ...] -o DIR",
      "full factorial parameter sweep: sweep.csv, sweep.json, I0 figures (--jobs N, --shard K/N)" },
    { "merge", rc_cli_merge, "DIR1 DIR2 ... -o DIR", "join the shards of a sweep into the files one run writes" },
    { "optimize", rc_cli_optimize, "VEHICLE.yaml --vary PATH=LO:HI ... --minimize RESULT[@MISSION] [--constraint EXPR ...] -o DIR",
      "Nelder-Mead search for the best design within bounds and constraints" },
};

static void usage(FILE *f)
{
    fputs("Usage: ridecomfort [--quiet|--verbose] COMMAND [OPTIONS]\n"
          "\n"
          "Ride comfort of motorcycles and scooters by the frequency-domain method of\n"
          "Cossalter, Doria, Garbin and Lot (2006).\n"
          "\n"
          "Commands (ridecomfort COMMAND --help lists each one's options, units and defaults):\n", f);
    for (int i = 0; i < RC_CLI_COUNT(commands); i++)
        fprintf(f, "  %s %s\n      %s\n", commands[i].name, commands[i].synopsis, commands[i].summary);
    fputs("\n"
          "Options:\n"
          "  -h, --help      show this help\n"
          "  -V, --version   show the version\n"
          "  -q, --quiet     no notes or progress on stderr (errors only); also after COMMAND\n"
          "  -v, --verbose   also say what is computed and written; also after COMMAND\n"
          "\n"
          "Exit status: 0 success, 2 invalid input, 3 numerical failure (no trim,\n"
          "unstable vehicle, singular system), 4 a threshold of compare failed, 1 other errors.\n", f);
}

int main(int argc, char **argv)
{
    /* the matrices are small: OpenBLAS threads would only add overhead */
    openblas_set_num_threads(1);
    if (blas_thread_shutdown_) blas_thread_shutdown_();
    /* animation frames are megabytes each: keep freed blocks in the heap
     * instead of returning them to the kernel every frame */
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    int first = 1;
    for (; first < argc; first++) {
        const char *a = argv[first];
        if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) rc_cli_verbosity = -1;
        else if (!strcmp(a, "-v") || !strcmp(a, "--verbose")) rc_cli_verbosity = 1;
        else break;
    }
    if (first >= argc) { usage(stderr); return RC_EXIT_INPUT; }
    const char *cmd = argv[first];
    if (!strcmp(cmd, "-h") || !strcmp(cmd, "--help") || !strcmp(cmd, "help")) { usage(stdout); return 0; }
    if (!strcmp(cmd, "-V") || !strcmp(cmd, "--version")) { printf("ridecomfort %s\n", RC_VERSION); return 0; }
    for (int i = 0; i < RC_CLI_COUNT(commands); i++)
        if (!strcmp(cmd, commands[i].name)) return commands[i].run(argc - first, argv + first);
    fprintf(stderr, "ridecomfort: error: unknown command '%s' (try --help)\n", cmd);
    return RC_EXIT_INPUT;
}
