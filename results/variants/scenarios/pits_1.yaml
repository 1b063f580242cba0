# A randomised variant of the paper's pits map, made by terranav bench variants (seed 1, variant 1).
name: pits_1
seed: 905162
robot: mppi_disk
terrain:
  size: [12.0, 5.0]
  resolution: 0.05
  primitives:
    - {type: pit, min: [-3.14, -2.5], max: [-2.64, -0.2599999999999998], depth: 0.06}
    - {type: pit, min: [2.36, -0.2799999999999998], max: [2.86, 2.5], depth: 0.04}
tasks:
  generate:
    start_region: [-5.5, -5.5, -2.0, 2.0]
    goal_region: [5.5, 5.5, -2.0, 2.0]
    count: 20
    heading: toward_goal
    clearance_radius: 0.4
    max_height_spread: 0.02
