speed: {distribution: log, file: log-time-back.csv, column: speed_mps, time_column: time_s}
road: {class: average}
