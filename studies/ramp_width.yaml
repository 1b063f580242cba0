# How the width of the ramp decides the paper's straight-line protocol: generated ramp worlds
# (seed 11, a seed no preset was looked at) with the ramp 1.5, 3 and 4.5 m wide and every other
# parameter as drawn, the tuned presets, with the authors' straight line and with a Theta*
# path, 3 seeds. A world factor: each width level is the same five worlds but for the width.
name: ramp_width
description: "Ramp width 1.5 / 3 / 4.5 m on generated ramp worlds: SR+ and ST+, line and Theta* reference"
seeds: 3
scenarios:
  - {generate: ramp, variants: 5, tasks: 10, seed: 11}
methods:
  SR+: terranav_sr
  ST+: terranav_st
factors:
  world.width_m: [1.5, 3.0, 4.5]
  reference: [line, global]
