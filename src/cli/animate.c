/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `ridecomfort animate`: mode-shape and forced-response animations. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "output.h"
#include "ridecomfort/anim.h"

typedef struct {
    const char *vehicle, *dir, *only;
    rc_anim_options anim;
    double speed;
    rc_road_input road;
    bool sine;
} animate_options;

static int parse_pair(const char *opt, const char *v, double *a, double *b)
{
    char *end;
    *a = strtod(v, &end);
    if (end == v || *end != ',' || !(*a > 0) || !isfinite(*a)) goto bad;
    const char *s = end + 1;
    *b = strtod(s, &end);
    if (end == s || *end || !(*b > 0) || !isfinite(*b)) goto bad;
    return RC_EXIT_OK;
bad:
    fprintf(stderr, "ridecomfort animate: error: --%s: expected two positive numbers A,B, found '%s'\n", opt, v);
    return RC_EXIT_INPUT;
}

static int parse_bump(const char *cmd, const rc_cli_option *opt, const char *v)
{
    animate_options *o = opt->to.custom;
    o->road.bump = true;
    o->sine = false;
    return parse_pair(opt->name, v, &o->road.height_m, &o->road.length_m);
}

static int parse_sine(const char *cmd, const rc_cli_option *opt, const char *v)
{
    animate_options *o = opt->to.custom;
    o->road.bump = false;
    o->sine = true;
    return parse_pair(opt->name, v, &o->road.height_m, &o->road.frequency_hz);
}

static int parse_size(const char *cmd, const rc_cli_option *opt, const char *v)
{
    rc_anim_options *a = opt->to.custom;
    int w, h;
    char extra;
    if (sscanf(v, "%dx%d%c", &w, &h, &extra) != 2 || w < 160 || h < 90 || w > 3840 || h > 2160) {
        fprintf(stderr, "ridecomfort animate: error: --size: expected WxH from 160x90 to 3840x2160, found '%s'\n", v);
        return RC_EXIT_INPUT;
    }
    a->width = w;
    a->height = h;
    return RC_EXIT_OK;
}

static int parse(int argc, char **argv, animate_options *o)
{
    *o = (animate_options){ .anim = rc_anim_defaults(), .speed = 20, .road = { true, 0.03, 0.5, 0 } };
    int format = 0;
    const rc_cli_option opts[] = {
        { .name = "output", .short_name = 'o', .type = RC_OPT_STRING, .to.str = &o->dir, .metavar = "DIR",
          .help = "output directory (created)" },
        { .name = "mode", .type = RC_OPT_STRING, .to.str = &o->only, .metavar = "NAME",
          .def = "every oscillating mode", .help = "the one mode to animate (e.g. pitch, \"front hop\")" },
        { .name = "frames", .type = RC_OPT_INT, .to.i = &o->anim.frames, .metavar = "N", .def = "48",
          .help = "frames per loop", .min = 8, .max = 480 },
        { .name = "size", .type = RC_OPT_CUSTOM, .to.custom = &o->anim, .metavar = "WxH", .unit = "pixels",
          .def = "640x360", .help = "frame size", .parse = parse_size },
        { .name = "format", .type = RC_OPT_CHOICE, .to.i = &format, .metavar = "gif|webp", .def = "gif",
          .help = "animation file format", .choices = "gif|webp" },
        { .name = "real-time", .type = RC_OPT_FLAG, .to.flag = &o->anim.real_time,
          .help = "play each loop at the motion's own period (fewer frames, at least 20 ms each) instead of "
                  "2 s per loop; every frame states the time scale either way" },
        { .name = "speed", .type = RC_OPT_NUMBER, .to.num = &o->speed, .metavar = "V", .unit = "m/s",
          .def = "20", .help = "trim speed", .min = RC_MIN_SPEED_MPS, .max = RC_MAX_SPEED_MPS },
        { .name = "bump", .type = RC_OPT_CUSTOM, .to.custom = o, .metavar = "H,L", .unit = "m",
          .def = "0.03,0.5", .help = "forced response over a cosine bump of height H and length L",
          .parse = parse_bump },
        { .name = "sine", .type = RC_OPT_CUSTOM, .to.custom = o, .metavar = "A,F", .unit = "m and Hz",
          .help = "forced response over a sine road of amplitude A and frequency F (instead of the bump)",
          .parse = parse_sine },
    };
    const rc_cli_command c = {
        "animate", "VEHICLE.yaml -o DIR [OPTIONS]",
        "Mode-shape and forced-response animations: DIR/modes/<mode>.gif (or .webp) and\n"
        "<mode>-keyframes.png for every oscillating mode (or the one named by --mode), and\n"
        "DIR/forced/bump.gif or sine.gif. Progress is shown on a terminal.",
        opts, RC_CLI_COUNT(opts), 1, 1, NULL,
    };
    int rc = rc_cli_parse(&c, argc, argv, &o->vehicle);
    o->anim.webp = format == 1;
    if (!rc && !o->dir) {
        fprintf(stderr, "ridecomfort animate: error: expected a vehicle file and -o DIR (see --help)\n");
        rc = RC_EXIT_INPUT;
    }
    return rc;
}


