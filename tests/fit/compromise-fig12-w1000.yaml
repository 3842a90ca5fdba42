# A best compromise of the fit with the Fig. 12 trends in the objective (weight 1000),
# kept to document the conflict (README.md, "Reproduction of the paper"); not a
# reference vehicle: its spring (0.20 m) and damper (0.48 m) lines are outside the
# plausible 0.25-0.45 m. Measure it: build/tests/fit/fit_scooter check THIS_FILE . --trends=----
name: Fit compromise, Fig. 12 weight 1000
geometry:
  wheelbase: 1.3
  caster_angle: 0.4208
  fork_offset: 0.05828
  swingarm_pivot:
  - 0.3204
  - 0.3383
bodies:
  frame:
    mass: 67.51
    center_of_mass:
    - 0.4713
    - 0.5885
    pitch_inertia: 5.841
  rider:
    mass: 75.0
    center_of_mass:
    - 0.738
    - 1.001
    pitch_inertia: 10.34
  swingarm:
    mass: 31.86
    center_of_mass:
    - 0.2029
    - 0.3499
    pitch_inertia: 0.3013
  fork:
    mass: 2.702
    center_of_mass:
    - 1.26
    - 0.3
    pitch_inertia: 0.05
wheels:
  front:
    radius: 0.28
    mass: 5.065
    spin_inertia: 0.22
  rear:
    radius: 0.26
    mass: 8.272
    spin_inertia: 0.24
suspension:
  front:
    stiffness: 17650
    damping: 750
    preload: 259.0
    stroke: 0.09
    bumper_stiffness: 2.0e5
  rear:
    stiffness: 16000
    damping: 1350
    preload: 1.527
    stroke: 0.08
    bumper_stiffness: 2.0e5
    upper_mount:
    - -0.2099
    - 0.4561
    lower_mount:
    - -0.1409
    - 0.267
    damper_upper_mount:
    - 0.1491
    - 0.7995
    damper_lower_mount:
    - -0.05993
    - 0.3633
tyres:
  front:
    radial_stiffness: 84320.0
    radial_damping: 137.6
    slip_stiffness: 15000
    rolling_resistance: 0.015
  rear:
    radial_stiffness: 98550.0
    radial_damping: 12.9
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
    - 0.8497
    - 0.6747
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
