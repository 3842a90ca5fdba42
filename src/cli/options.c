/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The one option parser of every subcommand (getopt_long over a table of
 * rc_cli_option), the --help generated from that table, and verbosity. */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"

int rc_cli_verbosity = 0;

enum { OPT_HELP = 256, OPT_QUIET, OPT_VERBOSE, OPT_TABLE };

/* The options every subcommand takes, after its own in --help. */
static const struct {
    const char *name;
    int short_name, code;
    const char *help;
} global_opts[] = {
    { "quiet", 'q', OPT_QUIET, "no notes or progress on stderr (errors only)" },
    { "verbose", 'v', OPT_VERBOSE, "also say what is computed and written" },
    { "help", 'h', OPT_HELP, "show this help" },
};
#define N_GLOBAL RC_CLI_COUNT(global_opts)

static int bad_value(const char *cmd, const rc_cli_option *o, const char *what, const char *value)
{
    fprintf(stderr, "ridecomfort %s: error: --%s: expected %s, found '%s'\n", cmd, o->name, what,
            value ? value : "nothing");
    return RC_EXIT_INPUT;
}

static int parse_number(const char *cmd, const rc_cli_option *o, const char *text, double *out)
{
    char *end;
    errno = 0;
    double x = strtod(text, &end);
    double lo = o->min, hi = o->max;
    int ok = end != text && !*end && !errno && isfinite(x) && x > lo && (hi <= lo || x <= hi);
    if (!ok) {
        char what[96];
        if (hi > lo) snprintf(what, sizeof what, "a number above %g, at most %g", lo, hi);
        else if (lo == 0) snprintf(what, sizeof what, "a positive number");
        else snprintf(what, sizeof what, "a number above %g", lo);
        return bad_value(cmd, o, what, text);
    }
    *out = x;
    return RC_EXIT_OK;
}

static int parse_int(const char *cmd, const rc_cli_option *o, const char *text)
{
    char *end;
    errno = 0;
    long x = strtol(text, &end, 10);
    if (end == text || *end || errno || x < o->min || x > o->max) {
        char what[96];
        snprintf(what, sizeof what, "a whole number from %g to %g", o->min, o->max);
        return bad_value(cmd, o, what, text);
    }
    *o->to.i = (int)x;
    return RC_EXIT_OK;
}

static int parse_numbers(const char *cmd, const rc_cli_option *o, const char *text)
{
    char buf[512];
    int n = 0;
    if (strlen(text) >= sizeof buf) return bad_value(cmd, o, "a shorter list", text);
    snprintf(buf, sizeof buf, "%s", text);
    for (char *save = NULL, *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
        if (n >= o->cap) {
            char what[64];
            snprintf(what, sizeof what, "at most %d comma-separated values", o->cap);
            return bad_value(cmd, o, what, text);
        }
        rc_cli_option one = *o;
        one.min = 0, one.max = 0;
        if (parse_number(cmd, &one, tok, &o->to.num[n])) return RC_EXIT_INPUT;
        n++;
    }
    if (n == 0) return bad_value(cmd, o, "a comma-separated list of positive numbers", text);
    *o->n = n;
    return RC_EXIT_OK;
}

static int parse_choice(const char *cmd, const rc_cli_option *o, const char *text)
{
    const char *p = o->choices;
    size_t len = strlen(text);
    for (int k = 0; p && *p; k++) {
        size_t w = strcspn(p, "|");
        if (w == len && !strncmp(p, text, w)) { *o->to.i = k; return RC_EXIT_OK; }
        p += w + (p[w] == '|');
    }
    char what[160];
    snprintf(what, sizeof what, "one of %s", o->choices);
    return bad_value(cmd, o, what, text);
}

