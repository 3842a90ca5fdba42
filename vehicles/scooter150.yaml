# Reference 150 cc scooter with a 75 kg rider (the vehicle of Cossalter et al. 2006).
# Coordinates: x forward from the rear contact point, z up from the road, in the
# design configuration (tyres just touching the road, suspensions fully extended).
# SI units; angles in rad.
name: Reference 150 cc scooter
geometry:
  wheelbase: 1.30          # m, typical of 150 cc scooters with 13-14 in wheels
  caster_angle: 0.471      # rad (27 deg), typical scooter rake
  fork_offset: 0.045       # m, gives about 0.09 m trail with the front radius below
  swingarm_pivot: [0.42, 0.32]   # m, engine-unit pivot under the floorboard
bodies:
  frame:                   # body, floorboard, tank, steering head, handlebar, fork stanchions
    mass: 80.0
    center_of_mass: [0.62, 0.50]
    pitch_inertia: 12.0
  rider:                   # 75 kg rider (ISO 2631 50th-percentile adult), rigidly attached
    mass: 75.0
    center_of_mass: [0.45, 1.00]
    pitch_inertia: 6.0
  swingarm:                # swinging engine unit: engine, CVT, rear brake
    mass: 26.0
    center_of_mass: [0.22, 0.28]
    pitch_inertia: 1.2
  fork:                    # fork sliders, front brake calliper and mudguard
    mass: 3.5
    center_of_mass: [1.26, 0.30]
    pitch_inertia: 0.05
wheels:
  front: {radius: 0.28, mass: 7.0, spin_inertia: 0.22}   # 14 in rim with 100/80 tyre
  rear:  {radius: 0.26, mass: 8.0, spin_inertia: 0.24}   # 13 in rim with 120/70 tyre
suspension:
  front:                   # telescopic fork, values along the steering axis
    stiffness: 17650       # N/m, paper's reference setting (Fig. 12)
    damping: 750           # N s/m, paper's reference (mean of bump and rebound)
    preload: 350           # N
    stroke: 0.090          # m
    bumper_stiffness: 2.0e5
  rear:                    # single shock, values along its axis
    stiffness: 16000       # N/m, paper's reference setting (Fig. 12)
    damping: 1350          # N s/m, paper's reference (mean of bump and rebound)
    preload: 700           # N
    stroke: 0.080          # m
    bumper_stiffness: 2.0e5
    upper_mount: [-0.12, 0.63]   # m, on the frame
    lower_mount: [-0.06, 0.30]   # m, on the engine unit behind the axle
tyres:
  front: {radial_stiffness: 95000, radial_damping: 100, slip_stiffness: 15000, rolling_resistance: 0.015}
  rear:  {radial_stiffness: 110000, radial_damping: 100, slip_stiffness: 18000, rolling_resistance: 0.015}
aerodynamics:
  drag_area: 0.55          # m^2, Cd*A of scooter with upright rider
  lift_area: 0.05          # m^2
  centre_of_pressure: [0.60, 0.90]
  air_density: 1.2
drive:
  reaction: swingarm       # the engine unit carries the drive torque reaction
comfort_points:
  saddle:    {body: frame, position: [0.45, 0.78]}
  handlebar: {body: frame, position: [1.05, 1.05]}
  footpeg:   {body: frame, position: [0.75, 0.30]}
