rrtstar:
  colour: 1
