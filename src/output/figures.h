/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Builders of the report's figures (figures.c), used by report.c. */
#ifndef RC_FIGURES_H
#define RC_FIGURES_H

#include "ridecomfort/plot.h"
#include "ridecomfort/report.h"

typedef struct {
    const rc_report_input *in;
    const rc_results *r;
} rc_report_ctx;

typedef enum { MEAN_WITH_LIMIT, MEAN_COMPARE, WEIGHTED } mission_plot;

/// Missions of a section: the named ones, or all (out has RC_TPL_MAX_LIST places).
int rc_section_missions(const rc_results *r, const rc_section *s, const rc_mission_result **out);

/* Each returns a new figure `name` of width w (points), or NULL. */
rc_figure *rc_fig_frf(const rc_report_ctx *c, const rc_section *s, const char *name, double w);
rc_figure *rc_fig_nyquist(const rc_report_ctx *c, const rc_section *s, const char *name, double w);
rc_figure *rc_fig_per_speed(const rc_report_ctx *c, const rc_section *s, const char *name, double w, bool psd);
rc_figure *rc_fig_road(const rc_report_ctx *c, const rc_section *s, const char *name, double w);
rc_figure *rc_fig_missions(const rc_report_ctx *c, const rc_section *s, const char *name, double w, mission_plot kind);
rc_figure *rc_fig_density(const rc_report_ctx *c, const rc_section *s, const char *name, double w);
/// The I0 maps of Fig. 12 (a sweep of the fast path); *st and why on failure.
rc_figure *rc_fig_sensitivity(const rc_report_ctx *c, const rc_section *s, const char *name, double w, char *why,
                              size_t nwhy, rc_status *st);

#endif
