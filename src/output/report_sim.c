/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "report_sim.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ridecomfort/ride.h"
#include "sim_figures.h"
#include "text.h"

#define N_ROADS 2

struct rc_time_domain {
    char mission[64];
    rc_ride_result *run[N_ROADS];
    rc_figure *fig[4];   /* Fig. 11, two excerpts, speed histogram */
    double height[4];
};

static const char *const roads[N_ROADS] = { "very_good", "average" };

void rc_time_domain_destroy(rc_time_domain *td)
{
    if (!td) return;
    for (int k = 0; k < N_ROADS; k++) rc_ride_result_destroy(td->run[k]);
    for (int k = 0; k < 4; k++) rc_figure_destroy(td->fig[k]);
    free(td);
}

rc_status rc_time_domain_create(const rc_model *m, const rc_mission *mission, double w, const char *date,
                                rc_time_domain **out, char *why, size_t n)
{
    *out = NULL;
    rc_time_domain *td = calloc(1, sizeof *td);
    if (!td) return RC_ERR_NOMEM;
    snprintf(td->mission, sizeof td->mission, "%s", mission->name);
    rc_status st = RC_OK;
    for (int k = 0; k < N_ROADS && st == RC_OK; k++) {
        rc_mission ms = *mission;
        rc_road_from_class(roads[k], &ms.road);
        rc_ride_options o = rc_ride_defaults();
        st = rc_ride(m, &ms, &o, &td->run[k], why, n);
    }
    if (st != RC_OK) { rc_time_domain_destroy(td); return st; }
    const char *labels[N_ROADS] = { "very good road", "average road" };
    const rc_ride_result *runs[N_ROADS] = { td->run[0], td->run[1] };
    double t0 = td->run[1]->first / td->run[1]->sim->sample_rate;
    td->fig[0] = rc_simfig_psd("sim11-linear-vs-nonlinear-psd", w, N_ROADS, runs, labels);
    td->fig[1] = rc_simfig_history("sim-history-very-good", w, td->run[0], t0 + 25, t0 + 30);
    td->fig[2] = rc_simfig_history("sim-history-average", w, td->run[1], t0 + 25, t0 + 30);
    td->fig[3] = rc_simfig_speed("sim-speed-histogram", w, td->run[1]);
    const double h[4] = { 250, 330, 330, 200 };
    char iso[40];
    snprintf(iso, sizeof iso, "%sT00:00:00Z", date);
    for (int k = 0; k < 4; k++) {
        if (!td->fig[k]) { rc_time_domain_destroy(td); return RC_ERR_NOMEM; }
        rc_figure_set_date(td->fig[k], iso);
        td->height[k] = h[k];
    }
    *out = td;
    return RC_OK;
}

void rc_time_domain_render(rc_layout *L, const rc_time_domain *td, const char *caption)
{
    static const char *const head[] = { "Road", "I time / frequency [m/s<sup>2</sup>]", "VDV time / est.",
                                        "front tyre off road", "adhesion front time / freq.", "peak travel f / r [mm]" };
    static const double frac[] = { 0.14, 0.2, 0.15, 0.14, 0.19, 0.18 };
    rc_layout_row cells[N_ROADS];
    for (int k = 0; k < N_ROADS; k++) {
        const rc_ride_result *r = td->run[k];
        snprintf(cells[k][0], RC_LAYOUT_CELL, "%s", k ? "average" : "very good");
        snprintf(cells[k][1], RC_LAYOUT_CELL, "%.3g / %.3g", r->I_time, r->I_frequency);
        snprintf(cells[k][2], RC_LAYOUT_CELL, "%.3g / %.3g", r->vdv_time, r->vdv_estimated);
        snprintf(cells[k][3], RC_LAYOUT_CELL, "%.1f %%", 100 * r->off_road[0]);
        snprintf(cells[k][4], RC_LAYOUT_CELL, "%.2f / %.2f", r->adhesion_time[0],
                 r->fd ? r->fd->missions[0].adhesion[0] : 0.0);
        snprintf(cells[k][5], RC_LAYOUT_CELL, "%.0f / %.0f", 1e3 * r->travel_max[0], 1e3 * r->travel_max[1]);
    }
    char m[160], cap[1200];
    rc_text_escape(td->mission, m, sizeof m);
    snprintf(cap, sizeof cap, "Time-domain simulation of the %s mission, 60 s, seed 1: ISO 2631-1 time-domain "
             "filters against the frequency-domain method.", m);
    rc_layout_table(L, 6, head, N_ROADS, cells, frac, "lrrrrr", cap);
    if (caption && caption[0]) snprintf(cap, sizeof cap, "%s", caption);
    else snprintf(cap, sizeof cap, "Mean PSD of the saddle accelerations over the %s mission: linear (frequency "
                  "domain, dashed) against non-linear (Welch of the simulation, 4 s Hann segments, solid), very good "
                  "and average roads; the paper's Fig. 11. Below 2 Hz the horizontal non-linear curves also hold the "
                  "speed sweep's own surge acceleration, carried up from below 1 Hz by the window's leakage (the "
                  "linear method assumes a constant speed).", m);
    rc_layout_figure(L, td->fig[0], td->height[0], cap);
    rc_layout_figure(L, td->fig[1], td->height[1], "Five seconds of the journey on the very good road.");
    rc_layout_figure(L, td->fig[2], td->height[2], "The same five seconds on the average road: the front tyre "
                     "leaves the road (load 0).");
    rc_layout_figure(L, td->fig[3], td->height[3], "Time spent at each speed against the mission density "
                     "(average road; 2 m/s<sup>2</sup> acceleration bound).");
}

int rc_time_domain_write(const rc_time_domain *td, const char *dir, double dpi)
{
    for (int k = 0; k < 4; k++)
        if (rc_figure_write(td->fig[k], dir, dpi)) return -1;
    return 0;
}
