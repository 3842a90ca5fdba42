name: "scooter ÿþ"
