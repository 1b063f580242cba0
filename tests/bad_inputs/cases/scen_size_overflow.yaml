name: t
terrain:
  size: [1e12, 1]
  resolution: 0.1
