name: t
terrain:
  size: [4, 4]
  resolution: 0.1
  primitives:
    - {type: box, min: [1, 1], max: [0, 2], top: 1}
