name: t
terrain:
  size: [4.05, 4]
  resolution: 0.1
