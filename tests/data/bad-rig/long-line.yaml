# record 7 declares 32 points (64 values), record 12 holds one line of 70
# values: a reader that stops at 64 fields a line would accept it
data: long-line.uff
wheelbase: 1.3
inputs:
  front: {node: 101}
  rear: {node: 102}
outputs:
  saddle_x: {node: 1, direction: X}
  saddle_z: {node: 1}
