/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer harness: a UFF dataset 58 measurement file, read through a fixed
 * rig test description that names it (tests/data/rig/single-even.yaml's),
 * written once per process. */
#include "fuzz.h"
#include "ridecomfort/rig.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const char desc[] = "data: input.uff\nwheelbase: 1.3\ninputs:\n  front: {node: 101, direction: Z}\n"
                               "  rear: {node: 102, direction: Z}\noutputs:\n  saddle_x: {node: 1, direction: X}\n"
                               "  saddle_z: {node: 1}\n";
    static char yaml[300];
    char path[300];
    if (!yaml[0]) fuzz_write("rig.yaml", (const uint8_t *)desc, sizeof desc - 1, yaml, sizeof yaml);
    fuzz_write("input.uff", data, size, path, sizeof path);
    rc_rig_test t;
    memset(&t, 0, sizeof t);
    rc_diag_list d = { 0 };
    fuzz_check(rc_config_load_rig(yaml, &t, &d), &d);
    rc_rig_test_free(&t);
    return 0;
}
