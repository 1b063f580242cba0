name: bad
scenarios: [scenarios/pits.yaml]
methods: {SR+: terranav_sr}
factors: {speed: [1, 2]}
