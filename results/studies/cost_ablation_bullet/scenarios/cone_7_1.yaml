# A randomised variant of the paper's cone map, made by terranav bench variants (seed 7, variant 1).
name: cone_1
seed: 981578
robot: mppi_disk
terrain:
  size: [10.0, 10.0]
  resolution: 0.05
  primitives:
    - {type: cone, center: [-0.92, 0.41], base_diameter: 5.8, top_diameter: 2.14, height: 2.18}
tasks:
  generate:
    start_region: [4.5, 4.5, -2.0, 2.0]
    goal_region: [-4.5, -4.5, -4.5, 4.5]
    count: 10
    heading: toward_goal
    clearance_radius: 0.4
    max_height_spread: 0.02
