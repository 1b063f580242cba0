# MPPI-SR of the paper's Table 2 (section "Experiments in Simulation"): the authors'
# Slope-Roughness preset (authors_sr.yaml) with the settings the paper gives for the closed loop on
# sim_world: 300 trajectory samples x 30 steps; the footprint radius (0.2 m) and the limits are
# sim_robot's. The only robot value replaced is the critical slope: 0.2 rad (the authors'
# Table 1 value, kept in sim_robot) makes every cell of the 0.59 rad ramp a collision, yet the
# paper's robot leaves the platform "crossing a small part of the steep ramp"; 0.62 rad lies
# below the robot's static tip-over angle over its axle, atan(0.055 / 0.07) = 0.67 rad.
name: table2_sr
description: "MPPI-SR of the paper's Table 2 (300 x 30 samples)"
robot_overrides: {max_slope_rad: 0.62}
mppi:
  batch_size: 300          # the paper: 300 trajectory samples
  time_steps: 30           # the paper: 30 simulation steps
  iteration_count: 3       # iteration_count
  model_dt: 0.1            # model_dt
  temperature: 0.25        # temperature
  vx_std: 0.1              # v_std
  wz_std: 0.5              # w_std
  warm_start: true
  predefined_cold_start: true   # predefined_trajectories_on_cold_start
  include_mean_sample: false
  escape_distance: 0.2     # the closed loop: leave a collision state within one footprint radius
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
