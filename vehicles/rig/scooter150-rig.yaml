# Shipped example rig test (regenerate: build/tests/rig/rig_synth vehicles/rig/prototype.yaml vehicles/rig/scooter150-rig --seed 2026 --fmin 0.2 --fmax 25 --df 0.1)
# Synthetic rig test written by tests/rig/rig_synth from prototype.yaml:
# its model FRFs at 20 m/s, 0.2-25 Hz, with the random error of 40 averages.
data: scooter150-rig.uff
wheelbase: 1.298347   # m, between the pads (the trim wheelbase)
speed: 20   # m/s, the pads roll the wheels at this surface speed
static_tyre_load: [658.006, 1234.593]   # N, front, rear (load cells at rest)
inputs:
  front: {node: 101, direction: Z}
  rear: {node: 102, direction: Z}
outputs:
  saddle_x: {node: 1, direction: X}
  saddle_z: {node: 1, direction: Z}
  handlebar_x: {node: 2, direction: X}
  handlebar_z: {node: 2, direction: Z}
  footpeg_x: {node: 3, direction: X}
  footpeg_z: {node: 3, direction: Z}
  front_tyre_load: {node: 201}
  rear_tyre_load: {node: 202}
