# A randomised variant of the paper's pits map, made by terranav bench variants (seed 7, variant 2).
name: pits_2
seed: 650636
robot: mppi_disk
terrain:
  size: [12.0, 5.0]
  resolution: 0.05
  primitives:
    - {type: pit, min: [-1.93, -2.5], max: [-1.43, 0.3999999999999999], depth: 0.04}
    - {type: pit, min: [3.42, -0.22999999999999998], max: [3.92, 2.5], depth: 0.05}
tasks:
  generate:
    start_region: [-5.5, -5.5, -2.0, 2.0]
    goal_region: [5.5, 5.5, -2.0, 2.0]
    count: 10
    heading: toward_goal
    clearance_radius: 0.4
    max_height_spread: 0.02
