# SPDX-License-Identifier: GPL-3.0-or-later
# A design study: the indices, then I0 over parameter sweeps drawn by the
# design engine of `ridecomfort sweep` (each `set:` item as `sweep --set`
# takes it: PATH=LO:HI:N or PATH=v1,v2,...; any numeric key of the vehicle
# file; one parameter: I0 of every mission against it; two: the first
# mission's I0 map; three: small multiples over the third; the reference
# design marked).
title: Ride comfort design study
paper: A4
missions:
  - ../vehicles/missions/main-road.yaml
  - ../vehicles/missions/urban.yaml
sections:
  - type: indices
    title: Comfort indices of {vehicle}
    caption: Missions and comfort indices of the reference design.
  - type: figure
    figure: sweep
    title: Rear damping
    caption: >-
      Comfort index I<sub>0</sub> of the missions {missions} against the rear
      damping coefficient, every other key at its value in the vehicle file.
    set:
      - suspension.rear.damping=700:2100:15
  - type: figure
    figure: sweep
    title: Front and rear damping
    caption: >-
      Comfort index I<sub>0</sub> of the {mission} mission against the front
      and rear damping coefficients (the paper's Fig. 12a for this vehicle),
      the reference design marked.
    missions: [main-road]
    set:
      - suspension.front.damping=450:1050:9
      - suspension.rear.damping=900:1800:9
