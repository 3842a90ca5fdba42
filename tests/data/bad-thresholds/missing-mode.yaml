I0: {max_increase_percent: 2}
modes.wobble.frequency_hz: {min: 1}
