name: t
terrain:
  size: [4, 4]
  resolution: 0.1
  primitives:
    - {type: bumps, count: 3, amplitude: [0, 1], radius: [0.3, 0.2]}
