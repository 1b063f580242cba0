# A randomised variant of the paper's ramp map, made by terranav bench variants (seed 1, variant 2).
name: ramp_2
seed: 250377
robot: mppi_disk
terrain:
  size: [12.0, 8.0]
  resolution: 0.05
  primitives:
    - {type: plateau, min: [1.69, -4.0], max: [6.0, 4.0], height: 0.58}
    - {type: ramp, from: [-3.5614434311563214, -0.04], to: [1.69, -0.04], width: 3.43, base: 0.0, rise: 0.58}
tasks:
  generate:
    start_region: [-5.5, -5.5, -1.75, 1.75]
    goal_region: [5.5, 5.5, -3.5, 3.5]
    count: 20
    heading: toward_goal
    clearance_radius: 0.4
    max_height_spread: 0.02
