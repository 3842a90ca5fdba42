speed: {distribution: log, file: log-long-line.csv, column: speed}
road: {class: average}
