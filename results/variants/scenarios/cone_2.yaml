# A randomised variant of the paper's cone map, made by terranav bench variants (seed 1, variant 2).
name: cone_2
seed: 847181
robot: mppi_disk
terrain:
  size: [10.0, 10.0]
  resolution: 0.05
  primitives:
    - {type: cone, center: [-0.09, -1.33], base_diameter: 5.45, top_diameter: 2.91, height: 2.2}
tasks:
  generate:
    start_region: [4.5, 4.5, -2.0, 2.0]
    goal_region: [-4.5, -4.5, -4.5, 4.5]
    count: 20
    heading: toward_goal
    clearance_radius: 0.4
    max_height_spread: 0.02
