# aerodynamic lift of 12 m^2 Cl*A: about 2900 N at 20 m/s, above the weight
extends: ../../../vehicles/scooter150.yaml
aerodynamics:
  lift_area: 12
