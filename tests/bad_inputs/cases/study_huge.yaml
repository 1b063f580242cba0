name: huge
seeds: 1000
scenarios: [scenarios/pits.yaml]
methods: {SR+: terranav_sr}
sample: {method: random, count: 100000, ranges: {mppi.temperature: [0.1, 1.0]}}
