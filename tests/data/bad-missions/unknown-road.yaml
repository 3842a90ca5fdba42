speed: {min: 5, max: 35, distribution: beta, a: 4, b: 4}
road: {class: medium}
