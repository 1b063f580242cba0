name: ok
tasks: 1
scenarios: [scenarios/pits.yaml]
methods: {SR+: terranav_sr}
