speed: {distribution: log, file: ../missions/replay.csv, column: speed_mps, time_column: time_s, sample_rate: 10}
road: {class: average}
