speed: {distribution: log, file: log-many-columns.csv, column: speed}
road: {class: average}
