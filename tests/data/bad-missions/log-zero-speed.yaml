# issue 9: a log containing a standstill (0 m/s); speed.min > 0
speed: {distribution: log, file: zero-log.csv, column: speed}
road: {class: average}
