/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_TEMPLATE_H
#define RIDECOMFORT_TEMPLATE_H

#include <stdbool.h>
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

#define RC_TPL_MAX_SECTIONS 48
#define RC_TPL_MAX_LIST 16
#define RC_TPL_TEXT 1024
#define RC_TPL_MAX_SET 3          ///< swept parameters of a sweep figure
#define RC_TPL_SET_LEN 256        ///< characters of one, with its terminating 0
#define RC_TPL_MAX_SWEEP 10000    ///< designs of a sweep figure

typedef enum {
    RC_SEC_TITLE, RC_SEC_CONTENTS, RC_SEC_VEHICLE, RC_SEC_MODES, RC_SEC_FIGURE, RC_SEC_INDICES,
    RC_SEC_ADHESION, RC_SEC_METHOD, RC_SEC_TEXT, RC_SEC_ANIMATIONS,
    RC_SEC_TIME_DOMAIN  ///< simulated journeys on the very good and average roads (Fig. 11)
} rc_section_type;

typedef enum {
    RC_FIG_FRF, RC_FIG_NYQUIST, RC_FIG_CORRELATED_FRF, RC_FIG_ROAD_PSD, RC_FIG_ACCELERATION_PSD,
    RC_FIG_MISSION_PSD, RC_FIG_SPEED_DENSITY, RC_FIG_MISSION_COMPARISON, RC_FIG_WEIGHTED_PSD,
    RC_FIG_SENSITIVITY,
    RC_FIG_SWEEP,  ///< I0 over a parameter sweep (`set:`), through the design engine of `ridecomfort sweep`
    RC_FIG_COUNT
} rc_figure_kind;

/// One section of a report, in order. Text fields may hold placeholders:
/// {vehicle} {speed} {speeds} {missions} {mission} {frequency} {date} {tool} {road}.
typedef struct {
    rc_section_type type;     ///< kind of section
    rc_figure_kind figure;    ///< figure drawn, for a figure section
    char title[160];          ///< title (may hold placeholders)
    char text[RC_TPL_TEXT];     ///< introduction (markup)
    char caption[RC_TPL_TEXT];  ///< figure or table caption
    int n_speeds;             ///< entries of speeds; 0: the analysis' speeds
    double speeds[RC_TPL_MAX_LIST]; ///< m/s
    int n_missions;           ///< entries of missions
    char missions[RC_TPL_MAX_LIST][64]; ///< mission names; empty: all
    /// Hz
    ///@{
    double freq_lo, freq_hi;
    ///@}
    double nyquist_freq;        ///< Hz
    double speed;               ///< m/s (Nyquist)
    int grid;                   ///< sensitivity map points per axis
    int n_set;                  ///< swept parameters of a sweep figure (1 to RC_TPL_MAX_SET)
    char set[RC_TPL_MAX_SET][RC_TPL_SET_LEN]; ///< each "PATH=LO:HI:N" or "PATH=v1,v2,..." (rc_study_axis_parse)
    /// 1-based mark of each in the template file (rc_template.file), for diagnostics
    ///@{
    int set_line[RC_TPL_MAX_SET], set_col[RC_TPL_MAX_SET];
    ///@}
    bool new_page;            ///< start the section on a new page
} rc_section;

/// A report template: sections with their settings, default missions.
typedef struct {
    char file[1024];          ///< the template file as given, for diagnostics
    char title[160];          ///< title (may hold placeholders)
    bool letter;                ///< US Letter instead of A4
    char date[32];              ///< ISO date (YYYY-MM-DD) or empty
    int n_missions;           ///< entries of missions
    char missions[RC_TPL_MAX_LIST][1024]; ///< default mission files, resolved
    double frf_speed;           ///< m/s
    int n_sections;           ///< entries of sections
    rc_section sections[RC_TPL_MAX_SECTIONS]; ///< the sections, in order
} rc_template;

RC_API const char *rc_figure_kind_name(rc_figure_kind k);

RC_END_DECLS

#endif
