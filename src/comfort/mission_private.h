/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Mission weights in parts, for the study engine's set-up on several
 * threads (study.c): rc_mission_weights_create is alloc, then fill of
 * every frequency. */
#ifndef RC_COMFORT_MISSION_PRIVATE_H
#define RC_COMFORT_MISSION_PRIVATE_H

#include "ridecomfort/mission.h"

/* The weights of m on grid about wheelbase (m), none computed yet. */
rc_status rc_mission_weights_alloc(const rc_mission *m, rc_grid grid, double wheelbase, rc_mission_weights **out);

/* The weights at the grid's frequencies i0 <= i < i1: the same bits as
 * rc_mission_weights_create's for any split; ranges that do not overlap
 * may be filled at the same time on different threads. */
rc_status rc_mission_weights_fill(rc_mission_weights *mw, int i0, int i1);

/* rc_mission_weights_fill of each of n series (1..RC_MAX_FILL_SERIES), the
 * same bits: series about the same wheelbase whose missions have the same
 * speed range, grading and road share the road PSD and phases at their
 * (then the same) speed nodes. Errors: RC_ERR_NOMEM, RC_ERR_INPUT (n). */
#define RC_MAX_FILL_SERIES 16
rc_status rc_mission_weights_fill_all(rc_mission_weights *const *mw, int n, int i0, int i1);

/* mw's mission's weights at wheelbase p: what rc_mission_weights_create
 * about p then _eval at p give, bit for bit, from the zeroth moments
 * alone. The nodes and road terms of each frequency are kept in mw for
 * later calls with the same node plan; safe to call from several threads
 * at once while nothing else changes mw. Errors: RC_ERR_NOMEM. */
rc_status rc_mission_weights_exact(const rc_mission_weights *mw, double p, double *wa, double _Complex *w);

/* rc_mission_weights_eval at a wheelbase p it covers (rc_mission_weights_covers),
 * w in planes: the real parts w[0..n-1], the imaginary w[n..2n-1]; the same bits. */
void rc_mission_weights_eval_planes(const rc_mission_weights *mw, double p, double *wa, double *w);

/* How far (m) from its own wheelbase rc_mission_weights_covers the series:
 * 2 pi f_max |dp| / v_min up to the series' range. */
double rc_mission_weights_reach(const rc_mission_weights *mw);

#endif
