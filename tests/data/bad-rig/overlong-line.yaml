# an ID line of 600 characters: the reader keeps lines of at most 510 and
# must not drop the rest of a longer one silently
data: overlong-line.uff
wheelbase: 1.3
inputs:
  front: {node: 101, direction: Z}
  rear: {node: 102, direction: Z}
outputs:
  saddle_x: {node: 1, direction: X}
  saddle_z: {node: 1}
