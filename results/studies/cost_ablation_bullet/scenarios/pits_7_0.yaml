# A randomised variant of the paper's pits map, made by terranav bench variants (seed 7, variant 0).
name: pits_0
seed: 517990
robot: mppi_disk
terrain:
  size: [12.0, 5.0]
  resolution: 0.05
  primitives:
    - {type: pit, min: [-2.77, -0.06999999999999984], max: [-2.27, 2.5], depth: 0.05}
    - {type: pit, min: [2.77, -2.5], max: [3.27, -0.16000000000000014], depth: 0.04}
tasks:
  generate:
    start_region: [-5.5, -5.5, -2.0, 2.0]
    goal_region: [5.5, 5.5, -2.0, 2.0]
    count: 10
    heading: toward_goal
    clearance_radius: 0.4
    max_height_spread: 0.02
