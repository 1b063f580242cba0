name: t
terrain:
  size: [4, 4]
  resolution: 0.1
  primitives:
    - {type: cone, base_diameter: 1, top_diameter: 2, height: 1}
