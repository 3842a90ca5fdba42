# The log of replay.yaml timed by its sample rate instead of its time column.
name: replay-rate
speed: {distribution: log, file: replay.csv, column: speed_mps, sample_rate: 10, bins: 20}
road: {class: very_good}
