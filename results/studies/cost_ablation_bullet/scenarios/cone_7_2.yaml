# A randomised variant of the paper's cone map, made by terranav bench variants (seed 7, variant 2).
name: cone_2
seed: 109599
robot: mppi_disk
terrain:
  size: [10.0, 10.0]
  resolution: 0.05
  primitives:
    - {type: cone, center: [-0.58, 0.4], base_diameter: 6.94, top_diameter: 2.58, height: 2.34}
tasks:
  generate:
    start_region: [4.5, 4.5, -2.0, 2.0]
    goal_region: [-4.5, -4.5, -4.5, 4.5]
    count: 10
    heading: toward_goal
    clearance_radius: 0.4
    max_height_spread: 0.02
