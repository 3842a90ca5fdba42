/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The report of a rig test (measured FRFs, no model): what the title page,
 * the FRF figure's caption and the method say instead of the model's text. */
#ifndef RC_REPORT_MEASURED_H
#define RC_REPORT_MEASURED_H

#include <stdbool.h>
#include <stddef.h>

#include "layout.h"
#include "ridecomfort/analysis.h"
#include "ridecomfort/template.h"

/// Title-page lines of a rig test: the test file, the test, its channels,
/// band and coherence (Pango markup). `test_file` as given on the command line.
void rc_measured_title_lines(const rc_results *r, const char *test_file, char *file_line, size_t n1, char *frf_line,
                             size_t n2);

/// The caption of the FRF figure of measured FRFs (no modes to mark, the
/// rig's pads instead of the road); false when s is not that figure.
bool rc_measured_caption(const rc_results *r, const rc_section *s, char *out, size_t n);

/// The method's paragraphs on where the FRFs come from (in place of the
/// model's): the measured FRFs, their interpolation, band and wheelbase filtering.
void rc_measured_method(rc_layout *L, const rc_results *r);

/// Share of I^2 from low-coherence frequencies above which a mission's
/// indices are marked as resting on them (1 %: with gamma^2 = 0.5 and 40
/// averages an H1 estimate's |H|^2 has a random error of about 22 %
/// (Bendat & Piersol eq. 9.90, doubled for the square), so 1 % of I^2 there
/// moves I by about 0.1 %, the size of the interpolation and noise errors
/// measured on the synthetic tests; README "Measured FRFs").
#define RC_LOW_COHERENCE_NOTABLE 0.01

/// Whether mission k's indices rest on low-coherence frequencies (share of
/// I^2 above RC_LOW_COHERENCE_NOTABLE): its row in the index table is marked.
bool rc_measured_low_coherence_mark(const rc_results *r, int k);

/// The note under the index table of measured FRFs: the coherence
/// threshold and, per mission, the share of I^2 from the frequencies below it.
void rc_measured_coherence_note(rc_layout *L, const rc_results *r);

#endif
