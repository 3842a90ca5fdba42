/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer harness: a thresholds file (YAML) through rc_config_load_thresholds. */
#include "fuzz.h"
#include "ridecomfort/compare.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static rc_thresholds out;
    char path[300];
    fuzz_write("input.yaml", data, size, path, sizeof path);
    rc_diag_list d = { 0 };
    fuzz_check(rc_config_load_thresholds(path, &out, &d), &d);
    return 0;
}
