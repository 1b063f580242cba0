name: t
terrain:
  size: [4, 4]
  resolution: 0.1
tasks:
  generate:
    count: 0
    start_region: [-1, -1, -1, -1]
    goal_region: [1, 1, 1, 1]