static int store(const char *cmd, const rc_cli_option *o, const char *value)
{
    switch (o->type) {
    case RC_OPT_FLAG: *o->to.flag = true; return RC_EXIT_OK;
    case RC_OPT_STRING: *o->to.str = value; return RC_EXIT_OK;
    case RC_OPT_STRINGS:
        if (*o->n >= o->cap) {
            fprintf(stderr, "ridecomfort %s: error: --%s: at most %d, found more\n", cmd, o->name, o->cap);
            return RC_EXIT_INPUT;
        }
        o->to.str[(*o->n)++] = value;
        return RC_EXIT_OK;
    case RC_OPT_NUMBER: return parse_number(cmd, o, value, o->to.num);
    case RC_OPT_INT: return parse_int(cmd, o, value);
    case RC_OPT_NUMBERS: return parse_numbers(cmd, o, value);
    case RC_OPT_CHOICE: return parse_choice(cmd, o, value);
    case RC_OPT_CUSTOM: return o->parse(cmd, o, value);
    }
    return RC_EXIT_INPUT;
}

/* getopt_long's tables from ours: the long options (ours, then the global
 * ones) and the short-option string. */
static int build_getopt(const rc_cli_command *c, struct option *lo, char *shorts)
{
    int n = 0, s = 0;
    shorts[s++] = ':';  /* a missing value is ':' rather than '?' */
    for (int i = 0; i < c->n_opts; i++) {
        const rc_cli_option *o = &c->opts[i];
        int arg = o->type == RC_OPT_FLAG ? no_argument : required_argument;
        lo[n++] = (struct option){ o->name, arg, NULL, OPT_TABLE + i };
        if (o->short_name) {
            shorts[s++] = (char)o->short_name;
            if (arg == required_argument) shorts[s++] = ':';
        }
    }
    for (int i = 0; i < N_GLOBAL; i++) {
        lo[n++] = (struct option){ global_opts[i].name, no_argument, NULL, global_opts[i].code };
        shorts[s++] = (char)global_opts[i].short_name;
    }
    lo[n] = (struct option){ 0, 0, 0, 0 };
    shorts[s] = 0;
    return n;
}

/* getopt_long returns a short option's letter: map it to the table's code. */
static int code_of_short(const rc_cli_command *c, int ch)
{
    for (int i = 0; i < c->n_opts; i++)
        if (c->opts[i].short_name == ch) return OPT_TABLE + i;
    for (int i = 0; i < N_GLOBAL; i++)
        if (global_opts[i].short_name == ch) return global_opts[i].code;
    return ch;
}

static int unknown_option(const rc_cli_command *c, char **argv, int ch)
{
    const char *arg = argv[optind - 1];
    if (ch == ':')
        fprintf(stderr, "ridecomfort %s: error: %s: expected a value\n", c->name, arg);
    else if (optopt && optopt < OPT_HELP && !(arg[0] == '-' && arg[1] == '-'))
        fprintf(stderr, "ridecomfort %s: error: unknown option '-%c'\n", c->name, optopt);
    else
        fprintf(stderr, "ridecomfort %s: error: unknown option '%s'\n", c->name, arg);
    fprintf(stderr, "  (see ridecomfort %s --help)\n", c->name);
    return RC_EXIT_INPUT;
}

static int take_operands(const rc_cli_command *c, int argc, char **argv, const char **operands)
{
    int n = argc - optind;
    for (int k = 0; k < c->max_operands; k++) operands[k] = k < n ? argv[optind + k] : NULL;
    if (n > c->max_operands) {
        fprintf(stderr, "ridecomfort %s: error: expected %s, found also '%s'\n", c->name,
                c->max_operands == 1 ? "one vehicle file" : "fewer operands", argv[optind + c->max_operands]);
        return RC_EXIT_INPUT;
    }
    if (n < c->min_operands) {
        fprintf(stderr, "ridecomfort %s: error: expected %s (see --help)\n", c->name,
                c->min_operands == 1 ? "a vehicle file" : "more operands");
        return RC_EXIT_INPUT;
    }
    return RC_EXIT_OK;
}

