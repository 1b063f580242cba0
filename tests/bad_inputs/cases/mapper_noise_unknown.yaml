noise: {sigma: 1}
