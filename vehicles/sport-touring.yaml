# Sport-touring motorcycle with rider: 17 in wheels, telescopic fork, rear
# monoshock (coil-over, modelled on its own line from frame to swingarm; the
# rocker linkage is folded into the shock mounts), chain drive (torque
# reaction on the frame). Values typical of 800-1000 cc sport-tourers
# (Cossalter, Motorcycle Dynamics, 2006, ch. 1 and 8, for geometry and masses;
# manufacturers' data for spring rates); not fitted to any measurement.
name: Sport-touring 900
geometry:
  wheelbase: 1.46          # m
  caster_angle: 0.436      # rad (25 deg)
  fork_offset: 0.032       # m, trail about 0.10 m
  swingarm_pivot: [0.58, 0.42]
bodies:
  frame:                   # frame, engine, tank, fairing, handlebar, fork stanchions
    mass: 170.0
    center_of_mass: [0.72, 0.55]
    pitch_inertia: 30.0
  rider:
    mass: 80.0
    center_of_mass: [0.55, 1.05]
    pitch_inertia: 8.0
  swingarm:                # aluminium swingarm
    mass: 10.0
    center_of_mass: [0.30, 0.38]
    pitch_inertia: 0.5
  fork:                    # sliders, callipers, mudguard
    mass: 6.0
    center_of_mass: [1.44, 0.32]
    pitch_inertia: 0.1
wheels:
  front: {radius: 0.30, mass: 11.0, spin_inertia: 0.50}  # 120/70 ZR17
  rear:  {radius: 0.315, mass: 15.0, spin_inertia: 0.80} # 180/55 ZR17
suspension:
  front:                   # both fork legs together, along the steering axis
    stiffness: 18000       # N/m (2 x 9 N/mm)
    damping: 1200          # N s/m
    preload: 400           # N
    stroke: 0.120          # m
  rear:                    # monoshock along its line, motion ratio about 0.55
    stiffness: 95000       # N/m
    damping: 4500          # N s/m
    preload: 2500          # N
    stroke: 0.060          # m of shock travel
    upper_mount: [0.42, 0.66]
    lower_mount: [0.34, 0.36]
tyres:
  front: {radial_stiffness: 160000, radial_damping: 150, slip_stiffness: 25000, rolling_resistance: 0.012}
  rear:  {radial_stiffness: 190000, radial_damping: 150, slip_stiffness: 30000, rolling_resistance: 0.012}
aerodynamics:
  drag_area: 0.45          # m^2, faired tourer with crouched rider
  lift_area: 0.05
  centre_of_pressure: [0.70, 0.85]
drive:
  reaction: frame          # chain drive: gearbox sprocket on the frame
comfort_points:
  saddle:    {body: frame, position: [0.55, 0.83]}
  passenger: {body: frame, position: [0.30, 0.88]}
  handlebar: {body: frame, position: [1.10, 1.00]}
  footpeg:   {body: frame, position: [0.55, 0.35]}
