name: bad
scenarios: [scenarios/pits.yaml]
methods: {SR+: terranav_sr}
factors: {reference: [line, curvy]}
