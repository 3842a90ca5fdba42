speed: {distribution: histogram, edges: [5, 15, 10], weights: [1, 2]}
road: {class: average}
