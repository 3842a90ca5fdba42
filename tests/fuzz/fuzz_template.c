/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer harness: a template file (YAML) through rc_config_load_template. */
#include "fuzz.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static rc_template out;
    char path[300];
    fuzz_write("input.yaml", data, size, path, sizeof path);
    rc_diag_list d = { 0 };
    fuzz_check(rc_config_load_template(path, &out, &d), &d);
    return 0;
}