static void list_oscillating(const rc_modes *md)
{
    int k = 0;
    for (int i = 0; i < md->n; i++)
        if (!md->mode[i].overdamped) fprintf(stderr, "%s '%s'", k++ ? "," : "", md->mode[i].name);
}

/* --mode names an oscillating mode: an unknown or overdamped one is refused. */
static int check_mode(const rc_modes *md, const char *only)
{
    for (int i = 0; i < md->n; i++) {
        const rc_mode *mo = &md->mode[i];
        if (strcmp(mo->name, only)) continue;
        if (!mo->overdamped) return RC_EXIT_OK;
        fprintf(stderr, "ridecomfort animate: error: --mode: '%s' is overdamped (eigenvalue %.4g 1/s, time constant "
                "%.3g s): it does not oscillate, so it has no animation; expected one of", only, mo->eigen_re,
                -1.0 / mo->eigen_re);
        list_oscillating(md);
        fputc('\n', stderr);
        return RC_EXIT_INPUT;
    }
    fprintf(stderr, "ridecomfort animate: error: --mode: expected one of");
    list_oscillating(md);
    fprintf(stderr, ", found '%s'\n", only);
    return RC_EXIT_INPUT;
}

int rc_cli_animate(int argc, char **argv)
{
    animate_options opt;
    int rc = parse(argc, argv, &opt);
    if (rc) return rc == RC_CLI_HELP ? RC_EXIT_OK : rc;
    const char *vehicle = opt.vehicle, *dir = opt.dir, *only = opt.only;
    rc_anim_options o = opt.anim;
    if (rc_cli_show_progress()) o.progress = rc_cli_progress;
    double speed = opt.speed;
    rc_road_input road = opt.road;
    bool sine = opt.sine;
    rc_vehicle v;
    rc = rc_cli_load_vehicle(vehicle, &v);
    if (rc) return rc;
    rc_model *m = NULL;
    rc_trim t;
    rc_linear lin;
    if ((rc = rc_cli_linear_model(vehicle, &v, speed, &m, &t, &lin))) { rc_model_destroy(m); return rc; }
    rc_modes md;
    rc_status st = rc_modes_compute(m, &t, &lin, &md);
    if (st != RC_OK) {
        fprintf(stderr, "ridecomfort: error: %s: %s at %g m/s\n", v.name, rc_status_str(st), speed);
        rc_model_destroy(m);
        return RC_EXIT_NUMERIC;
    }
    if (only && (rc = check_mode(&md, only))) { rc_model_destroy(m); return rc; }
    /* lock the output directory before the work, so that a second run on it
     * fails at once; write into a staging directory swapped in when complete */
    rc_outdir *od = NULL;
    if ((rc = rc_cli_outdir_begin(dir, &od))) { rc_model_destroy(m); return rc; }
    rc_renderer *r;
    char why[300];
    st = rc_renderer_create(m, o.width, o.height, &r, why, sizeof why);
    if (st != RC_OK) {
        fprintf(stderr, "ridecomfort: error: %s: %s\n", rc_status_str(st), why);
        rc_model_destroy(m);
        return rc_cli_outdir_end(od, RC_EXIT_FAIL);
    }
    int exit_code = RC_EXIT_OK;
    char modes_dir[4200], forced_dir[4200];
    {
        snprintf(modes_dir, sizeof modes_dir, "%s/modes", rc_outdir_path(od));
        snprintf(forced_dir, sizeof forced_dir, "%s/forced", rc_outdir_path(od));
        if (rc_out_mkdirs(modes_dir) || rc_out_mkdirs(forced_dir)) {
            char what[4300];
            snprintf(what, sizeof what, "cannot create %s", modes_dir);
            rc_cli_write_error(what);
            exit_code = RC_EXIT_FAIL;
        }
    }
    for (int i = 0; i < md.n && !exit_code; i++) {
        const rc_mode *mo = &md.mode[i];
        if (only ? strcmp(mo->name, only) != 0 : mo->overdamped) continue;
        st = rc_anim_mode(r, m, &t, mo, &o, modes_dir, NULL, why, sizeof why);
        if (st != RC_OK) { rc_cli_status_error(st, why); exit_code = RC_EXIT_FAIL; }
    }
    if (!exit_code && !only) {
        st = rc_anim_forced(r, m, &t, &lin, &road, &o, forced_dir, sine ? "sine" : "bump", why, sizeof why);
        if (st != RC_OK) { rc_cli_status_error(st, why); exit_code = RC_EXIT_FAIL; }
    }
    exit_code = rc_cli_outdir_end(od, exit_code);
    rc_renderer_destroy(r);
    rc_model_destroy(m);
    return exit_code;
}
