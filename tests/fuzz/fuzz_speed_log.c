/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer harness: a CSV speed log, read through a fixed mission file
 * (speed.distribution: log) that names it. */
#include "fuzz.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const char mission[] = "speed: {distribution: log, file: input.csv, column: speed}\nroad: {class: average}\n";
    static rc_mission out;
    char path[300], yaml[300];
    fuzz_write("mission.yaml", (const uint8_t *)mission, sizeof mission - 1, yaml, sizeof yaml);
    fuzz_write("input.csv", data, size, path, sizeof path);
    rc_diag_list d = { 0 };
    fuzz_check(rc_config_load_mission(yaml, &out, &d), &d);
    return 0;
}
