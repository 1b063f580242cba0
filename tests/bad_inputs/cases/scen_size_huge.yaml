name: t
terrain:
  size: [30000, 30000]
  resolution: 1
