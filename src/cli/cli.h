/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Command-line helpers shared by the subcommands. Only the CLI prints, and
 * only main() exits.
 *
 * Adding a subcommand (sweep, compare, ...):
 *   1. Write src/cli/<name>.c with `int rc_cli_<name>(int argc, char **argv)`,
 *      declare it below and add it to the table in main.c and to meson.build.
 *   2. Describe its options in one static table, each entry naming the long
 *      option, an optional short letter, the type, where the value goes, and the
 *      text of --help (metavariable, unit, default, help); designated
 *      initializers leave the fields an option does not use at 0/NULL:
 *
 *        double speed = 20;
 *        const char *dir = NULL;
 *        const rc_cli_option opts[] = {
 *            { .name = "speed", .type = RC_OPT_NUMBER, .to.num = &speed, .metavar = "V",
 *              .unit = "m/s", .def = "20", .help = "linearisation speed" },
 *            { .name = "output", .short_name = 'o', .type = RC_OPT_STRING, .to.str = &dir,
 *              .metavar = "DIR", .help = "output directory" },
 *        };
 *        const rc_cli_command cmd = { .name = "name", .usage = "VEHICLE.yaml -o DIR [OPTIONS]",
 *            .summary = "what it does", .opts = opts, .n_opts = RC_CLI_COUNT(opts),
 *            .min_operands = 1, .max_operands = 1 };
 *        const char *pos[1];
 *        int rc = rc_cli_parse(&cmd, argc, argv, pos);
 *        if (rc) return rc == RC_CLI_HELP ? RC_EXIT_OK : rc;
 *
 *      rc_cli_parse (getopt_long) fills the destinations, checks every value
 *      (a bad value, an unknown option or a wrong number of operands prints
 *      "ridecomfort NAME: error: ..." and returns RC_EXIT_INPUT), answers
 *      -h/--help from the table (RC_CLI_HELP) and takes the global --quiet and
 *      --verbose. A default is whatever the destination holds before parsing;
 *      the `def` text only documents it. Checks that need several options
 *      (e.g. "-o is required") are the subcommand's, after parsing.
 *   3. Never call exit(): return an RC_EXIT_* status. Print notes with
 *      rc_cli_note (silenced by --quiet) and detail with rc_cli_info (only with
 *      --verbose); errors always go to stderr. */
#ifndef RC_CLI_H
#define RC_CLI_H

#include <stdbool.h>
#include "ridecomfort/analysis.h"
#include "ridecomfort/ridecomfort.h"
#include "ridecomfort/analysis.h"

/* RC_EXIT_THRESHOLD: `compare` ran and wrote everything, and a threshold failed. */
enum { RC_EXIT_OK = 0, RC_EXIT_FAIL = 1, RC_EXIT_INPUT = 2, RC_EXIT_NUMERIC = 3, RC_EXIT_THRESHOLD = 4 };

/// rc_cli_parse's answer when it printed --help: the command returns RC_EXIT_OK.
#define RC_CLI_HELP (-1)
#define RC_CLI_COUNT(a) ((int)(sizeof(a) / sizeof((a)[0])))

typedef enum {
    RC_OPT_FLAG,     /* no value: *flag = true */
    RC_OPT_STRING,   /* *str = the value (the last one given wins) */
    RC_OPT_STRINGS,  /* repeatable: strs[(*n)++] = the value, at most `cap` */
    RC_OPT_NUMBER,   /* finite number > min (default: > 0), <= max if max > min */
    RC_OPT_INT,      /* whole number in [min, max] */
    RC_OPT_NUMBERS,  /* comma-separated positive numbers into num[], at most `cap`, count in *n */
    RC_OPT_CHOICE,   /* one of `choices` ("gif|webp"): *choice = its index */
    RC_OPT_CUSTOM,   /* parse(cmd, option, value) checks and stores it */
} rc_cli_type;

typedef struct rc_cli_option rc_cli_option;
/// Custom value parser: store the value through o->to.custom, or print
/// "ridecomfort CMD: error: --NAME: expected ..." and return RC_EXIT_INPUT.
typedef int (*rc_cli_parse_fn)(const char *cmd, const rc_cli_option *o, const char *value);

struct rc_cli_option {
    const char *name;      /* long name without "--" */
    int short_name;        /* 'o', or 0 for none */
    rc_cli_type type;
    union {                /* destination, by type */
        bool *flag;
        const char **str;  /* STRING: one pointer; STRINGS: array of cap */
        double *num;       /* NUMBER: one; NUMBERS: array of cap */
        int *i;            /* INT, CHOICE */
        void *custom;
    } to;
    const char *metavar;   /* "V", "DIR"; NULL for flags */
    const char *unit;      /* "m/s" (shown as [m/s]); NULL if none */
    const char *def;       /* default shown in --help; NULL if none */
    const char *help;
    double min, max;       /* NUMBER, INT: range (NUMBER: 0, 0 means positive, unbounded) */
    int cap;               /* STRINGS, NUMBERS: capacity */
    int *n;                /* STRINGS, NUMBERS: number stored */
    const char *choices;   /* CHOICE: alternatives separated by '|' */
    rc_cli_parse_fn parse; /* CUSTOM */
};

