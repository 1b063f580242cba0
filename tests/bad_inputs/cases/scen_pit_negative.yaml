name: t
terrain:
  size: [4, 4]
  resolution: 0.1
  primitives:
    - {type: pit, min: [0, 0], max: [1, 1], depth: -1}
