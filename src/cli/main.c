/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cblas.h>
#include <malloc.h>

#include "cli.h"
#include "rc_version.h"

static void usage(FILE *f)
{
    fputs("Usage: ridecomfort COMMAND [OPTIONS]\n"
          "\n"
          "Ride comfort of motorcycles and scooters by the frequency-domain method of\n"
          "Cossalter, Doria, Garbin and Lot (2006).\n"
          "\n"
          "Commands:\n"
          "  modes VEHICLE.yaml [--speed V] [--json]   modal table at speed V (m/s, default 20)\n"
          "  linearize VEHICLE.yaml [--speed V]        trim and linear matrices as JSON on stdout\n"
          "  analyze VEHICLE.yaml --mission M.yaml ... -o DIR\n"
          "                                            FRFs, PSDs, mission means and comfort indices\n"
          "                                            (results.json and CSV files; see analyze --help)\n"
          "  report VEHICLE.yaml [--mission M.yaml ...] [--template T.yaml] -o DIR\n"
          "                                            design-review report: report.pdf, figures/,\n"
          "                                            results.json (see report --help)\n"
          "  animate VEHICLE.yaml -o DIR [--mode NAME] [--frames N] [--size WxH] [--format gif|webp]\n"
          "                                            mode-shape and forced-response animations\n"
          "\n"
          "Options:\n"
          "  -h, --help      show this help\n"
          "  -V, --version   show the version\n"
          "\n"
          "Exit status: 0 success, 2 invalid input, 3 numerical failure (no trim,\n"
          "unstable vehicle, singular system), 1 other errors.\n", f);
}

int main(int argc, char **argv)
{
    /* the matrices are small: OpenBLAS threads would only add overhead */
    openblas_set_num_threads(1);
    /* animation frames are megabytes each: keep freed blocks in the heap
     * instead of returning them to the kernel every frame */
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    if (argc < 2) { usage(stderr); return RC_EXIT_INPUT; }
    const char *cmd = argv[1];
    if (!strcmp(cmd, "-h") || !strcmp(cmd, "--help") || !strcmp(cmd, "help")) { usage(stdout); return 0; }
    if (!strcmp(cmd, "-V") || !strcmp(cmd, "--version")) { printf("ridecomfort %s\n", RC_VERSION); return 0; }
    if (!strcmp(cmd, "modes")) return rc_cli_modes(argc - 1, argv + 1);
    if (!strcmp(cmd, "linearize")) return rc_cli_linearize(argc - 1, argv + 1);
    if (!strcmp(cmd, "analyze")) return rc_cli_analyze(argc - 1, argv + 1);
    if (!strcmp(cmd, "report")) return rc_cli_report(argc - 1, argv + 1);
    if (!strcmp(cmd, "animate")) return rc_cli_animate(argc - 1, argv + 1);
    fprintf(stderr, "ridecomfort: error: unknown command '%s' (try --help)\n", cmd);
    return RC_EXIT_INPUT;
}
