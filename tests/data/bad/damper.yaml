# Non-linear damper keys: a bump slope without its rebound one, a high-speed slope
# without a knee, damping beside the pair that is not their mean, a zero smoothing velocity.
name: two-dof
geometry:
  wheelbase: 1.4
  caster_angle: 0
  fork_offset: 0
  swingarm_pivot: [1.0, 0.3]
bodies:
  frame: {mass: 200, center_of_mass: [0.6, 0.3], pitch_inertia: 40}
  rider: {mass: 0, center_of_mass: [0.6, 0.3], pitch_inertia: 0}
  swingarm: {mass: 0.01, center_of_mass: [0.5, 0.3], pitch_inertia: 0}
  fork: {mass: 0.01, center_of_mass: [1.4, 0.3], pitch_inertia: 0}
wheels:
  front: {radius: 0.3, mass: 0.01, spin_inertia: 1.0e-4}
  rear: {radius: 0.3, mass: 0.01, spin_inertia: 1.0e-4}
suspension:
  front: {stiffness: 1.0e5, preload: 0, bump_damping: 300, stroke: 0.2, bump_damping_high: 100}
  rear: {stiffness: 1.2e5, preload: 0, damping: 700, bump_damping: 400, rebound_damping: 800, friction_velocity: 0, stroke: 0.2,
         upper_mount: [0, 0.8], lower_mount: [0, 0.3]}
tyres:
  front: {radial_stiffness: 1.0e6, slip_stiffness: 0}
  rear: {radial_stiffness: 1.0e6, slip_stiffness: 0}
comfort_points:
  saddle: {body: frame, position: [0.6, 0.8]}
