name: t
terrain:
  size: [4, 4]
  resolution: 0.1
tasks:
  list: []
  route: {waypoints: [[0, 0], [1, 1]]}
