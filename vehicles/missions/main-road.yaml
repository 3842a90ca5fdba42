# Paper Table 3: main-road mission, beta a = 4.59, b = 1.97 on 5-35 m/s (mean 26 m/s), average road.
name: main-road
speed: {min: 5, max: 35, distribution: beta, a: 4.59, b: 1.97}
road: {class: average}
