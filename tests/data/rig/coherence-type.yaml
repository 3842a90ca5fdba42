# the coherence of saddle_z to the rear pad written as function type 9
data: coherence-type.uff
wheelbase: 1.3
inputs:
  front: {node: 101, direction: Z}
  rear: {node: 102, direction: Z}
outputs:
  saddle_x: {node: 1, direction: X}
  saddle_z: {node: 1}
coherence_type: 9
