name: t
terrain:
  size: [4, 4]
  resolution: 1e-320
