name: bad
scenarios: [scenarios/no_such_world.yaml]
methods: {SR+: terranav_sr}
