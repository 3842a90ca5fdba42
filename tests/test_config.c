/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Vehicle files: the shipped ones load, variants merge, and every bad input
 * in tests/data/bad/ gives exactly the messages of its .expected file. */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "bad_inputs.h"
#include "ridecomfort/ridecomfort.h"

/* Every .yaml in tests/data/<sub> is rejected with its .expected messages. */
typedef enum { VEHICLE, MISSION, TEMPLATE } input_kind;

static rc_status load_kind(const char *path, const char *name, rc_diag_list *d, void *user)
{
    (void)name;
    static rc_vehicle v;
    static rc_mission ms;
    static rc_template tp;
    input_kind kind = *(const input_kind *)user;
    return kind == MISSION ? rc_config_load_mission(path, &ms, d)
         : kind == TEMPLATE ? rc_config_load_template(path, &tp, d)
         : rc_config_load_vehicle(path, &v, d);
}

static void test_bad_dir(const char *sub, input_kind kind)
{
    check_bad_inputs(sub, kind == TEMPLATE ? 4 : 10, load_kind, &kind);
}

static void load_ok(const char *rel, rc_vehicle *v)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", RC_SOURCE_DIR, rel);
    rc_diag_list d = { 0 };
    rc_status st = rc_config_load_vehicle(path, v, &d);
    CHECK(st == RC_OK, "%s: %s", rel, rc_status_str(st));
    for (size_t i = 0; i < d.n; i++) fprintf(stderr, "%s\n", rc_diag_format(&d, i));
    rc_diag_list_clear(&d);
}

static void test_shipped_vehicles(void)
{
    rc_vehicle s, variant, sport;
    load_ok("vehicles/scooter150.yaml", &s);
    /* the paper's reference settings at the documented key paths */
    CHECK_NEAR(s.front.stiffness, 17650, 0, 0);
    CHECK_NEAR(s.front.damping, 750, 0, 0);
    CHECK_NEAR(s.rear.stiffness, 16000, 0, 0);
    CHECK_NEAR(s.rear.damping, 1350, 0, 0);
    CHECK(s.n_points >= 1 && !strcmp(s.points[0].name, "saddle"), "saddle first");
    CHECK(!strcmp(s.name, "Reference 150 cc scooter"), "name %s", s.name);

    /* deep merge: the variant changes one key and inherits everything else */
    load_ok("vehicles/scooter150-soft-front.yaml", &variant);
    CHECK_NEAR(variant.front.stiffness, 14000, 0, 0);
    CHECK_NEAR(variant.front.damping, s.front.damping, 0, 0);
    CHECK_NEAR(variant.front.preload, s.front.preload, 0, 0);
    CHECK_NEAR(variant.rear.stiffness, s.rear.stiffness, 0, 0);
    CHECK_NEAR(variant.frame.mass, s.frame.mass, 0, 0);
    CHECK(strcmp(variant.name, s.name) != 0, "variant keeps its own name");
    CHECK(!strcmp(variant.based_on, "scooter150.yaml") && !s.based_on[0], "based_on '%s'", variant.based_on);

    load_ok("vehicles/sport-touring.yaml", &sport);
    CHECK(sport.drive_reaction_on_frame, "sport-touring drive reaction on the frame");
    CHECK(!sport.rear.separate_damper, "monoshock is a coil-over");
}

/* Write text to a temporary file; its path in out. */
static void write_temp(char *out, size_t n, const char *head, size_t fill, char c, const char *tail)
{
    snprintf(out, n, "/tmp/rc-test-config-XXXXXX");
    int fd = mkstemp(out);
    FILE *f = fdopen(fd, "wb");
    fputs(head, f);
    for (size_t i = 0; i < fill; i++) fputc(c, f);
    fputs(tail, f);
    fclose(f);
}

/* The YAML budget (yaml_tree.h) on inputs too large to keep in the repository,
 * and aliases within it. */
static void test_budget(void)
{
    rc_vehicle a, base;
    load_ok("tests/data/aliases.yaml", &a);
    load_ok("vehicles/scooter150.yaml", &base);
    /* rear: *tyre is the front tyre's mapping (tests/data/aliases.yaml) */
    CHECK_NEAR(a.rear_tyre.radial_stiffness, 100000, 0, 0);
    CHECK_NEAR(a.rear_tyre.radial_damping, a.front_tyre.radial_damping, 0, 0);
    CHECK_NEAR(a.rear.stiffness, base.rear.stiffness, 0, 0);

    char path[64], want[200];
    rc_diag_list d = { 0 };
    /* a scalar of 64 KiB + 1 byte: the limit is RC_YAML_MAX_SCALAR = 65536 */
    write_temp(path, sizeof path, "name: ", 65537, 'x', "\n");
    CHECK(rc_config_load_vehicle(path, &a, &d) == RC_ERR_INPUT, "huge scalar");
    snprintf(want, sizeof want, "%s:1:7: error: name: expected at most 65536 bytes in one scalar, found more", path);
    char *got = d.n ? rc_diag_format(&d, 0) : NULL;
    CHECK(d.n == 1 && !strcmp(got, want), "huge scalar: %s", got ? got : "(none)");
    free(got);
    rc_diag_list_clear(&d);
    unlink(path);
    /* 2^20 + 4 bytes: "name: x\n#" (9 bytes), 2^20 - 6 x's, "\n". Line 2 starts at offset 8, so
     * the first byte beyond RC_YAML_MAX_FILE_BYTES (offset 2^20) is on line 2, column 2^20 - 8 + 1 */
    write_temp(path, sizeof path, "name: x\n#", (1u << 20) - 6, 'x', "\n");
    CHECK(rc_config_load_vehicle(path, &a, &d) == RC_ERR_INPUT, "huge file");
    snprintf(want, sizeof want, "%s:2:%d: error: (file): expected at most 1048576 bytes, found more", path, (1 << 20) - 7);
    got = d.n ? rc_diag_format(&d, 0) : NULL;
    CHECK(d.n == 1 && !strcmp(got, want), "huge file: %s", got ? got : "(none)");
    free(got);
    rc_diag_list_clear(&d);
    unlink(path);
}

int main(void)
{
    test_shipped_vehicles();
    test_budget();
    test_bad_dir("bad", VEHICLE);
    test_bad_dir("bad-missions", MISSION);
    test_bad_dir("bad-templates", TEMPLATE);
    /* the shipped templates load */
    static rc_template t;
    rc_diag_list d = { 0 };
    char path[1024];
    snprintf(path, sizeof path, "%s/templates/design-review.yaml", RC_SOURCE_DIR);
    CHECK(rc_config_load_template(path, &t, &d) == RC_OK, "design-review");
    CHECK(t.n_missions == 4 && t.n_sections >= 15, "design-review: %d missions, %d sections", t.n_missions, t.n_sections);
    snprintf(path, sizeof path, "%s/templates/summary.yaml", RC_SOURCE_DIR);
    CHECK(rc_config_load_template(path, &t, &d) == RC_OK, "summary");
    rc_diag_list_clear(&d);
    return CHECK_DONE();
}
