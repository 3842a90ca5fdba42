# CSV frequencies 0.5, 1, 0.7 Hz
data: csv-order.csv
wheelbase: 1.3
