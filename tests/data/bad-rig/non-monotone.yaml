# uneven abscissa 0.5, 1, 0.9 Hz
data: non-monotone.uff
wheelbase: 1.3
inputs:
  front: {node: 101}
  rear: {node: 102}
outputs:
  saddle_x: {node: 1, direction: X}
  saddle_z: {node: 1}
