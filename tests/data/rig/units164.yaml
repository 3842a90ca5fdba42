# a dataset 164 in feet and pounds force: ordinates converted by its factors and each record's exponents,
# or by the record's label where its exponents are 0 (see test_units164 in tests/test_rig.c)
data: units164.uff
wheelbase: 1.3
inputs:
  front: {node: 101, direction: Z}
  rear: {node: 102, direction: Z}
outputs:
  saddle_x: {node: 1, direction: X}
  saddle_z: {node: 1}
  front_tyre_load: {node: 201}
  rear_tyre_load: {node: 202}
