# resolved from scenarios/controllers/authors_sr.yaml
name: authors_sr
mppi:
  batch_size: 200
  time_steps: 50
  iteration_count: 3
  model_dt: 0.1
  temperature: 0.25
  vx_std: 0.1
  wz_std: 0.5
  warm_start: true
  predefined_cold_start: true
  predefined_every_step: false
  include_mean_sample: false
  escape_distance: 0
  threads: 1
  seed: 1
costs:
    method: slope_roughness
    aggregation: max
    evaluation: precomputed
    collision_cost: 1e+06
    require_clearance: false
    reference: {enabled: true, cost_weight: 2, cost_power: 1}
    goal: {enabled: true, cost_weight: 30, cost_power: 1}
    goal_angle: {enabled: true, cost_weight: 1, cost_power: 1, threshold: 0.2}
    backward: {enabled: true, cost_weight: 50, cost_power: 1}
    control_effort: {enabled: false, cost_weight: 1, cost_power: 1, v_scale_mps: 0.5, w_scale_radps: 1.3}
    slope_traversability: {enabled: true, cost_weight: 20, cost_power: 1, inflation_radius: 0.75}
    slope: {enabled: true, cost_weight: 10, cost_power: 1}
    roughness: {enabled: true, cost_weight: 1000, cost_power: 1}
    step: {enabled: false, cost_weight: 500, cost_power: 1, critical_m: 0}
    stability: {enabled: false, cost_weight: 10, cost_power: 1, min_margin_rad: 0}
    variance: {enabled: false, cost_weight: 1000, cost_power: 1, critical_m: 0}
terrain:
  sock_delta_m: 0.15
  sock_lambda: 5
  sock_alpha: 0.5
  unknown_is_traversable: false
# robot mppi_disk (scenarios/robots/mppi_disk.yaml), overrides: none
robot:
  footprint_radius_m: 0.3
  length_m: 0.2
  width_m: 0.22
  height_m: 0.1
  wheel_base_m: 0.11
  track_width_m: 0.2
  clearance_m: 0.02
  com_height_m: 0.07
  max_v_mps: 0.5
  min_v_mps: -0.5
  max_w_radps: 1.3
  max_v_acc_mps2: 1
  max_w_acc_radps2: 2
  max_slope_rad: 0.2
  max_roughness_m: 0.01
