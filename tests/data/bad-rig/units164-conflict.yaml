# a units label that says otherwise than the dataset 164 and the record's exponents
data: units164-conflict.uff
wheelbase: 1.3
inputs:
  front: {node: 101}
  rear: {node: 102}
outputs:
  saddle_x: {node: 1, direction: X}
  saddle_z: {node: 1}
