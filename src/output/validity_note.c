/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "validity_note.h"

#include <stdio.h>
#include <string.h>

#include "text.h"

void rc_report_validity_footnote(rc_layout *L, const rc_results *r)
{
    char buf[4096];
    size_t len = 0;
    for (int k = 0; k < r->n_missions; k++) {
        const rc_validity *v = &r->missions[k].validity;
        if (v->valid) continue;
        char name[160];
        rc_text_escape(r->missions[k].mission.name, name, sizeof name);
        len += (size_t)snprintf(buf + len, sizeof buf - len, "%s\u2020 <i>%s</i>: the linear result is doubtful: ",
                                len ? "\n" : "", name);
        for (int i = 0; i < v->n_reasons && len < sizeof buf; i++) {
            char esc[400];
            rc_text_escape(v->reasons[i], esc, sizeof esc);
            len += (size_t)snprintf(buf + len, sizeof buf - len, "%s%s", i ? "; " : "", esc);
        }
        if (len >= sizeof buf) break;
    }
    if (!len) return;
    if (len < sizeof buf)
        snprintf(buf + len, sizeof buf - len, "\nChecks (Gaussian response, as the linear method assumes): adhesion "
                 "index above 0.5, twice the rms suspension travel beyond the margin to the nearer stop, saddle "
                 "vertical rms above g/2. The time-domain simulation (<tt>ridecomfort simulate</tt>) shows what the "
                 "non-linear model does instead.");
    rc_layout_paragraph(L, buf, RC_LAYOUT_SMALL);
}
