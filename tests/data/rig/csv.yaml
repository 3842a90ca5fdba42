# Hand-written rig test in the CSV layout of analyze's frf.csv
data: frf.csv
wheelbase: 1.25
speed: 3
