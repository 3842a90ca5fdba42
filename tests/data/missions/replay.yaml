# A timed speed log (tests/data/missions/replay.csv), replayed by simulate;
# the analysis uses its 20-bin histogram. Very good road.
name: replay
speed: {distribution: log, file: replay.csv, column: speed_mps, time_column: time_s, bins: 20}
road: {class: very_good}
