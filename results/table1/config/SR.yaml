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
  vx_max: 0.5
  vx_min: -0.5
  wz_max: 1.3
  ax_max: 1
  az_max: 2
  warm_start: true
  predefined_cold_start: true
  predefined_every_step: false
  include_mean_sample: false
  threads: 1
  seed: 1
costs:
    method: slope_roughness
    aggregation: max
    evaluation: precomputed
    footprint_radius: 0.3
    collision_cost: 1e+06
    inflation_radius: 0.75
    slope_crit: 0.2
    roughness_crit: 0.01
    goal_angle_threshold: 0.2
    reference: {enabled: true, cost_weight: 2, cost_power: 1}
    goal: {enabled: true, cost_weight: 30, cost_power: 1}
    goal_angle: {enabled: true, cost_weight: 1, cost_power: 1}
    backward: {enabled: true, cost_weight: 50, cost_power: 1}
    control_effort: {enabled: false, cost_weight: 1, cost_power: 1}
    slope_traversability: {enabled: true, cost_weight: 20, cost_power: 1}
    slope: {enabled: true, cost_weight: 10, cost_power: 1}
    roughness: {enabled: true, cost_weight: 1000, cost_power: 1}
terrain:
  footprint_radius_m: 0.3
  sock_delta_m: 0.15
  sock_lambda: 5
  sock_alpha: 0.5
  unknown_is_traversable: false
