# A randomised variant of the paper's pits map, made by terranav bench variants (seed 1, variant 4).
name: pits_4
seed: 589857
robot: mppi_disk
terrain:
  size: [12.0, 5.0]
  resolution: 0.05
  primitives:
    - {type: pit, min: [-2.01, -2.5], max: [-1.5099999999999998, 0.22999999999999998], depth: 0.04}
    - {type: pit, min: [0.34, 0.25], max: [0.8400000000000001, 2.5], depth: 0.05}
tasks:
  generate:
    start_region: [-5.5, -5.5, -2.0, 2.0]
    goal_region: [5.5, 5.5, -2.0, 2.0]
    count: 20
    heading: toward_goal
    clearance_radius: 0.4
    max_height_spread: 0.02
