name: t
terrain:
  size: [4, 4]
  resolution: 0.1
  primitives:
    - {type: plane, slope: [1e308, 1e308]}
