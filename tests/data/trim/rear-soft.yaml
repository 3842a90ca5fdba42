# a rear spring too soft for its load (static sag beyond the 0.08 m stroke)
extends: ../../../vehicles/scooter150.yaml
suspension:
  rear:
    stiffness: 1600
