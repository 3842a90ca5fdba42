# frequencies beyond what a ride analysis can mean (at most 100 Hz: mission.h)
sections:
  - type: figure
    figure: frf
    frequency: [0, 1e4]
  - type: figure
    figure: nyquist
    nyquist_frequency: 500
