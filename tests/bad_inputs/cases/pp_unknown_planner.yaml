magic:
  range: 1
