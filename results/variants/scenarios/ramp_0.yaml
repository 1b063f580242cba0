# A randomised variant of the paper's ramp map, made by terranav bench variants (seed 1, variant 0).
name: ramp_0
seed: 765272
robot: mppi_disk
terrain:
  size: [12.0, 8.0]
  resolution: 0.05
  primitives:
    - {type: plateau, min: [0.81, -4.0], max: [6.0, 4.0], height: 0.54}
    - {type: ramp, from: [-4.571987988559988, 1.75], to: [0.81, 1.75], width: 3.74, base: 0.0, rise: 0.54}
tasks:
  generate:
    start_region: [-5.5, -5.5, -1.75, 1.75]
    goal_region: [5.5, 5.5, -3.5, 3.5]
    count: 20
    heading: toward_goal
    clearance_radius: 0.4
    max_height_spread: 0.02
