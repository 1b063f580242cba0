# Procedural version of the paper's second map: a 7 x 8 m lower surface and a 5 x 8 m upper
# surface 0.5 m higher, joined by a 4 m wide ramp of about 0.1 rad.
#
# Lengths: a 0.5 m rise at 0.1 rad needs 0.5 / tan(0.1) = 4.98 m of ramp, but the two surfaces
# already fill the 12 m map. So the ramp intrudes into the lower surface: it runs 5 m from
# x = -4 (height 0) to x = 1 (height 0.5, the upper surface's edge), a slope of atan(0.1) =
# 0.0997 rad. The lower surface keeps its 7 x 8 m extent (x in [-6, 1]) with the ramp lying on
# it; the rest of the step between the surfaces (|y| > 2 at x = 1) is a 0.5 m cliff. This is also
# how the authors' map_2.xml is built (upper surface at +x; checked in tests/terrain).
name: ramp
description: 12x8 m map, lower 7x8 m and upper 5x8 m surfaces (0.5 m step) joined by a 4 m wide 0.1 rad ramp
seed: 102
terrain:
  size: [12.0, 8.0]    # x in [-6, 6], y in [-4, 4]
  resolution: 0.05
  base_height: 0.0
  primitives:
    # Upper surface: x in [1, 6], raised by 0.5 m.
    - {type: plateau, min: [1.0, -4.0], max: [6.0, 4.0], height: 0.5}
    # Ramp from the lower ground at x = -4 up to the upper edge at x = 1, 4 m wide (|y| <= 2).
    # combine max: the ramp rises out of the ground and never lowers the plateau.
    - {type: ramp, from: [-4.0, 0.0], to: [1.0, 0.0], width: 4.0, base: 0.0, rise: 0.5}
tasks:
  # The authors' pattern (tasks_map_2.xml): starts on the lower ground at x = -5.5 with
  # |y| <= 1.75, goals on the upper surface at x = 5.5 with |y| <= 3.5.
  generate:
    count: 100
    start_region: [-5.5, -5.5, -1.75, 1.75]
    goal_region: [5.5, 5.5, -3.5, 3.5]
    heading: toward_goal
robot: mppi_disk
