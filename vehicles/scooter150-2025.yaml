# The reference scooter's parameter set of 2025 (before issue 10's refit),
# kept so that earlier results stay reproducible: `ridecomfort analyze
# vehicles/scooter150-2025.yaml ...` gives the numbers of that time (with
# the road convention of conventions.md since 2026-12-14: I0 266.7, 271.6,
# 290.7, 241.7 for the four paper missions; before the road correction the
# same vehicle gave 2.507 times these, 668.6 ... 606.0).
#
# Reference 150 cc scooter with a 75 kg rider: the vehicle of Cossalter, Doria,
# Garbin and Lot (2006), whose Table 1 (modes at 20 m/s) and Table 3 (index
# ratios between missions) this file reproduces.
#
# Coordinates: x forward from the rear contact point, z up from the road, in the
# design configuration (tyres just touching the road, suspensions fully extended).
# SI units throughout; angles in rad.
#
# Origin of the numbers. The paper gives only the suspension settings (Fig. 12)
# and its results. Everything else started from typical values of 125-150 cc
# scooters (masses, wheel sizes, rake, rider data) and was then adjusted, inside
# the ranges noted beside each value, by a Nelder-Mead fit of Table 1
# (frequencies and damping ratios of bounce, pitch, rear hop and front hop at
# 20 m/s) and of the Table 3 ratios of I0 and Q0 between missions, with trims
# required on 5-35 m/s. Values marked "fitted" came out of that fit, rounded.
name: Reference 150 cc scooter (2025 parameters)
geometry:
  wheelbase: 1.30          # m, typical of 150 cc scooters with 13-14 in wheels
  caster_angle: 0.52       # rad (30 deg), fitted in 0.40-0.52 (scooter rake 26-30 deg)
  fork_offset: 0.045       # m, typical; gives 0.12 m trail with the front radius below
  swingarm_pivot: [0.35, 0.45]   # m, engine-unit pivot under the floorboard, fitted
bodies:
  frame:                   # body, floorboard, tank, steering head, handlebar, fork stanchions
    mass: 70.0             # kg, fitted in 70-100 (108 kg scooter dry mass in all)
    center_of_mass: [0.593, 0.650]   # m, fitted
    pitch_inertia: 10.1    # kg m^2, fitted in 5-25
  rider:                   # 75 kg rider, rigidly attached as in the paper
    mass: 75.0
    center_of_mass: [0.522, 1.032]   # m, seated upright, fitted
    pitch_inertia: 10.0    # kg m^2, upright seated adult, about the rider's centre of mass
  swingarm:                # swinging engine unit: engine, CVT, rear brake
    mass: 20.1             # kg, fitted in 20-32
    center_of_mass: [0.096, 0.28]    # m, fitted (transmission case over the axle)
    pitch_inertia: 0.30    # kg m^2, fitted in 0.3-3
  fork:                    # fork sliders, front brake calliper and mudguard
    mass: 2.55             # kg, fitted in 2.5-5
    center_of_mass: [1.26, 0.30]
    pitch_inertia: 0.05    # kg m^2, small; the sliders translate with the frame's pitch
wheels:
  front: {radius: 0.28, mass: 8.03, spin_inertia: 0.22}  # 14 in rim, 100/80 tyre, disc; mass fitted in 5-9
  rear:  {radius: 0.26, mass: 7.01, spin_inertia: 0.24}  # 13 in rim, 120/70 tyre; mass fitted in 7-11
suspension:
  front:                   # telescopic fork, values along the steering axis
    stiffness: 17650       # N/m, the paper's reference setting (Fig. 12)
    damping: 750           # N s/m, the paper's reference (mean of bump and rebound)
    preload: 192           # N, fitted in 0-300
    stroke: 0.090          # m, typical scooter fork travel
    bumper_stiffness: 2.0e5
  rear:                    # spring strut and damper on separate lines
    stiffness: 16000       # N/m, the paper's reference setting (Fig. 12)
    damping: 1350          # N s/m, the paper's reference (mean of bump and rebound)
    preload: 141           # N, fitted in 0-600
    stroke: 0.080          # m, typical scooter rear travel
    bumper_stiffness: 2.0e5
    upper_mount: [-0.248, 0.568]       # m, spring on the frame, fitted
    lower_mount: [-0.100, 0.220]       # m, spring on the engine unit behind the axle, fitted
    damper_upper_mount: [-0.146, 0.750] # m, damper on the frame, fitted
    damper_lower_mount: [-0.024, 0.360] # m, damper on the engine unit, fitted
tyres:                     # radial stiffness fitted in 80-200 kN/m, damping in 0-300 N s/m
  front: {radial_stiffness: 123300, radial_damping: 300, slip_stiffness: 15000, rolling_resistance: 0.015}
  rear:  {radial_stiffness: 80050, radial_damping: 0, slip_stiffness: 18000, rolling_resistance: 0.015}
                           # slip stiffness about 17x the static load; rolling resistance of a road tyre
aerodynamics:
  drag_area: 0.55          # m^2, Cd*A of a scooter with upright rider (Cd 0.9, A 0.6 m^2)
  lift_area: 0.05          # m^2
  centre_of_pressure: [0.60, 0.90]
  air_density: 1.2         # kg/m^3, sea level at 20 C
drive:
  reaction: swingarm       # the engine unit carries the drive torque reaction
comfort_points:
  saddle:    {body: frame, position: [0.590, 0.733]}  # m, under the rider's buttocks, fitted
  handlebar: {body: frame, position: [1.05, 1.05]}
  footpeg:   {body: frame, position: [0.80, 0.30]}   # floorboard under the feet
