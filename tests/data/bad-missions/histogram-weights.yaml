speed: {distribution: histogram, edges: [5, 15, 25], weights: [1]}
road: {class: average}
