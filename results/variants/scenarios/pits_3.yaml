# A randomised variant of the paper's pits map, made by terranav bench variants (seed 1, variant 3).
name: pits_3
seed: 773301
robot: mppi_disk
terrain:
  size: [12.0, 5.0]
  resolution: 0.05
  primitives:
    - {type: pit, min: [-2.41, 0.31000000000000005], max: [-1.9100000000000001, 2.5], depth: 0.05}
    - {type: pit, min: [2.67, -2.5], max: [3.17, -0.4900000000000002], depth: 0.05}
tasks:
  generate:
    start_region: [-5.5, -5.5, -2.0, 2.0]
    goal_region: [5.5, 5.5, -2.0, 2.0]
    count: 20
    heading: toward_goal
    clearance_radius: 0.4
    max_height_spread: 0.02
