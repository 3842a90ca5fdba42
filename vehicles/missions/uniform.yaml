# Paper Table 3: uniform speed density on 5-35 m/s, average road (Table 2).
name: uniform
speed: {min: 5, max: 35, distribution: uniform}
road: {class: average}
