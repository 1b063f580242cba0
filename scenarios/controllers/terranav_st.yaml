# Tuned Slope-Traversability preset: authors_st.yaml with changes to beat the authors' Table 1 (each changed
# line is commented). Keys follow Nav2's MPPI controller where the meaning is the same.
# Footprint radius, velocity and acceleration limits and the critical slope and roughness are
# the robot's (scenarios/robots/), not the controller's.
# Every terrain term reads the unknown cells of a live map as traversable (a state on an unknown
# cell is still a collision). With the default reading every unseen patch carries the
# Slope-Traversability band, and the camera never sees the ground beside the robot, so the
# closed loop (`navigate`) stops at once on fresh terrain: over `FIRST=31
# scripts/navigate_trial.sh 60` (25 wall-and-hill maps with a path, both plants) 0 of 50 goals
# against 35 of 50 with this reading; on sim_world's route (seeds 1-10, kinematic) 5 against 8 of
# 10 (README, "Fresh terrain"). On fully known maps, as every Table 1 map is, both readings
# give the same costs (Table 1 unchanged in every row).
name: terranav_st
description: "Tuned MPPI, Slope-Traversability cost"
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
  method: slope_traversability  # obstacle_avoidance_method
  aggregation: max         # the authors' code: maximum along the rollout, critical values
  evaluation: precomputed
  reference: {enabled: true, cost_weight: 2.0, cost_power: 1.0}    # reference_cost_*
  goal: {enabled: true, cost_weight: 30.0, cost_power: 1.0}        # goal_cost_*
  goal_angle: {enabled: true, cost_weight: 1.0, cost_power: 1.0, threshold: 0.2}   # goal_angle_cost_*
  backward: {enabled: true, cost_weight: 50.0, cost_power: 1.0}    # backward_motion_cost_weight
  control_effort: {enabled: false, cost_weight: 1.0, cost_power: 1.0}
  slope_traversability: {enabled: true, cost_weight: 10.0, cost_power: 1.0, inflation_radius: 0.5, unknown_cells: traversable}  # weight halved, inflation 0.75 -> 0.5: closer to edges, shorter detours
  slope: {enabled: true, cost_weight: 10.0, cost_power: 1.0, unknown_cells: traversable}       # slope_cost_*
  roughness: {enabled: true, cost_weight: 1000.0, cost_power: 1.0, unknown_cells: traversable} # roughness_cost_*
terrain:
  sock_delta_m: 0.15       # slope_traversability_delta
  sock_lambda: 5.0         # slope_traversability_lambda
  sock_alpha: 0.5          # slope_traversability_alpha
