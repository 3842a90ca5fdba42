# Hand-written rig test: magnitude and phase (degrees) in the complex pairs
data: magphase-transmissibility.uff
ordinate: magnitude_phase
wheelbase: 1.3
speed: 0
inputs:
  front: {node: 101}
  rear: {node: 102}
outputs:
  saddle_z: {node: 1, direction: Z}
  saddle_x: {node: 1, direction: X}
