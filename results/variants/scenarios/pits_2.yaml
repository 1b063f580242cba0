# A randomised variant of the paper's pits map, made by terranav bench variants (seed 1, variant 2).
name: pits_2
seed: 223265
robot: mppi_disk
terrain:
  size: [12.0, 5.0]
  resolution: 0.05
  primitives:
    - {type: pit, min: [-2.03, -0.04999999999999982], max: [-1.5299999999999998, 2.5], depth: 0.04}
    - {type: pit, min: [1.18, -2.5], max: [1.68, -0.25], depth: 0.05}
tasks:
  generate:
    start_region: [-5.5, -5.5, -2.0, 2.0]
    goal_region: [5.5, 5.5, -2.0, 2.0]
    count: 20
    heading: toward_goal
    clearance_radius: 0.4
    max_height_spread: 0.02
