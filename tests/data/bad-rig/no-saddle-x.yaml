# saddle_x is not mapped; a misspelt key and an unknown ordinate form
data: no-saddle-x.uff
wheelbase: 1.3
ordinate: polar
speeed: 3
inputs:
  front: {node: 101}
  rear: {node: 102}
outputs:
  saddle_z: {node: 1}
  handlebar_y: {node: 2}
