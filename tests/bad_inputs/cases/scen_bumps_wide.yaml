name: t
terrain:
  size: [4, 4]
  resolution: 0.1
  primitives:
    - {type: bumps, count: 1000000, amplitude: [0, 1], radius: [100, 200]}
