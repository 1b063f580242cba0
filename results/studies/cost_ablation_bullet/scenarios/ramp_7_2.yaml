# A randomised variant of the paper's ramp map, made by terranav bench variants (seed 7, variant 2).
name: ramp_2
seed: 975962
robot: mppi_disk
terrain:
  size: [12.0, 8.0]
  resolution: 0.05
  primitives:
    - {type: plateau, min: [0.52, -4.0], max: [6.0, 4.0], height: 0.41}
    - {type: ramp, from: [-4.023248908427574, 1.15], to: [0.52, 1.15], width: 3.93, base: 0.0, rise: 0.41}
tasks:
  generate:
    start_region: [-5.5, -5.5, -1.75, 1.75]
    goal_region: [5.5, 5.5, -3.5, 3.5]
    count: 10
    heading: toward_goal
    clearance_radius: 0.4
    max_height_spread: 0.02
