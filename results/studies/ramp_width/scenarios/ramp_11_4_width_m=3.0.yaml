# A randomised variant of the paper's ramp map, made by terranav bench variants (seed 11, variant 4, width_m 3).
name: ramp_4
seed: 435625
robot: mppi_disk
terrain:
  size: [12.0, 8.0]
  resolution: 0.05
  primitives:
    - {type: plateau, min: [1.37, -4.0], max: [6.0, 4.0], height: 0.48}
    - {type: ramp, from: [-3.413989323164434, 0.1], to: [1.37, 0.1], width: 3, base: 0.0, rise: 0.48}
tasks:
  generate:
    start_region: [-5.5, -5.5, -1.75, 1.75]
    goal_region: [5.5, 5.5, -3.5, 3.5]
    count: 10
    heading: toward_goal
    clearance_radius: 0.4
    max_height_spread: 0.02
