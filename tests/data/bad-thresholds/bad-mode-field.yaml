modes.bounce.frequncy_hz: {min: 1}
