# a CSV row one field short
data: csv-fields.csv
wheelbase: 1.3
