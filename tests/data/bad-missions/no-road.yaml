speed: {min: 5, max: 35, distribution: uniform}
