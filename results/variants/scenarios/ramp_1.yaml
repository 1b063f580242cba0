# A randomised variant of the paper's ramp map, made by terranav bench variants (seed 1, variant 1).
name: ramp_1
seed: 473933
robot: mppi_disk
terrain:
  size: [12.0, 8.0]
  resolution: 0.05
  primitives:
    - {type: plateau, min: [1.49, -4.0], max: [6.0, 4.0], height: 0.5}
    - {type: ramp, from: [-3.4933222116296188, -0.87], to: [1.49, -0.87], width: 3.45, base: 0.0, rise: 0.5}
tasks:
  generate:
    start_region: [-5.5, -5.5, -1.75, 1.75]
    goal_region: [5.5, 5.5, -3.5, 3.5]
    count: 20
    heading: toward_goal
    clearance_radius: 0.4
    max_height_spread: 0.02
