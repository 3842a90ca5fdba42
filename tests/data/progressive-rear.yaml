# The reference scooter with a progressive rear spring (parameter-path tests).
extends: ../../vehicles/scooter150.yaml
name: progressive rear
suspension:
  rear:
    stiffness: null
    preload: null
    curve: [[0, 141], [0.04, 800], [0.08, 1700]]
