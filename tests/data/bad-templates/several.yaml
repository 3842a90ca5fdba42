title: x
sections:
  - type: figure
    figure: bode
  - type: chapter
  - {type: figure, figure: frf, frequency: [20, 0], grid: 2.5}
paper: A5
date: 13/12/2026