int rc_cli_parse(const rc_cli_command *c, int argc, char **argv, const char **operands)
{
    struct option lo[64];
    char shorts[160];
    if (c->n_opts + N_GLOBAL >= RC_CLI_COUNT(lo)) {
        fprintf(stderr, "ridecomfort %s: error: too many options in the table\n", c->name);
        return RC_EXIT_FAIL;
    }
    build_getopt(c, lo, shorts);
    optind = 0;  /* glibc: full re-initialisation (permutes operands to the end) */
    opterr = 0;
    int ch;
    while ((ch = getopt_long(argc, argv, shorts, lo, NULL)) != -1) {
        if (ch == '?' || ch == ':') return unknown_option(c, argv, ch);
        int code = ch < OPT_HELP ? code_of_short(c, ch) : ch;
        if (code == OPT_HELP) { rc_cli_help(c, stdout); return RC_CLI_HELP; }
        if (code == OPT_QUIET) { rc_cli_verbosity = -1; continue; }
        if (code == OPT_VERBOSE) { rc_cli_verbosity = 1; continue; }
        int rc = store(c->name, &c->opts[code - OPT_TABLE], optarg);
        if (rc) return rc;
    }
    return take_operands(c, argc, argv, operands);
}

/* One help line: "  -o, --output DIR      text [unit] (default X)", wrapped. */
static void help_line(FILE *f, int short_name, const char *name, const char *metavar, const char *text,
                      const char *unit, const char *def)
{
    char head[64], body[512];
    if (short_name) snprintf(head, sizeof head, "-%c, --%s%s%s", short_name, name, metavar ? " " : "", metavar ? metavar : "");
    else snprintf(head, sizeof head, "    --%s%s%s", name, metavar ? " " : "", metavar ? metavar : "");
    int n = snprintf(body, sizeof body, "%s", text);
    if (unit) n += snprintf(body + n, sizeof body - n, ", %s", unit);
    /* "(default:\x1f20)": the unit separator keeps a short default on its line */
    if (def) snprintf(body + n, sizeof body - n, strlen(def) < 16 ? " (default:\x1f%s)" : " (default: %s)", def);
    const int col = 28, width = 80;
    if (strlen(head) + 2 > col - 1) fprintf(f, "  %s\n%*s", head, col, "");
    else fprintf(f, "  %-*s", col - 2, head);
    const char *p = body;
    while (*p) {
        int len = (int)strlen(p);
        if (len > width - col) {
            len = width - col;
            while (len > 0 && p[len] != ' ') len--;
            if (len == 0) len = (int)strcspn(p, " ");
        }
        for (int k = 0; k < len; k++) fputc(p[k] == '\x1f' ? ' ' : p[k], f);
        fputc('\n', f);
        p += len;
        while (*p == ' ') p++;
        if (*p) fprintf(f, "%*s", col, "");
    }
}

void rc_cli_help(const rc_cli_command *c, FILE *f)
{
    fprintf(f, "Usage: ridecomfort %s %s\n\n%s\n\nOptions:\n", c->name, c->usage, c->summary);
    for (int i = 0; i < c->n_opts; i++) {
        const rc_cli_option *o = &c->opts[i];
        const char *def = o->def;
        char text[600];
        snprintf(text, sizeof text, "%s%s", o->help, o->type == RC_OPT_STRINGS ? " (repeatable)" : "");
        help_line(f, o->short_name, o->name, o->metavar, text, o->unit, def);
    }
    for (int i = 0; i < N_GLOBAL; i++)
        help_line(f, global_opts[i].short_name, global_opts[i].name, NULL, global_opts[i].help, NULL, NULL);
    if (c->epilog) fprintf(f, "\n%s\n", c->epilog);
}

static void vnote(const char *prefix, const char *fmt, va_list ap)
{
    fputs(prefix, stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
}

void rc_cli_note(const char *fmt, ...)
{
    if (rc_cli_verbosity < 0) return;
    va_list ap;
    va_start(ap, fmt);
    vnote("ridecomfort: note: ", fmt, ap);
    va_end(ap);
}

void rc_cli_info(const char *fmt, ...)
{
    if (rc_cli_verbosity < 1) return;
    va_list ap;
    va_start(ap, fmt);
    vnote("ridecomfort: ", fmt, ap);
    va_end(ap);
}

void rc_cli_library_note(void *user, const char *message)
{
    (void)user;
    rc_cli_note("%s", message);
}

bool rc_cli_show_progress(void)
{
    return rc_cli_verbosity >= 0 && isatty(STDERR_FILENO);
}

void rc_cli_progress(void *user, const char *what, int done, int total)
{
    (void)user;
    fprintf(stderr, "\r%s: %d/%d", what, done, total);
    if (done >= total) fputc('\n', stderr);
    fflush(stderr);
}
