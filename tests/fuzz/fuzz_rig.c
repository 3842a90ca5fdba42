/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer harness: a rig test description (YAML) through rc_config_load_rig;
 * the measurement files it may name (data.uff, data.csv) are valid ones
 * written beside it once. */
#include "fuzz.h"
#include "ridecomfort/rig.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static int ready;
    char path[300];
    if (!ready) {
        static const char csv[] = "frequency_hz,saddle_z_front_re,saddle_z_front_im\n1,0.1,0\n2,0.4,0.1\n3,0.9,0.2\n";
        fuzz_write("data.csv", (const uint8_t *)csv, sizeof csv - 1, path, sizeof path);
        ready = 1;
    }
    rc_rig_test t;
    memset(&t, 0, sizeof t);
    fuzz_write("input.yaml", data, size, path, sizeof path);
    rc_diag_list d = { 0 };
    fuzz_check(rc_config_load_rig(path, &t, &d), &d);
    rc_rig_test_free(&t);
    return 0;
}
