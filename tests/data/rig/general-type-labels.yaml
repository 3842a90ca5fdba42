# numerator and denominator of unknown (0) and general (1) type, read from their labels (mm/s^2 over m)
data: general-type-labels.uff
wheelbase: 1.3
inputs:
  front: {node: 101, direction: Z}
  rear: {node: 102, direction: Z}
outputs:
  saddle_x: {node: 1, direction: X}
  saddle_z: {node: 1}
