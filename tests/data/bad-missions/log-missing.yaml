speed: {min: 5, max: 35, distribution: log, file: missing.csv}
road: {class: average}
