# A best compromise of the fit with the Fig. 12 trends in the objective (weight 10),
# kept to document the conflict (README.md, "Reproduction of the paper"); not a
# reference vehicle. Measure it: build/tests/fit/fit_scooter check THIS_FILE . --trends=----
name: Fit compromise, Fig. 12 weight 10
geometry:
  wheelbase: 1.3
  caster_angle: 0.4191
  fork_offset: 0.05953
  swingarm_pivot:
  - 0.4194
  - 0.3215
bodies:
  frame:
    mass: 60.0
    center_of_mass:
    - 0.5443
    - 0.6473
    pitch_inertia: 10.5
  rider:
    mass: 75.0
    center_of_mass:
    - 0.6814
    - 0.9227
    pitch_inertia: 12.05
  swingarm:
    mass: 31.9
    center_of_mass:
    - 0.1277
    - 0.3491
    pitch_inertia: 0.3123
  fork:
    mass: 2.979
    center_of_mass:
    - 1.26
    - 0.3
    pitch_inertia: 0.05
wheels:
  front:
    radius: 0.28
    mass: 7.578
    spin_inertia: 0.22
  rear:
    radius: 0.26
    mass: 8.362
    spin_inertia: 0.24
suspension:
  front:
    stiffness: 17650
    damping: 750
    preload: 169.6
    stroke: 0.09
    bumper_stiffness: 2.0e5
  rear:
    stiffness: 16000
    damping: 1350
    preload: 19.85
    stroke: 0.08
    bumper_stiffness: 2.0e5
    upper_mount:
    - -0.1863
    - 0.45
    lower_mount:
    - -0.1496
    - 0.1891
    damper_upper_mount:
    - 0.04512
    - 0.7569
    damper_lower_mount:
    - -0.04336
    - 0.3436
tyres:
  front:
    radial_stiffness: 105100.0
    radial_damping: 262.0
    slip_stiffness: 15000
    rolling_resistance: 0.015
  rear:
    radial_stiffness: 88590.0
    radial_damping: 33.02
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
    - 0.7501
    - 0.6514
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
