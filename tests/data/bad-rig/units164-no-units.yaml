# a non-SI dataset 164 and a numerator with neither units label nor exponents
data: units164-no-units.uff
wheelbase: 1.3
inputs:
  front: {node: 101}
  rear: {node: 102}
outputs:
  saddle_x: {node: 1, direction: X}
  saddle_z: {node: 1}
