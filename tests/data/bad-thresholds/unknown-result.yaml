I0: {max_increase_percent: 2}
adhesion_index.frnt: {max: 0.5}
