# suspension.front.stiffness in kN/m where the schema expects N/m (17650 N/m)
extends: ../../../vehicles/scooter150.yaml
suspension:
  front:
    stiffness: 17.65
