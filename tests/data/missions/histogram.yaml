# Relative time 1, 2, 1 in three 10 m/s bins; ISO 8608 class B road.
name: histogram
speed: {distribution: histogram, edges: [5, 15, 25, 35], weights: [1, 2, 1]}
road: {class: B}
