# Paper Table 3: urban mission, beta a = 1.97, b = 4.59 on 5-35 m/s (mean 14 m/s), average road.
name: urban
speed: {min: 5, max: 35, distribution: beta, a: 1.97, b: 4.59}
road: {class: average}
