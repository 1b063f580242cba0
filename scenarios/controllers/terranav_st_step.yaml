# terranav_st.yaml with the step term enabled (costs/README.md): the largest height step between
# neighbouring cells inside the footprint, which sees pits and ledges with vertical walls that
# Sock's differences at +-Delta and the plane fit average away (along a straight wall of a 5 cm
# pit Sock gives p = exp(-5 * 0.05 / 0.6) = 0.66, traversable; only the corners fall below 0.5).
# Everything else is terranav_st's. The step values are not tuned on the shipped maps:
#  - critical_m 0.02: the ground clearance of the robots it is meant for (clearance_m of
#    robots/mppi_disk.yaml and robots/sim_robot.yaml). A step higher than the clearance under
#    the footprint can strike the chassis, and a wheel in a pit deeper than it grounds the body.
#    Smooth ground never reaches it: a ramp at the robots' critical slope 0.2 rad rises at most
#    res * sqrt(2) * tan(0.2) = 14 mm between diagonal neighbours at 5 cm cells.
#  - cost_weight 500: a step just under the critical value costs 10, what the
#    Slope-Traversability term costs just before its own collision (value 1 x weight 10), so
#    both terrain terms reach the same cost at their limits.
# Every terrain term reads the unknown cells of a live map as traversable, as in terranav_st.yaml
# (a state on an unknown cell is still a collision). On fully known maps both readings give the
# same costs.
name: terranav_st_step
description: "Tuned MPPI, Slope-Traversability cost and footprint step limit"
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
  step: {enabled: true, cost_weight: 500.0, cost_power: 1.0, critical_m: 0.02, unknown_cells: traversable}  # see the header
terrain:
  sock_delta_m: 0.15       # slope_traversability_delta
  sock_lambda: 5.0         # slope_traversability_lambda
  sock_alpha: 0.5          # slope_traversability_alpha
