# Test vehicle that reduces to the classic 2-DOF bounce-pitch model:
# vertical fork through the axle, vertical shock at the rear axle with the
# swingarm pivot at axle height, sprung centre of mass at axle height (no
# geometric stiffness from preload), near-massless unsprung parts, no damping,
# no longitudinal tyre force, no aerodynamics.
name: two-dof
geometry:
  wheelbase: [1.4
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
  front: {stiffness: 1.0e5, preload: 0, damping: 0, stroke: 0.2}
  rear: {stiffness: 1.2e5, preload: 0, damping: 0, stroke: 0.2,
         upper_mount: [0, 0.8], lower_mount: [0, 0.3]}
tyres:
  front: {radial_stiffness: 1.0e6, slip_stiffness: 0}
  rear: {radial_stiffness: 1.0e6, slip_stiffness: 0}
comfort_points:
  saddle: {body: frame, position: [0.6, 0.8]}
