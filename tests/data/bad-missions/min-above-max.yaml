speed: {min: 35, max: 5, distribution: uniform}
road: {class: average}
