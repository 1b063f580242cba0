# studies/smoke.yaml cut to a quarter (8 trials: one task and one seed each) for the sanitizer
# build's run of tests/apps/slurm_study_test.sh, where instrumented trials run about ten times
# slower; the same scenarios, methods and references, a generated variant included.
name: slurm_small
description: "studies/smoke.yaml with one task and one seed (the instrumented Slurm test)"
seeds: 1
tasks: 1
scenarios:
  - scenarios/pits.yaml
  - {generate: ramp, variants: 1, tasks: 1, seed: 1}
methods:
  SR+: terranav_sr
  ST+: terranav_st
factors:
  reference: [line, global]
