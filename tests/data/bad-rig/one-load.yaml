# front_tyre_load without rear_tyre_load
data: one-load.uff
wheelbase: 1.3
inputs:
  front: {node: 101, direction: Z}
  rear: {node: 102, direction: Z}
outputs:
  saddle_x: {node: 1, direction: X}
  saddle_z: {node: 1}
  front_tyre_load: {node: 201}
static_tyre_load: [700, 900]
