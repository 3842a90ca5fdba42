# data is a path or a sequence of paths
data: {file: ../rig/frf.csv}
wheelbase: 1.25
