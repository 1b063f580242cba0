resolution: 1e-320
origin: [0, 0]
min_height: 0
max_height: 1
