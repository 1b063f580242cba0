# A randomised variant of the paper's cone map, made by terranav bench variants (seed 1, variant 4).
name: cone_4
seed: 563610
robot: mppi_disk
terrain:
  size: [10.0, 10.0]
  resolution: 0.05
  primitives:
    - {type: cone, center: [-0.16, -0.9], base_diameter: 5.81, top_diameter: 2.86, height: 2.44}
tasks:
  generate:
    start_region: [4.5, 4.5, -2.0, 2.0]
    goal_region: [-4.5, -4.5, -4.5, 4.5]
    count: 20
    heading: toward_goal
    clearance_radius: 0.4
    max_height_spread: 0.02
