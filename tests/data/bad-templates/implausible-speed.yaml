# speeds outside the plausible range of a ride analysis (above 0.5 m/s, at most 100 m/s: mission.h)
frf_speed: 0.1
sections:
  - type: figure
    figure: correlated_frf
    speeds: [5, 20, 250]
  - type: figure
    figure: nyquist
    speed: 1e-9
