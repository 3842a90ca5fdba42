/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Builders of the report's figures (figures.c), used by report.c. */
#ifndef RC_FIGURES_H
#define RC_FIGURES_H

#include "plot.h"
#include "study_figures.h"
#include "ridecomfort/report.h"

typedef struct {
    const rc_report_input *in;
    const rc_results *r;
} rc_report_ctx;

typedef enum { MEAN_WITH_LIMIT, MEAN_COMPARE, WEIGHTED } mission_plot;

/// Missions of a section (out has RC_TPL_MAX_LIST places): the named ones that
/// are in the run, all when it names none, and the run's first mission when it
/// names only missions that are not in the run. At least 1 for a run with missions.
int rc_section_missions(const rc_results *r, const rc_section *s, const rc_mission_result **out);
/// When a section names missions that are not in the run: true, and `out` says
/// which and what the section shows instead.
bool rc_section_note(const rc_results *r, const rc_section *s, char *out, size_t size);
/// Build the figure of a figure section. Errors: RC_ERR_NOMEM (allocation),
/// or a numerical status of a sensitivity map (why says which design).
rc_status rc_fig_build(const rc_report_ctx *c, const rc_section *s, const char *name, double w, rc_figure **out,
                       char *why, size_t n);

/// Measured FRFs (r->measured): shade on p the grid frequencies where the
/// coherence of output o to pad k is below the test's threshold (nothing for
/// the model); fr: the grid (n_f, Hz), coh: n_f scratch; legend: an entry
/// "γ² < threshold" in p's legend.
void rc_fig_low_coherence(rc_panel *p, const rc_results *r, int o, int k, const double *fr, double *coh, bool legend);

/* Each returns a new figure `name` of width w (points), or NULL. */
rc_figure *rc_fig_frf(const rc_report_ctx *c, const rc_section *s, const char *name, double w);
rc_figure *rc_fig_nyquist(const rc_report_ctx *c, const rc_section *s, const char *name, double w);
rc_figure *rc_fig_per_speed(const rc_report_ctx *c, const rc_section *s, const char *name, double w, bool psd);
rc_figure *rc_fig_road(const rc_report_ctx *c, const rc_section *s, const char *name, double w);
rc_figure *rc_fig_missions(const rc_report_ctx *c, const rc_section *s, const char *name, double w, mission_plot kind);
rc_figure *rc_fig_density(const rc_report_ctx *c, const rc_section *s, const char *name, double w);
/* study_figures.c: through the design engine of `ridecomfort sweep` (study.h) */
/// The I0 maps of Fig. 12 (front/rear damping, front/rear stiffness); *st and why on failure.
rc_figure *rc_fig_sensitivity(const rc_report_ctx *c, const rc_section *s, const char *name, double w, char *why,
                              size_t nwhy, rc_status *st);
/// A template's sweep figure (`set:`); *st and why on failure (RC_ERR_INPUT
/// with the template's file:line:col for a bad parameter).
rc_figure *rc_fig_sweep(const rc_report_ctx *c, const rc_section *s, const char *name, double w, char *why,
                        size_t nwhy, rc_status *st);

#endif
