I0: {max_increse_percent: 2}
