rrtstar:
  ? [a, b]
  : 1
