rrtstar:
  range: far
