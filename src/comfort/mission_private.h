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

#endif
