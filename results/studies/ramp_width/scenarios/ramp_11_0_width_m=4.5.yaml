# A randomised variant of the paper's ramp map, made by terranav bench variants (seed 11, variant 0, width_m 4.5).
name: ramp_0
seed: 398174
robot: mppi_disk
terrain:
  size: [12.0, 8.0]
  resolution: 0.05
  primitives:
    - {type: plateau, min: [1.81, -4.0], max: [6.0, 4.0], height: 0.49}
    - {type: ramp, from: [-3.073655767397026, 0.71], to: [1.81, 0.71], width: 4.5, base: 0.0, rise: 0.49}
tasks:
  generate:
    start_region: [-5.5, -5.5, -1.75, 1.75]
    goal_region: [5.5, 5.5, -3.5, 3.5]
    count: 10
    heading: toward_goal
    clearance_radius: 0.4
    max_height_spread: 0.02
