name: scooter
geometry: {wheelbase: }
