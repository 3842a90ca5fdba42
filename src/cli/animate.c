/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `ridecomfort animate`: mode-shape and forced-response animations. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "output.h"
#include "ridecomfort/anim.h"

static void usage(FILE *f)
{
    fputs("Usage: ridecomfort animate VEHICLE.yaml -o DIR [--mode NAME] [--frames N] [--size WxH]\n"
          "                           [--format gif|webp] [--speed V] [--bump H,L] [--sine A,F]\n"
          "  writes DIR/modes/<mode>.gif and <mode>-keyframes.png for every oscillating mode\n"
          "  (or the one named), and DIR/forced/bump.gif (--bump height,length in m, default\n"
          "  0.03,0.5) or DIR/forced/sine.gif (--sine amplitude m, frequency Hz)\n", f);
}

static int parse_pair(const char *opt, const char *v, double *a, double *b)
{
    char *end;
    *a = v ? strtod(v, &end) : 0;
    if (!v || end == v || *end != ',' || !(*a > 0)) goto bad;
    const char *s = end + 1;
    *b = strtod(s, &end);
    if (end == s || *end || !(*b > 0)) goto bad;
    return RC_EXIT_OK;
bad:
    fprintf(stderr, "ridecomfort animate: error: %s: expected two positive numbers A,B, found '%s'\n", opt, v ? v : "nothing");
    return RC_EXIT_INPUT;
}

