# The cost ablation's three leading methods on the Bullet robot as well as on the kinematic
# unicycle: SR+, ST+ and ST+ with the step term, following a Theta* path, on the authors' maps
# and on generated cone, ramp and pits worlds (seed 7, as in cost_ablation.yaml), 2 seeds.
# "Physically safe" (no tipped, slid, stuck or left-map event in Bullet) is reported beside the
# pose predicate's safe success.
name: cost_ablation_bullet
description: "SR+, ST+ and ST+step with a Theta* path, kinematic and Bullet plants"
seeds: 2
tasks: 10
scenarios:
  - scenarios/authors_map_1.yaml
  - scenarios/authors_map_2.yaml
  - scenarios/authors_map_3.yaml
  - {generate: cone, variants: 3, tasks: 10, seed: 7}
  - {generate: ramp, variants: 3, tasks: 10, seed: 7}
  - {generate: pits, variants: 3, tasks: 10, seed: 7}
methods:
  SR+: terranav_sr
  ST+: terranav_st
  ST+step: terranav_st_step
factors:
  reference: [global]
  plant: [kinematic, bullet]
