# The reference paper's map 3 as published by its authors, with their 100 tasks.
# map_3: flat ground with two 0.05 m deep pits, 240 x 100 cells (12 x 5 m).
# "authors:" paths resolve against the authors' data folder ($TERRANAV_AUTHORS_DATA, or the
# command's authors-data option); the data is read from there, never copied here.
name: authors_map_3
description: authors' map_3.xml and tasks_map_3.xml
seed: 3
terrain:
  map: authors:data/map_3.xml
tasks:
  file: authors:data/tasks_map_3.xml
robot: mppi_disk
