rrtstar:
  range: 1
  range: 2
