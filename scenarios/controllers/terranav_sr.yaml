# Tuned Slope-Roughness preset: authors_sr.yaml with changes to beat the authors' Table 1 (each changed
# line is commented). Keys follow Nav2's MPPI controller where the meaning is the same.
# Footprint radius, velocity and acceleration limits and the critical slope and roughness are
# the robot's (scenarios/robots/), not the controller's.
# The terrain terms keep the default reading of a live map's unknown cells: a footprint that
# reaches one is a collision, since unseen ground may hide a drop. On terrain where walls hide
# the ground, not drops, `unknown_cells: traversable` on slope and roughness reaches more
# goals (README, "Fresh terrain").
name: terranav_sr
description: "Tuned MPPI, Slope-Roughness cost"
mppi:
  batch_size: 200          # batch_size
  time_steps: 50           # time_steps
  iteration_count: 3       # iteration_count
  model_dt: 0.1            # model_dt
  temperature: 0.25        # temperature
  vx_std: 0.1              # v_std
  wz_std: 0.5              # w_std
  warm_start: true
  predefined_cold_start: true
  predefined_every_step: true
  include_mean_sample: true
  threads: 1
costs:
  method: slope_roughness  # obstacle_avoidance_method
  aggregation: max         # the authors' code: maximum along the rollout, critical values
  evaluation: precomputed
  reference: {enabled: true, cost_weight: 2.0, cost_power: 1.0}    # reference_cost_*
  goal: {enabled: true, cost_weight: 30.0, cost_power: 1.0}        # goal_cost_*
  goal_angle: {enabled: true, cost_weight: 1.0, cost_power: 1.0, threshold: 0.2}   # goal_angle_cost_*
  backward: {enabled: true, cost_weight: 50.0, cost_power: 1.0}    # backward_motion_cost_weight
  control_effort: {enabled: false, cost_weight: 1.0, cost_power: 1.0}
  slope_traversability: {enabled: true, cost_weight: 20.0, cost_power: 1.0, inflation_radius: 0.75}  # slope_traversability_cost_*
  slope: {enabled: true, cost_weight: 10.0, cost_power: 1.0}       # slope_cost_*
  roughness: {enabled: true, cost_weight: 1000.0, cost_power: 1.0} # roughness_cost_*
terrain:
  sock_delta_m: 0.15       # slope_traversability_delta
  sock_lambda: 5.0         # slope_traversability_lambda
  sock_alpha: 0.5          # slope_traversability_alpha
