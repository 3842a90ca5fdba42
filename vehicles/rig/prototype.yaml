# A "prototype" of the reference scooter whose rig test is shipped beside it
# (scooter150-rig.uff, written by tests/rig/rig_synth): the four suspension
# settings differ from the reference's as a built vehicle's might. The README's
# worked example fits the reference scooter to the rig test and finds them.
extends: ../scooter150.yaml
name: Scooter prototype on the rig
suspension:
  front:
    stiffness: 19000       # N/m (reference 17650)
    damping: 680           # N s/m (reference 750)
  rear:
    stiffness: 14500       # N/m (reference 16000)
    damping: 1500          # N s/m (reference 1350)
