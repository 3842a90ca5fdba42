I0: {max_increase_percent: 2}
missions:
  urban:
    modes.bounce.damping_ratio: {min: 0.2}
