# The "prototype" behind the synthetic rig tests of tests/rig.sh: the
# reference scooter with its four suspension settings moved by 8-14 %. Only
# rig_synth and the final comparison read this file; `fit` sees the UFF file
# and the reference scooter.
extends: ../../../vehicles/scooter150.yaml
name: Reference 150 cc scooter, perturbed (rig test prototype)
suspension:
  front:
    stiffness: 15400       # N/m (reference 17650, -12.7 %)
    damping: 850           # N s/m (reference 750, +13.3 %)
  rear:
    stiffness: 17500       # N/m (reference 16000, +9.4 %)
    damping: 1240          # N s/m (reference 1350, -8.1 %)
