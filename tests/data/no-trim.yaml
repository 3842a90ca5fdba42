# The reference scooter with a fork preload above the front load: the fork
# rests on its top-out stop, which is reported as "no trim".
extends: ../../vehicles/scooter150.yaml
suspension:
  front:
    preload: 5000
