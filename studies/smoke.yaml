# A study small enough to run in seconds: two methods on a few tasks of the pits map and of one
# generated ramp variant, both references, two seeds. Used by the tests and the Slurm recipe.
name: smoke
description: "Two tuned presets, both references, on pits and a generated ramp (a quick check)"
seeds: 2
tasks: 2
scenarios:
  - scenarios/pits.yaml
  - {generate: ramp, variants: 1, tasks: 2, seed: 1}
methods:
  SR+: terranav_sr
  ST+: terranav_st
factors:
  reference: [line, global]
