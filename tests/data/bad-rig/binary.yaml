# a binary dataset 58b
data: binary.uff
wheelbase: 1.3
inputs:
  front: {node: 101}
  rear: {node: 102}
outputs:
  saddle_x: {node: 1, direction: X}
  saddle_z: {node: 1}
