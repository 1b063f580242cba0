# A world factor whose parameter no generated scenario has (width, not wdth).
name: bad
seeds: 1
scenarios:
  - {generate: ramp, variants: 1, tasks: 1, seed: 1}
methods: {SR+: terranav_sr}
factors: {world.wdth_m: [2.0, 3.0]}
