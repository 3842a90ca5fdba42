# a CSV and a UFF file in one test: one format per test
data: [../rig/frf.csv, ../rig/single-even.uff]
wheelbase: 1.25
