# A speed log turned into a 5-bin histogram on 10-20 m/s; ISO 8608 class C.
speed: {min: 10, max: 20, distribution: log, file: speeds.csv, column: speed_mps, bins: 5}
road: {class: C}
duration: 600
