speed: {min: 5, max: 35, distribution: beta, mean: 20, std: 20}
road: {class: average}
