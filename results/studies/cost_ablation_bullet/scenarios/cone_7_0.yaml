# A randomised variant of the paper's cone map, made by terranav bench variants (seed 7, variant 0).
name: cone_0
seed: 417455
robot: mppi_disk
terrain:
  size: [10.0, 10.0]
  resolution: 0.05
  primitives:
    - {type: cone, center: [-0.24, -1.36], base_diameter: 6.11, top_diameter: 2.89, height: 2.2}
tasks:
  generate:
    start_region: [4.5, 4.5, -2.0, 2.0]
    goal_region: [-4.5, -4.5, -4.5, 4.5]
    count: 10
    heading: toward_goal
    clearance_radius: 0.4
    max_height_spread: 0.02
