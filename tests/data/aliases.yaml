# A variant that shares one tyre between both wheels through a YAML anchor
# (aliases are legitimate and expanded within the YAML budget).
extends: ../../vehicles/scooter150.yaml
name: scooter with one tyre for both wheels
tyres:
  front: &tyre {radial_stiffness: 100000, radial_damping: 150, slip_stiffness: 16000, rolling_resistance: 0.015}
  rear: *tyre
