# A randomised variant of the paper's pits map, made by terranav bench variants (seed 1, variant 0).
name: pits_0
seed: 898788
robot: mppi_disk
terrain:
  size: [12.0, 5.0]
  resolution: 0.05
  primitives:
    - {type: pit, min: [-2.41, -0.3500000000000001], max: [-1.9100000000000001, 2.5], depth: 0.04}
    - {type: pit, min: [1.39, -2.5], max: [1.89, 0.16000000000000014], depth: 0.05}
tasks:
  generate:
    start_region: [-5.5, -5.5, -2.0, 2.0]
    goal_region: [5.5, 5.5, -2.0, 2.0]
    count: 20
    heading: toward_goal
    clearance_radius: 0.4
    max_height_spread: 0.02
