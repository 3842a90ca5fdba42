point_weighted_rms.pillion_z: {max: 3}
