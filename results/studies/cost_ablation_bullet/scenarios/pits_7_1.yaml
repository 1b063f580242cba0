# A randomised variant of the paper's pits map, made by terranav bench variants (seed 7, variant 1).
name: pits_1
seed: 381443
robot: mppi_disk
terrain:
  size: [12.0, 5.0]
  resolution: 0.05
  primitives:
    - {type: pit, min: [-2.16, -2.5], max: [-1.6600000000000001, 0.33000000000000007], depth: 0.06}
    - {type: pit, min: [0.3, 0.10000000000000009], max: [0.8, 2.5], depth: 0.04}
tasks:
  generate:
    start_region: [-5.5, -5.5, -2.0, 2.0]
    goal_region: [5.5, 5.5, -2.0, 2.0]
    count: 10
    heading: toward_goal
    clearance_radius: 0.4
    max_height_spread: 0.02