typedef struct {
    const char *name;            /* "modes" */
    const char *usage;           /* operands and options after the name */
    const char *summary;         /* one paragraph for --help */
    const rc_cli_option *opts;
    int n_opts;
    int min_operands, max_operands;
    const char *epilog;          /* more text after the options, or NULL */
} rc_cli_command;

/// Parse argv (argv[0] is the subcommand's name) against the table: operands
/// go to operands[0 .. max_operands-1] (unset ones NULL). Returns RC_EXIT_OK,
/// RC_EXIT_INPUT (error printed) or RC_CLI_HELP (help printed on stdout).
int rc_cli_parse(const rc_cli_command *c, int argc, char **argv, const char **operands);
/// Print the generated help of a command (usage, options with units and defaults).
void rc_cli_help(const rc_cli_command *c, FILE *f);

/// Verbosity: -1 with --quiet, 0 by default, 1 with --verbose.
extern int rc_cli_verbosity;
/// A note on stderr ("ridecomfort: note: ..."), unless --quiet.
void rc_cli_note(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/// Detail on stderr, only with --verbose.
void rc_cli_info(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/// The library's notes (rc_note_fn) through rc_cli_note.
void rc_cli_library_note(void *user, const char *message);
/// True when progress should be shown: stderr is a terminal and not --quiet.
bool rc_cli_show_progress(void);
/// A progress callback for the library (rc_progress_fn): one line on stderr, redrawn.
void rc_cli_progress(void *user, const char *what, int done, int total);

/// Print every diagnostic with its source line and a caret to stderr.
void rc_cli_print_diags(const rc_diag_list *d);
/// After loading `path`: RC_EXIT_OK, or print the diagnostics (invalid input,
/// exit 2) or "out of memory" (exit 1) and return the exit status.
int rc_cli_load_failed(const char *path, rc_status st, const rc_diag_list *d);
/// Load a vehicle; on error print diagnostics and return the exit status.
int rc_cli_load_vehicle(const char *path, rc_vehicle *v);
/// Parse a positive finite number option value; prints an error on failure.
int rc_cli_parse_positive(const char *opt, const char *text, double *out);
/// A document's date YYYY-MM-DD: opt (--date), else fixed (a template's, may be NULL),
/// else SOURCE_DATE_EPOCH, else file's modification time; prints errors as "ridecomfort CMD".
int rc_cli_date(const char *cmd, const char *opt, const char *fixed, const char *file, char out[16]);
/// Build the model of v (read from path), trim and linearise; prints named errors
/// (a trim failure with rc_cli_trim_hint) and returns the exit status.
int rc_cli_linear_model(const char *path, const rc_vehicle *v, double speed, rc_model **m, rc_trim *t, rc_linear *lin);
/// After a trim failure of the vehicle v read from path (NULL: nothing) at speed
/// (m/s): a note naming the key behind what the trim found (src/cli/trim_hint.c)
/// at its file:line:col, and the likely cause. False when no check applies
/// (v trims at speed and no static check fails: nothing printed).
bool rc_cli_trim_hint(const char *path, const rc_vehicle *v, double speed);
/// As rc_cli_trim_hint for a design: v is path's vehicle with the overrides
/// ov[0..n); a key an override sets is named "override PATH=VALUE" instead of
/// by its file line.
bool rc_cli_trim_hint_design(const char *path, const rc_vehicle *v, double speed, const rc_override *ov, int n);
/// After an analysis of v (read from path) failed to trim: the hint at the
/// first of opt's linearisation speed and correlated speeds at which a check applies.
bool rc_cli_trim_hint_analysis(const char *path, const rc_vehicle *v, const rc_analysis_options *opt);
/// Print line `line` of file with a caret under column col (1-based).
void rc_cli_print_source_line(const char *file, int line, int col);

/// Before an analysis: plausible speeds and frequency range (mission.h), and the
/// work estimate (rc_analysis_work) within RC_WORK_LIMIT and RC_MEMORY_LIMIT
/// unless allow_large (--allow-large). Prints the error; returns the exit status.
int rc_cli_check_analysis(const char *cmd, const rc_mission *ms, int n_missions, const rc_analysis_options *opt,
                          double designs, double wheelbase_m, bool allow_large);
/// The same for a command that runs `analyses` full analyses (compare: every
/// design; optimize: the designs its search may evaluate) besides `designs`
/// design-engine evaluations, holding `held` analyses' results at once: the
/// terms are analyses times one analysis', the bytes held times.
int rc_cli_check_work(const char *cmd, const rc_mission *ms, int n_missions, const rc_analysis_options *opt,
                      double analyses, double held, double designs, double wheelbase_m, bool allow_large);

typedef struct rc_outdir rc_outdir;
/// Set the output directory whose staging tree a SIGINT, SIGTERM or SIGHUP
/// removes (NULL: none); installs the handler on first use.
void rc_cli_guard_outdir(rc_outdir *o);
/// rc_outdir_begin (src/output/output.h) for DIR, guarded against signals;
/// prints the error (another run holds the lock, ...) and returns the exit status.
int rc_cli_outdir_begin(const char *dir, rc_outdir **od);
/// Commit (exit_code RC_EXIT_OK) or abort the output directory; returns the
/// final exit status (commit errors printed with their reason).
int rc_cli_outdir_end(rc_outdir *od, int exit_code);
/// "ridecomfort: error: WHAT: <the system's reason for the last write failure>".
void rc_cli_write_error(const char *what);
/// A failed writing step: "ridecomfort: error: out of memory" alone for
/// RC_ERR_NOMEM (the step's why names files of the staging directory, which the
/// user never sees), else "ridecomfort: error: STATUS: WHY[: the system's reason,
/// unless WHY has it]".
void rc_cli_status_error(rc_status st, const char *why);

int rc_cli_modes(int argc, char **argv);
int rc_cli_linearize(int argc, char **argv);
int rc_cli_analyze(int argc, char **argv);
int rc_cli_fit(int argc, char **argv);
int rc_cli_report(int argc, char **argv);
int rc_cli_animate(int argc, char **argv);
int rc_cli_compare(int argc, char **argv);
int rc_cli_simulate(int argc, char **argv);
int rc_cli_sweep(int argc, char **argv);
int rc_cli_merge(int argc, char **argv);
/// A warning on stderr (unless --quiet) for each mission whose linear result
/// fails its validity checks (rc_validity), with the reasons.
void rc_cli_validity_notes(const rc_results *r);
int rc_cli_optimize(int argc, char **argv);

#define RC_CLI_MAX_VARIANTS 32
#define RC_CLI_MAX_MISSIONS 16
/// One run of compare: files[0] is the base; no missions: the default template's.
typedef struct {
    const char *files[RC_CLI_MAX_VARIANTS + 1];
    int n_files;
    const char *missions[RC_CLI_MAX_MISSIONS];
    int n_missions;
    const char *thresholds, *dir, *date;  /* thresholds, date: NULL for none, the default */
    const char *frf[RC_CLI_MAX_VARIANTS]; /* rig tests compared as further variants (--frf) */
    int n_frf;
    int n_vehicles;                       /* files[0 .. n_vehicles-1] are vehicle files, the rest rig tests */
    const char *names[RC_CLI_MAX_VARIANTS + 1]; /* files as the outputs name them (NULL: as given) */
    bool inside;                          /* dir is inside the caller's own output directory: write it directly */
    bool allow_large;                     /* --allow-large: no work limit (the caller checked its own) */
    double speed, dpi;                    /* modal table speed m/s (20), PNG resolution (150) */
} rc_cli_compare_job;
/// Run compare (prints errors); the exit status, RC_EXIT_THRESHOLD when a threshold fails.
int rc_cli_compare_run(rc_cli_compare_job *job);

/// DATA/templates/design-review.yaml, DATA the installed data directory
/// (rc_data_dir(): relative to the installed library, or $RIDECOMFORT_DATA_DIR).
const char *rc_cli_default_template(void);
/// Load the missions at paths[0..*n) into ms, or the default template's (up to
/// max, *n updated) when none is given; prints diagnostics, returns the exit status.
int rc_cli_load_missions(const char **paths, int *n, int max, rc_mission *ms);
/// The exit status of a failed computation: out of memory 1, invalid input 2,
/// any other failure (numerical: no trim, unstable, no convergence) 3.
int rc_cli_exit_status(rc_status st);
/// The parser of a command's one --frf TEST.yaml (RC_OPT_CUSTOM, to.custom a
/// const char **): a second --frf is an input error saying why tests at
/// several pad speeds are not combined (compare takes several).
int rc_cli_one_rig_test(const char *cmd, const rc_cli_option *o, const char *value);

/// The vehicle file `vehicle`, or with frf (not NULL) the rig test in *test;
/// then *v is empty but for its name (the test's, then name_suffix). Prints
/// diagnostics, returns the exit status.
int rc_cli_load_source(const char *vehicle, const char *frf, const char *name_suffix, rc_vehicle *v,
                       rc_rig_test *test);
/// rc_analyze_source of src and, on success, the validity notes; on failure
/// the error line (with the trim hint when the model has no trim: vehicle v
/// read from vehicle_file) and the exit status.
int rc_cli_analysis(const rc_frf_source *src, const char *vehicle_file, const rc_vehicle *v, const rc_mission *ms,
                    int n_missions, const rc_analysis_options *opt, rc_results **r);
/// DIR/results.json of the results, written atomically; non-zero (nothing
/// written) when it cannot be.
int rc_cli_write_results_json(const char *dir, const rc_vehicle *v, const rc_results *r);

#endif
