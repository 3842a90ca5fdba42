/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rig_dump: the FRFs a rig test description reads, as text (tests only).
 *
 *   rig_dump TEST.yaml
 *
 * prints the outputs, then one line per measured frequency: f and, for every
 * output and pad, re, im and coherence (%.17g: what the reader stored, to the
 * bit). A file that does not load: its diagnostics on stderr, exit 2. */
#include <complex.h>
#include <stdio.h>
#include <stdlib.h>

#include "ridecomfort/ridecomfort.h"

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: rig_dump TEST.yaml\n");
        return 2;
    }
    rc_rig_test t;
    rc_diag_list d = { 0 };
    rc_status st = rc_config_load_rig(argv[1], &t, &d);
    for (size_t i = 0; i < d.n; i++) {
        char *s = rc_diag_format(&d, i);
        fprintf(stderr, "%s\n", s ? s : "?");
        free(s);
    }
    rc_diag_list_clear(&d);
    if (st != RC_OK) return 2;
    printf("outputs");
    for (int o = 0; o < t.n_out; o++) printf(" %s", t.out_name[o]);
    printf("\ncoherence %d\n", t.has_coherence);
    for (int i = 0; i < t.n_f; i++) {
        printf("%.17g", t.freq[i]);
        for (int q = 0; q < t.n_out * 2; q++) {
            size_t k = (size_t)i * t.n_out * 2 + q;
            printf(" %.17g %.17g %.17g", creal(t.H[k]), cimag(t.H[k]), t.coh[k]);
        }
        printf("\n");
    }
    rc_rig_test_free(&t);
    return 0;
}
