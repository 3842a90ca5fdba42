/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer harness: a vehicle file (YAML) through rc_config_load_vehicle. */
#include "fuzz.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static rc_vehicle out;
    char path[300];
    fuzz_write("input.yaml", data, size, path, sizeof path);
    rc_diag_list d = { 0 };
    fuzz_check(rc_config_load_vehicle(path, &out, &d), &d);
    return 0;
}
