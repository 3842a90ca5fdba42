/* SPDX-License-Identifier: GPL-3.0-or-later */
/// @file
/// The whole public API of libridecomfort: every public header, and the
/// library version (RC_VERSION_STRING, RC_VERSION_MAJOR, RC_VERSION_MINOR,
/// RC_VERSION_PATCH).
#ifndef RIDECOMFORT_H
#define RIDECOMFORT_H

#include "ridecomfort/version.h"
#include "ridecomfort/api.h"
#include "ridecomfort/status.h"
#include "ridecomfort/vec.h"
#include "ridecomfort/vehicle.h"
#include "ridecomfort/diag.h"
#include "ridecomfort/mission.h"
#include "ridecomfort/template.h"
#include "ridecomfort/study.h"
#include "ridecomfort/config.h"
#include "ridecomfort/rig.h"
#include "ridecomfort/model.h"
#include "ridecomfort/trim.h"
#include "ridecomfort/linearize.h"
#include "ridecomfort/modes.h"
#include "ridecomfort/frf.h"
#include "ridecomfort/forced.h"
#include "ridecomfort/road.h"
#include "ridecomfort/weighting.h"
#include "ridecomfort/comfort.h"
#include "ridecomfort/analysis.h"
#include "ridecomfort/report.h"
#include "ridecomfort/anim.h"
#include "ridecomfort/optimize.h"
#include "ridecomfort/fit.h"
#include "ridecomfort/ride.h"
#include "ridecomfort/road_synth.h"
#include "ridecomfort/simulate.h"
#include "ridecomfort/compare.h"

#endif
