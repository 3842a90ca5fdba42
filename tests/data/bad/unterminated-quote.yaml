name: "Reference scooter
geometry:
  wheelbase: 1.3