int rc_cli_animate(int argc, char **argv)
{
    const char *vehicle = NULL, *dir = NULL, *only = NULL;
    rc_anim_options o = rc_anim_defaults();
    double speed = 20;
    rc_road_input road = { true, 0.03, 0.5, 0 };
    bool sine = false;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *val = i + 1 < argc ? argv[i + 1] : NULL;
        int rc = RC_EXIT_OK;
        if (!strcmp(a, "-o") || !strcmp(a, "--output")) { dir = val; i++; if (!val) rc = RC_EXIT_INPUT; }
        else if (!strcmp(a, "--mode")) { only = val; i++; if (!val) rc = RC_EXIT_INPUT; }
        else if (!strcmp(a, "--frames")) {
            double f;
            rc = rc_cli_parse_positive("--frames", val, &f);
            if (!rc && (f != floor(f) || f < 8 || f > 480)) {
                fprintf(stderr, "ridecomfort animate: error: --frames: expected a whole number from 8 to 480, found %s\n", val);
                rc = RC_EXIT_INPUT;
            }
            o.frames = (int)f;
            i++;
        } else if (!strcmp(a, "--size")) {
            int w, h;
            char extra;
            if (!val || sscanf(val, "%dx%d%c", &w, &h, &extra) != 2 || w < 160 || h < 90 || w > 3840 || h > 2160) {
                fprintf(stderr, "ridecomfort animate: error: --size: expected WxH from 160x90 to 3840x2160, found '%s'\n", val ? val : "nothing");
                rc = RC_EXIT_INPUT;
            } else { o.width = w; o.height = h; }
            i++;
        } else if (!strcmp(a, "--format")) {
            if (val && !strcmp(val, "gif")) o.webp = false;
            else if (val && !strcmp(val, "webp")) o.webp = true;
            else { fprintf(stderr, "ridecomfort animate: error: --format: expected gif or webp, found '%s'\n", val ? val : "nothing"); rc = RC_EXIT_INPUT; }
            i++;
        } else if (!strcmp(a, "--speed")) { rc = rc_cli_parse_positive("--speed", val, &speed); i++; }
        else if (!strcmp(a, "--bump")) { rc = parse_pair("--bump", val, &road.height_m, &road.length_m); road.bump = true; sine = false; i++; }
        else if (!strcmp(a, "--sine")) { rc = parse_pair("--sine", val, &road.height_m, &road.frequency_hz); road.bump = false; sine = true; i++; }
        else if (!strcmp(a, "-h") || !strcmp(a, "--help")) { usage(stdout); exit(0); }
        else if (a[0] == '-' && a[1]) { fprintf(stderr, "ridecomfort animate: error: unknown option '%s'\n", a); rc = RC_EXIT_INPUT; }
        else if (!vehicle) vehicle = a;
        else { fprintf(stderr, "ridecomfort animate: error: expected one vehicle file, found also '%s'\n", a); rc = RC_EXIT_INPUT; }
        if (rc) {
            if (rc == RC_EXIT_INPUT && !val && (!strcmp(a, "-o") || !strcmp(a, "--mode")))
                fprintf(stderr, "ridecomfort animate: error: %s: expected a value\n", a);
            return rc;
        }
    }
    if (!vehicle || !dir) {
        fprintf(stderr, "ridecomfort animate: error: expected a vehicle file and -o DIR\n");
        usage(stderr);
        return RC_EXIT_INPUT;
    }
    rc_vehicle v;
    int rc = rc_cli_load_vehicle(vehicle, &v);
    if (rc) return rc;
    rc_model *m = NULL;
    rc_trim t;
    rc_linear lin;
    if ((rc = rc_cli_linear_model(&v, speed, &m, &t, &lin))) { rc_model_destroy(m); return rc; }
    rc_modes md;
    rc_status st = rc_modes_compute(m, &t, &lin, &md);
    if (st != RC_OK) {
        fprintf(stderr, "ridecomfort: error: %s: %s at %g m/s\n", v.name, rc_status_str(st), speed);
        rc_model_destroy(m);
        return RC_EXIT_NUMERIC;
    }
    int found = 0;
    for (int i = 0; i < md.n; i++) found += !only || !strcmp(md.mode[i].name, only);
    if (only && !found) {
        fprintf(stderr, "ridecomfort animate: error: --mode: expected one of");
        for (int i = 0; i < md.n; i++) fprintf(stderr, "%s '%s'", i ? "," : "", md.mode[i].name);
        fprintf(stderr, ", found '%s'\n", only);
        rc_model_destroy(m);
        return RC_EXIT_INPUT;
    }
    rc_renderer *r;
    char why[300];
    st = rc_renderer_create(m, o.width, o.height, &r, why, sizeof why);
    if (st != RC_OK) {
        fprintf(stderr, "ridecomfort: error: %s: %s\n", rc_status_str(st), why);
        rc_model_destroy(m);
        return RC_EXIT_FAIL;
    }
    char modes_dir[4096], forced_dir[4096];
    snprintf(modes_dir, sizeof modes_dir, "%s/modes", dir);
    snprintf(forced_dir, sizeof forced_dir, "%s/forced", dir);
    int exit_code = RC_EXIT_OK;
    if (rc_out_mkdirs(modes_dir) || rc_out_mkdirs(forced_dir)) {
        fprintf(stderr, "ridecomfort: error: cannot create %s\n", modes_dir);
        exit_code = RC_EXIT_FAIL;
    }
    for (int i = 0; i < md.n && !exit_code; i++) {
        const rc_mode *mo = &md.mode[i];
        if (only ? strcmp(mo->name, only) != 0 : mo->overdamped) continue;
        st = rc_anim_mode(r, m, &t, mo, &o, modes_dir, why, sizeof why);
        if (st != RC_OK) { fprintf(stderr, "ridecomfort: error: %s: %s\n", rc_status_str(st), why); exit_code = RC_EXIT_FAIL; }
    }
    if (!exit_code && !only) {
        st = rc_anim_forced(r, m, &t, &lin, &road, &o, forced_dir, sine ? "sine" : "bump", why, sizeof why);
        if (st != RC_OK) { fprintf(stderr, "ridecomfort: error: %s: %s\n", rc_status_str(st), why); exit_code = RC_EXIT_FAIL; }
    }
    rc_renderer_destroy(r);
    rc_model_destroy(m);
    return exit_code;
}
