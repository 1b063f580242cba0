name: bad
tasks: 1
scenarios: [scenarios/pits.yaml]
methods: {SR+: {preset: terranav_sr, set: {costs.slopes.enabled: true}}}
