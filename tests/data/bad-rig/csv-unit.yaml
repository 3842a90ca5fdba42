# a CSV column in g/mm
data: csv-unit.csv
wheelbase: 1.3
