# A best compromise of the fit with the Fig. 12 trends in the objective (weight 1),
# kept to document the conflict (README.md, "Reproduction of the paper"); not a
# reference vehicle. Measure it: build/tests/fit/fit_scooter check THIS_FILE . --trends=----
name: Fit compromise, Fig. 12 weight 1
geometry:
  wheelbase: 1.3
  caster_angle: 0.4526
  fork_offset: 0.02
  swingarm_pivot:
  - 0.3349
  - 0.3006
bodies:
  frame:
    mass: 63.52
    center_of_mass:
    - 0.5798
    - 0.737
    pitch_inertia: 9.424
  rider:
    mass: 75.0
    center_of_mass:
    - 0.5799
    - 0.8818
    pitch_inertia: 7.458
  swingarm:
    mass: 31.99
    center_of_mass:
    - 0.1172
    - 0.332
    pitch_inertia: 0.3001
  fork:
    mass: 3.644
    center_of_mass:
    - 1.26
    - 0.3
    pitch_inertia: 0.05
wheels:
  front:
    radius: 0.28
    mass: 7.408
    spin_inertia: 0.22
  rear:
    radius: 0.26
    mass: 10.95
    spin_inertia: 0.24
suspension:
  front:
    stiffness: 17650
    damping: 750
    preload: 10.2
    stroke: 0.09
    bumper_stiffness: 2.0e5
  rear:
    stiffness: 16000
    damping: 1350
    preload: 5.378
    stroke: 0.08
    bumper_stiffness: 2.0e5
    upper_mount:
    - -0.2093
    - 0.4843
    lower_mount:
    - -0.1496
    - 0.1504
    damper_upper_mount:
    - 0.0775
    - 0.6564
    damper_lower_mount:
    - -0.07501
    - 0.2327
tyres:
  front:
    radial_stiffness: 117400.0
    radial_damping: 297.9
    slip_stiffness: 15000
    rolling_resistance: 0.015
  rear:
    radial_stiffness: 80470.0
    radial_damping: 0.0008763
    slip_stiffness: 18000
    rolling_resistance: 0.015
aerodynamics:
  drag_area: 0.55
  lift_area: 0.05
  centre_of_pressure:
  - 0.6
  - 0.9
  air_density: 1.2
drive:
  reaction: swingarm
comfort_points:
  saddle:
    body: frame
    position:
    - 0.6094
    - 0.6539
  handlebar:
    body: frame
    position:
    - 1.05
    - 1.05
  footpeg:
    body: frame
    position:
    - 0.8
    - 0.3
