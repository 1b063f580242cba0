# A randomised variant of the paper's ramp map, made by terranav bench variants (seed 7, variant 0).
name: ramp_0
seed: 536082
robot: mppi_disk
terrain:
  size: [12.0, 8.0]
  resolution: 0.05
  primitives:
    - {type: plateau, min: [1.09, -4.0], max: [6.0, 4.0], height: 0.51}
    - {type: ramp, from: [-3.1395803891032115, -0.58], to: [1.09, -0.58], width: 3.32, base: 0.0, rise: 0.51}
tasks:
  generate:
    start_region: [-5.5, -5.5, -1.75, 1.75]
    goal_region: [5.5, 5.5, -3.5, 3.5]
    count: 10
    heading: toward_goal
    clearance_radius: 0.4
    max_height_spread: 0.02
