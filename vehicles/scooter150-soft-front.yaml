# Variant of the reference scooter with a softer fork spring (Fig. 12b of the
# paper suggests lowering the front stiffness improves comfort).
extends: scooter150.yaml
name: Reference 150 cc scooter, soft fork
suspension:
  front:
    stiffness: 14000       # N/m, instead of 17650
