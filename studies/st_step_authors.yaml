# Confirmation of the cost-ablation study's best method on the authors' full task sets: ST+step
# (scenarios/controllers/terranav_st_step.yaml) following a Theta* path, the authors' three maps
# with their 100 tasks each, 5 seeds (the same tasks and seeds as studies/table1.yaml).
name: st_step_authors
description: "ST+step with a Theta* path on the authors' maps, all tasks, 5 seeds"
seeds: 5
scenarios:
  - scenarios/authors_map_1.yaml
  - scenarios/authors_map_2.yaml
  - scenarios/authors_map_3.yaml
methods:
  ST+step: {preset: terranav_st_step, set: {reference: global}}
