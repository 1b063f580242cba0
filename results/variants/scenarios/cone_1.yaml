# A randomised variant of the paper's cone map, made by terranav bench variants (seed 1, variant 1).
name: cone_1
seed: 609129
robot: mppi_disk
terrain:
  size: [10.0, 10.0]
  resolution: 0.05
  primitives:
    - {type: cone, center: [0.35, 0.53], base_diameter: 6.99, top_diameter: 2.99, height: 1.58}
tasks:
  generate:
    start_region: [4.5, 4.5, -2.0, 2.0]
    goal_region: [-4.5, -4.5, -4.5, 4.5]
    count: 20
    heading: toward_goal
    clearance_radius: 0.4
    max_height_spread: 0.02
