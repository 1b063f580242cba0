name: t
terrain:
  map: no_such.asc
