/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The vehicle schema walk over a loaded tree (vehicle files and parameter
 * overrides share it). */
#ifndef RC_INPUT_VEHICLE_SCHEMA_H
#define RC_INPUT_VEHICLE_SCHEMA_H

#include "ridecomfort/vehicle.h"
#include "yaml_tree.h"

/// Read and validate the merged tree of a vehicle file into *v; every
/// problem is an error in L (root's marks name the files, path the stem).
void rc_vehicle_walk(rc_loader *L, const rc_node *root, const char *path, rc_vehicle *v);

#endif
