# The reference paper's map 2 as published by its authors, with their 100 tasks.
# map_2: lower ground, a 0.5 m plateau at +x and a 4 m wide ramp, 240 x 160 cells (12 x 8 m).
# "authors:" paths resolve against the authors' data folder ($TERRANAV_AUTHORS_DATA, or the
# command's authors-data option); the data is read from there, never copied here.
name: authors_map_2
description: authors' map_2.xml and tasks_map_2.xml
seed: 2
terrain:
  map: authors:data/map_2.xml
tasks:
  file: authors:data/tasks_map_2.xml
robot: mppi_disk
