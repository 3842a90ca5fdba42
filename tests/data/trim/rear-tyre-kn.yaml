# tyres.rear.radial_stiffness in kN/m where the schema expects N/m (95890 N/m)
extends: ../../../vehicles/scooter150.yaml
tyres:
  rear:
    radial_stiffness: 95.89
