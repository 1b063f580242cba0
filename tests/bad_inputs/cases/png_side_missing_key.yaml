resolution: 0.1
origin: [0, 0]
min_height: 0
