name: t
terrain:
  size: [4, 4]
  resolution: 0.1
  primitives:
    - {type: ramp, from: [0, 0], to: [0, 0], width: 1, rise: 1}
