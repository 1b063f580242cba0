# Cost-function ablation (issue: new cost terms shown by a study): the paper's two cost
# functions (tuned presets SR+, ST+) against the footprint step term alone and combined, and the
# static-stability term on top, on the authors' maps and on generated cone, ramp and pits worlds
# (seed 7: worlds no preset was looked at), with the authors' straight-line reference and with a
# Theta* path, over 2 seeds. The map-variance term is left out: on these ground-truth maps every
# variance is 0, so it would change nothing (it matters on live maps).
name: cost_ablation
description: "SR+, ST+, the step term alone and combined, and the stability term, both references"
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
  step:          # the step term with the reference and goal terms only
    preset: terranav_sr
    set: {costs.slope.enabled: false, costs.roughness.enabled: false, costs.step.enabled: true,
          costs.step.cost_weight: 500, costs.step.critical_m: 0.02}
  SR+step:
    preset: terranav_sr
    set: {costs.step.enabled: true, costs.step.cost_weight: 500, costs.step.critical_m: 0.02}
  ST+step: terranav_st_step
  ST+step+stab:
    preset: terranav_st_step
    set: {costs.stability.enabled: true, costs.stability.cost_weight: 10}
factors:
  reference: [line, global]
