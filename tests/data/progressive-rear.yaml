# The reference scooter (its first refit, kept unchanged: the tests on this file were
# designed on it) with a progressive rear spring (parameter-path tests).
extends: ../../vehicles/scooter150-refit1.yaml
name: progressive rear
suspension:
  rear:
    stiffness: null
    preload: null
    curve: [[0, 141], [0.04, 800], [0.08, 1700]]
