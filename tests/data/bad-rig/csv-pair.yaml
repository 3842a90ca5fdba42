# saddle_x_rear_re without its _im column
data: csv-pair.csv
wheelbase: 1.3
