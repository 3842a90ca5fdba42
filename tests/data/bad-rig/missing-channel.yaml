# saddle_z mapped to a node the file does not have
data: missing-channel.uff
wheelbase: 1.3
inputs:
  front: {node: 101}
  rear: {node: 102}
outputs:
  saddle_x: {node: 1, direction: X}
  saddle_z: {node: 7}
