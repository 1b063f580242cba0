# Procedural version of the paper's third map: a 12 x 5 m plane with two small rectangular pits,
# 0.5 x 2.5 m and 0.05 m deep.
#
# Placement is not given in the paper. Each pit spans half the map's width from one long edge to
# the centre line, 3 m apart along x and on opposite sides, so a straight start-goal line crosses
# at most one pit and a detour is always possible. (The authors' map_3.xml uses the same layout
# with 2.0 m long pits; this file follows the paper's 2.5 m.)
name: pits
description: 12x5 m plane with two 0.5x2.5 m pits, 0.05 m deep
seed: 103
terrain:
  size: [12.0, 5.0]    # x in [-6, 6], y in [-2.5, 2.5]
  resolution: 0.05
  base_height: 0.0
  primitives:
    - {type: pit, min: [1.25, 0.0], max: [1.75, 2.5], depth: 0.05}
    - {type: pit, min: [-1.75, -2.5], max: [-1.25, 0.0], depth: 0.05}
tasks:
  # The authors' pattern (tasks_map_3.xml): starts at x = -5.5, goals at x = 5.5, both with
  # |y| <= 2.
  generate:
    count: 100
    start_region: [-5.5, -5.5, -2.0, 2.0]
    goal_region: [5.5, 5.5, -2.0, 2.0]
    heading: toward_goal
robot: mppi_disk
