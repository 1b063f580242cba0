name: t
terrain:
  size: [4, 4]
  resolution: 0.1
tasks:
  list:
    - {start: [9, 9], goal: [0, 0]}
