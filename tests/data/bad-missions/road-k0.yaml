speed: {min: 5, max: 35, distribution: uniform}
road: {S0: 1.0e-5, k0: 1, n1: 2, n2: 1.5}
