name: bad
tasks: 1
scenarios: [scenarios/pits.yaml]
methods: {SR+: no_such_preset}
