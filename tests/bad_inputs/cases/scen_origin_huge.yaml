name: t
terrain:
  size: [4, 4]
  resolution: 0.1
  origin: [1e300, 0]
