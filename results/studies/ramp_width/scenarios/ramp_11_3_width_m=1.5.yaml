# A randomised variant of the paper's ramp map, made by terranav bench variants (seed 11, variant 3, width_m 1.5).
name: ramp_3
seed: 631274
robot: mppi_disk
terrain:
  size: [12.0, 8.0]
  resolution: 0.05
  primitives:
    - {type: plateau, min: [1.19, -4.0], max: [6.0, 4.0], height: 0.53}
    - {type: ramp, from: [-3.6087327905393978, 1.08], to: [1.19, 1.08], width: 1.5, base: 0.0, rise: 0.53}
tasks:
  generate:
    start_region: [-5.5, -5.5, -1.75, 1.75]
    goal_region: [5.5, 5.5, -3.5, 3.5]
    count: 10
    heading: toward_goal
    clearance_radius: 0.4
    max_height_spread: 0.02
