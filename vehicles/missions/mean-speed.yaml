# Paper Table 3: symmetric beta density a = b = 4 on 5-35 m/s (mean 20 m/s), average road.
name: mean-speed
speed: {min: 5, max: 35, distribution: beta, a: 4, b: 4}
road: {class: average}
