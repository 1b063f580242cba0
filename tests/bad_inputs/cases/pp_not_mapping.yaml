rrtstar: 3
