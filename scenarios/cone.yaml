# Procedural version of the paper's first map ("Experiments", map 1): a 10 x 10 m plane with a
# truncated cone in the middle, base diameter 7 m, top diameter 3 m, height 2.5 m. Its flank
# rises 2.5 m over 2 m of radius (slope atan(1.25) = 0.90 rad), too steep to drive: tasks must go
# around it.
name: cone
description: 10x10 m plane with a centred truncated cone (base 7 m, top 3 m, height 2.5 m)
seed: 101
terrain:
  size: [10.0, 10.0]
  resolution: 0.05   # the authors' map_1 resolution (200 x 200 cells)
  base_height: 0.0
  primitives:
    - {type: cone, center: [0.0, 0.0], base_diameter: 7.0, top_diameter: 3.0, height: 2.5}
tasks:
  # The authors' pattern (tasks_map_1.xml): every start at (4.5, 0), goals on the line x = -4.5
  # with y uniform in [-4.5, 4.5], both poses facing from start to goal.
  generate:
    count: 100
    start_region: [4.5, 4.5, 0.0, 0.0]
    goal_region: [-4.5, -4.5, -4.5, 4.5]
    heading: toward_goal
robot: mppi_disk
