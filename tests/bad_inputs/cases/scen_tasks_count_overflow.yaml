name: t
terrain:
  size: [4, 4]
  resolution: 0.1
tasks:
  generate:
    count: 99999999999
    start_region: [-1, -1, -1, -1]
    goal_region: [1, 1, 1, 1]
