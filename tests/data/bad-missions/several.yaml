speed: {min: 5, max: 35, distribution: uniform}
road: {class: average, S0: 1e-6}
weighting: {x: Wq}
factors: {kx: -1}
frequency_max: .inf
durration: 60
