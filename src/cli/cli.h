/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Command-line helpers shared by the subcommands. Only the CLI prints. */
#ifndef RC_CLI_H
#define RC_CLI_H

#include "ridecomfort/ridecomfort.h"

enum { RC_EXIT_OK = 0, RC_EXIT_FAIL = 1, RC_EXIT_INPUT = 2, RC_EXIT_NUMERIC = 3 };

/// Print every diagnostic with its source line and a caret to stderr.
void rc_cli_print_diags(const rc_diag_list *d);
/// Load a vehicle; on error print diagnostics and return the exit status.
int rc_cli_load_vehicle(const char *path, rc_vehicle *v);
/// Parse a positive finite number option value; prints an error on failure.
int rc_cli_parse_positive(const char *opt, const char *text, double *out);
/// Build the model, trim and linearise; prints named errors and returns the exit status.
int rc_cli_linear_model(const rc_vehicle *v, double speed, rc_model **m, rc_trim *t, rc_linear *lin);

int rc_cli_modes(int argc, char **argv);
int rc_cli_linearize(int argc, char **argv);
int rc_cli_analyze(int argc, char **argv);
int rc_cli_report(int argc, char **argv);
int rc_cli_animate(int argc, char **argv);

#endif
