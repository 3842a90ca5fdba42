# Hand-written rig test: channels of single-even.uff
data: single-even.uff
wheelbase: 1.3
inputs:
  front: {node: 101, direction: Z}
  rear: {node: 102, direction: Z}
outputs:
  saddle_x: {node: 1, direction: X}
  saddle_z: {node: 1}
