/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_H
#define RIDECOMFORT_H

#include "ridecomfort/status.h"
#include "ridecomfort/vehicle.h"
#include "ridecomfort/diag.h"
#include "ridecomfort/study.h"
#include "ridecomfort/config.h"
#include "ridecomfort/rig.h"
#include "ridecomfort/model.h"
#include "ridecomfort/trim.h"
#include "ridecomfort/linearize.h"
#include "ridecomfort/modes.h"

#endif
