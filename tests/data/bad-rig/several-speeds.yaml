# a rig rolled at several speeds in one description: one speed per test
data: ../rig/single-even.uff
wheelbase: 1.3
speed: [10, 20]
inputs:
  front: {node: 101, direction: Z}
  rear: {node: 102, direction: Z}
outputs:
  saddle_x: {node: 1, direction: X}
  saddle_z: {node: 1}
