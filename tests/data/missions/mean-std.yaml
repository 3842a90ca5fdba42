# The main-road beta density given by its moments: mean 5 + 30 a/(a+b) and
# std 30 sqrt(a b / ((a+b)^2 (a+b+1))) with a = 4.59, b = 1.97.
name: main-road by moments
speed: {min: 5, max: 35, distribution: beta, mean: 25.990853658536585, std: 5.001450483287057}
road: {class: average}
