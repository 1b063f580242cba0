# The reference paper's map 1 as published by its authors, with their 100 tasks.
# map_1: a truncated cone, 200 x 200 cells of 0.05 m (10 x 10 m).
# "authors:" paths resolve against the authors' data folder ($TERRANAV_AUTHORS_DATA, or the
# command's authors-data option); the data is read from there, never copied here.
name: authors_map_1
description: authors' map_1.xml and tasks_map_1.xml
seed: 1
terrain:
  map: authors:data/map_1.xml
tasks:
  file: authors:data/tasks_map_1.xml
robot: mppi_disk
