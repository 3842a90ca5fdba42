I0: {max_increase_percent: 2}
missions:
  motorway:
    I0: {max_increase_percent: 1}
