# The first refit of the reference 150 cc scooter (issue 10), kept unchanged so
# that results computed with it stay reproducible; vehicles/scooter150.yaml is
# the reproducible refit that starts from this set (README.md, "Reproduction
# of the paper"). Everything below is as it was shipped as scooter150.yaml.
#
# Reference 150 cc scooter with a 75 kg rider: the vehicle of Cossalter, Doria,
# Garbin and Lot (2006), refitted to the paper (issue 10).
#
# Coordinates: x forward from the rear contact point, z up from the road, in the
# design configuration (tyres just touching the road, suspensions fully extended).
# SI units throughout; angles in rad.
#
# Origin of the numbers. The paper gives the suspension settings (Fig. 12:
# 17650 / 16000 N/m, 750 / 1350 N s/m) and its results, not the vehicle. The
# values marked "fitted" come out of a documented fit, rounded to 4 digits:
# tests/fit/fit_scooter.c (FIG12_WEIGHT 0, the Fig. 12 trends left out), two
# stages from vehicles/scooter150-2025.yaml, 8000 and 3000 evaluations, with
# an earlier form of the |H_x,r| term (steepest fall of ln |H_x,r| on
# f_pitch - 0.5 .. + 1.5 Hz of at least 0.05, then 0.15 /Hz; the program now
# also asks for a rise before it). The fit is local: rerun today from the
# 2025 set (fit ... 11000 0 OUT1.yaml, then fit OUT1.yaml ... 4000 0) it ends
# in another minimum that misses the pitch damping (26 %). What is checked is
# this file: `fit_scooter check` and the test `paper-targets`.
# GSL Nelder-Mead over the 34 parameters below, each mapped into the range
# written beside it (with its source), against Table 1 (modes at 20 m/s),
# Fig. 2 (|H_z,f| peaks at 3.2 and 15.7 Hz, a |H_x,r| peak near the pitch
# frequency, |H| <= 800), Fig. 4 (|H*| <= 1400) and Table 3 (I0 and the
# mission ratios), with the road convention of conventions.md. The Fig. 12
# trends are not all met by this set: see README.md ("Reproduction of the
# paper") for what conflicts and by how much. The parameter set before the
# refit is vehicles/scooter150-2025.yaml.
name: Reference 150 cc scooter, first refit (2026)
geometry:
  wheelbase: 1.30          # m, typical of 150 cc scooters with 13-14 in wheels (not fitted)
  caster_angle: 0.492    # rad, fitted in 0.40-0.52 (scooter rake 23-30 deg, Cossalter, Motorcycle Dynamics, ch. 1)
  fork_offset: 0.05623     # m, fitted in 0.02-0.06 (trail 0.08-0.12 m with a 14 in wheel)
  swingarm_pivot: [0.253, 0.367]   # m, engine-unit pivot under the floorboard, fitted in x 0.25-0.45, z 0.30-0.50
bodies:
  frame:                   # body, floorboard, tank, steering head, handlebar, fork stanchions
    mass: 72.88            # kg, fitted in 60-100 (108-130 kg kerb mass less engine unit and wheels)
    center_of_mass: [0.649, 0.724]   # m, fitted in x 0.45-0.80, z 0.45-0.75
    pitch_inertia: 14.93     # kg m^2, fitted in 5-25 (m (0.3-0.5 m)^2)
  rider:                   # 75 kg rider, rigidly attached as in the paper
    mass: 75.0
    center_of_mass: [0.463, 0.904]   # m, seated upright: fitted at saddle + (-0.12..0.08, 0.22..0.34)
    pitch_inertia: 9.384    # kg m^2, fitted in 7-14 (seated adult, de Leva 1996 segment data)
  swingarm:                # swinging engine unit: engine, CVT, rear brake
    mass: 29.41            # kg, fitted in 20-32
    center_of_mass: [0.071, 0.350]   # m, fitted in x 0-0.25, z 0.22-0.35 (transmission case over the axle)
    pitch_inertia: 0.3058   # kg m^2, fitted in 0.3-3 (m (0.1-0.3 m)^2)
  fork:                    # fork sliders, front brake calliper and mudguard
    mass: 3.437             # kg, fitted in 2.5-5
    center_of_mass: [1.26, 0.30]
    pitch_inertia: 0.05    # kg m^2, small; the sliders translate with the frame's pitch
wheels:
  front: {radius: 0.28, mass: 7.78, spin_inertia: 0.22}  # 14 in rim, 100/80 tyre, disc; mass fitted in 5-9
  rear:  {radius: 0.26, mass: 9.545, spin_inertia: 0.24}  # 13 in rim, 120/70 tyre; mass fitted in 7-11
suspension:
  front:                   # telescopic fork, values along the steering axis
    stiffness: 17650       # N/m, the paper's reference setting (Fig. 12)
    damping: 750           # N s/m, the paper's reference (mean of bump and rebound)
    preload: 144           # N, fitted in 0-300
    stroke: 0.090          # m, typical scooter fork travel
    bumper_stiffness: 2.0e5
  rear:                    # spring strut and damper on separate lines
    stiffness: 16000       # N/m, the paper's reference setting (Fig. 12)
    damping: 1350          # N s/m, the paper's reference (mean of bump and rebound)
    preload: 26             # N, fitted in 0-600
    stroke: 0.080          # m, typical scooter rear travel
    bumper_stiffness: 2.0e5
    upper_mount: [-0.216, 0.472]       # m, spring on the frame, fitted in x -0.30-0.15, z 0.45-0.85
    lower_mount: [-0.148, 0.186]       # m, spring on the engine unit, fitted in x -0.15-0.10, z 0.15-0.40
    damper_upper_mount: [-0.043, 0.641] # m, damper on the frame, same ranges
    damper_lower_mount: [-0.052, 0.297] # m, damper on the engine unit, same ranges
tyres:                     # radial stiffness fitted in 80-200 kN/m (100/80-14 .. 120/70-13 at 2 bar), damping in 0-300 N s/m
  front: {radial_stiffness: 123500, radial_damping: 292, slip_stiffness: 15000, rolling_resistance: 0.015}
  rear:  {radial_stiffness: 95890, radial_damping: 196, slip_stiffness: 18000, rolling_resistance: 0.015}
                           # slip stiffness about 17x the static load; rolling resistance of a road tyre
aerodynamics:
  drag_area: 0.55          # m^2, Cd*A of a scooter with upright rider (Cd 0.9, A 0.6 m^2)
  lift_area: 0.05          # m^2
  centre_of_pressure: [0.60, 0.90]
  air_density: 1.2         # kg/m^3, sea level at 20 C
drive:
  reaction: swingarm       # the engine unit carries the drive torque reaction
comfort_points:
  saddle:    {body: frame, position: [0.501, 0.683]}  # m, under the rider's buttocks, fitted in x 0.50-0.85, z 0.65-0.82
  handlebar: {body: frame, position: [1.05, 1.05]}
  footpeg:   {body: frame, position: [0.80, 0.30]}   # floorboard under the feet
