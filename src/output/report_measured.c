/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The report of a rig test: title page, FRF caption and method text that
 * describe the measured FRFs rather than a vehicle model. */
#include "report_measured.h"

#include <stdio.h>
#include <string.h>

#include "text.h"

/* "saddle_x, saddle_z and handlebar_z" (escaped) */
static void channel_list(const rc_results *r, char *out, size_t n)
{
    out[0] = 0;
    for (int o = 0; o < r->n_out; o++) {
        char e[96];
        rc_text_escape(r->out_name[o], e, sizeof e);
        size_t l = strlen(out);
        snprintf(out + l, n - l, "%s<tt>%s</tt>", o == 0 ? "" : o == r->n_out - 1 ? " and " : ", ", e);
    }
}

void rc_measured_title_lines(const rc_results *r, const char *test_file, char *file_line, size_t n1, char *frf_line,
                             size_t n2)
{
    char file[300], name[200], ch[1200];
    rc_text_escape(test_file, file, sizeof file);
    rc_text_escape(r->source_name, name, sizeof name);
    channel_list(r, ch, sizeof ch);
    snprintf(file_line, n1, "Rig test file: <tt>%s</tt>", file);
    snprintf(frf_line, n2, "Measured FRFs of the rig test <i>%s</i> (no vehicle model): channels %s, each to the front "
             "and rear pad; measured band %.3g\u2013%.3g Hz; pad distance %.4g m; coherence threshold %g, "
             "%d grid frequencies below it on a saddle channel.", name, ch, r->band[0], r->band[1], r->trim.wheelbase,
             r->coherence_min, r->n_low_coherence);
}

bool rc_measured_caption(const rc_results *r, const rc_section *s, char *out, size_t n)
{
    if (!r->measured || s->type != RC_SEC_FIGURE || s->figure != RC_FIG_FRF) return false;
    char name[200];
    rc_text_escape(r->source_name, name, sizeof name);
    char coh[400];
    if (r->n_low_coherence)
        snprintf(coh, sizeof coh, " Shaded: the frequencies where that panel's channel has a coherence "
                 "\u03b3<sup>2</sup> below the test's threshold %g (%d grid frequencies on some saddle channel; below "
                 "the band the first measured coherence).", r->coherence_min, r->n_low_coherence);
    else
        snprintf(coh, sizeof coh, " No grid frequency has a saddle coherence below the test's threshold %g (a test "
                 "without coherence records counts as coherent): nothing is shaded.", r->coherence_min);
    snprintf(out, n, "Saddle accelerations per unit pad displacement under the front (f) and rear (r) wheel, measured "
             "on the rig (test <i>%s</i>, band %.3g\u2013%.3g Hz, interpolated onto the analysis grid; below %.3g Hz the "
             "quasi-static extension), magnitude and phase; no modes are marked: the FRFs are measured, not computed "
             "from a model (the paper's Fig. 2).%s", name, r->band[0], r->band[1], r->band[0], coh);
    return true;
}

void rc_measured_method(rc_layout *L, const rc_results *r)
{
    char name[200], ch[1200], b[3000];
    rc_text_escape(r->source_name, name, sizeof name);
    channel_list(r, ch, sizeof ch);
    snprintf(b, sizeof b,
        "<b>Measured FRFs.</b> No vehicle model: the FRFs are those of the two-poster rig test <i>%s</i>, "
        "the channels %s per unit displacement of the front and rear pad, measured from %.3g to %.3g Hz. They are "
        "interpolated onto the analysis grid (log-magnitude and phase linear between measured points; below the first "
        "measured frequency f<sub>1</sub> the quasi-static <i>H</i>(f<sub>1</sub>)(f/f<sub>1</sub>)<sup>2</sup>) and "
        "serve every mission speed. Coherence threshold %g: %d grid frequencies have a saddle channel below it.",
        name, ch, r->band[0], r->band[1], r->coherence_min, r->n_low_coherence);
    rc_layout_paragraph(L, b, RC_LAYOUT_BODY);
    snprintf(b, sizeof b,
        "<b>Wheelbase filtering.</b> <i>H</i>*(\u03c9, V) = <i>H</i><sub>f</sub> + <i>H</i><sub>r</sub> "
        "e<sup>\u2212i\u03c9p/V</sup>, p the rig's pad distance, %.4g m.", r->trim.wheelbase);
    rc_layout_paragraph(L, b, RC_LAYOUT_BODY);
}

bool rc_measured_low_coherence_mark(const rc_results *r, int k)
{
    return r->measured && r->missions[k].low_coherence_share > RC_LOW_COHERENCE_NOTABLE;
}

void rc_measured_coherence_note(rc_layout *L, const rc_results *r)
{
    if (!r->measured) return;
    char b[4096];
    size_t len = (size_t)snprintf(b, sizeof b, "Measured FRFs, coherence threshold %g: share of I<sup>2</sup> from the "
                                  "frequencies where a saddle channel of that axis has \u03b3<sup>2</sup> below it "
                                  "(shaded on the FRF figure):", r->coherence_min);
    int marked = 0;
    for (int k = 0; k < r->n_missions && len < sizeof b; k++) {
        char name[160];
        rc_text_escape(r->missions[k].mission.name, name, sizeof name);
        bool mark = rc_measured_low_coherence_mark(r, k);
        marked += mark;
        len += (size_t)snprintf(b + len, sizeof b - len, "%s <i>%s</i>%s %.2g %%", k ? "," : "", name, mark ? " \u2021" : "",
                                100 * r->missions[k].low_coherence_share);
    }
    if (len < sizeof b)
        snprintf(b + len, sizeof b - len, marked ? ". \u2021 More than %g %% of I<sup>2</sup>: these indices rest on "
                 "low-coherence data and carry their larger random error." : ". No mission takes more than %g %% of "
                 "I<sup>2</sup> from them.", 100 * RC_LOW_COHERENCE_NOTABLE);
    rc_layout_paragraph(L, b, RC_LAYOUT_SMALL);
}
