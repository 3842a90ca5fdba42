speed: {distribution: log, file: bad-log.csv, column: speed}
road: {class: average}
