# the same CSV twice: every channel measured twice
data: [../rig/frf.csv, ../rig/frf.csv]
wheelbase: 1.25
