# A randomised variant of the paper's ramp map, made by terranav bench variants (seed 11, variant 1, width_m 4.5).
name: ramp_1
seed: 634105
robot: mppi_disk
terrain:
  size: [12.0, 8.0]
  resolution: 0.05
  primitives:
    - {type: plateau, min: [0.65, -4.0], max: [6.0, 4.0], height: 0.48}
    - {type: ramp, from: [-3.6960221499224724, 0.58], to: [0.65, 0.58], width: 4.5, base: 0.0, rise: 0.48}
tasks:
  generate:
    start_region: [-5.5, -5.5, -1.75, 1.75]
    goal_region: [5.5, 5.5, -3.5, 3.5]
    count: 10
    heading: toward_goal
    clearance_radius: 0.4
    max_height_spread: 0.02
