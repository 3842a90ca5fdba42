# issue 9: a speed range down to 0.1 m/s (below RC_MIN_SPEED_MPS)
speed: {distribution: uniform, min: 0.1, max: 30}
road: {class: average}
