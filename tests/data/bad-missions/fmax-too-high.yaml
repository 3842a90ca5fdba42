road: {class: average}
speed: {distribution: uniform, min: 5, max: 30}
frequency_max: 1000
