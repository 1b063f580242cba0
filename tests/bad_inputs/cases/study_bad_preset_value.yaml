name: bad
tasks: 1
scenarios: [scenarios/pits.yaml]
methods: {SR+: terranav_sr}
factors: {mppi.temperature: [-1]}
