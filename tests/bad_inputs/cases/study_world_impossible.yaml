# A ramp 0.6 m high at 0.02 rad would start 30 m before the map does.
name: bad
seeds: 1
scenarios:
  - {generate: ramp, variants: 1, tasks: 1, seed: 1, set: {height_m: 0.6, slope_rad: 0.02}}
methods: {SR+: terranav_sr}
