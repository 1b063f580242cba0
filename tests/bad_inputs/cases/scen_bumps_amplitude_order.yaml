name: t
terrain:
  size: [4, 4]
  resolution: 0.1
  primitives:
    - {type: bumps, count: 3, amplitude: [1, 0], radius: [0.1, 0.2]}
