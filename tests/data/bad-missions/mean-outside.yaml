speed: {min: 5, max: 35, distribution: beta, mean: 40, std: 3}
road: {class: average}
