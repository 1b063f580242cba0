# The paper's "Experiments in Simulation" world, rebuilt as an elevation map: a 3 x 1 m platform
# 0.4 m high reached by a 0.12 rad and a 0.59 rad ramp, a 30 x 30 cm pit 2.5 cm deep and a
# 3 x 20 cm ledge 1.5 cm high on the platform, and bricks 8 to 27 cm high, about 40 cm wide, on
# the ground. The paper gives no layout; the one below is chosen so that the ten-segment route
# it describes exists.
#
# Cells are 2 cm. Cell centres lie at odd hundredths of a metre (the origin is -6.5, -3.5), so
# every box edge below sits on an even hundredth and no centre falls on an edge. Box sizes are
# exact multiples of 2 cm except the 3 cm ledge, which becomes two cells (4 cm) along x.
name: sim_world
description: Paper's simulation world - platform with two ramps, pit and ledge, bricks, ten-segment route
seed: 104
terrain:
  size: [10.0, 6.0]       # x in [-6.5, 3.5], y in [-3.5, 2.5]
  origin: [-6.5, -3.5]
  resolution: 0.02
  base_height: 0.0
  primitives:
    # Platform 3 x 1 m, top 0.4 m: x in [-1.5, 1.5], y in [1, 2].
    - {type: box, min: [-1.5, 1.0], max: [1.5, 2.0], top: 0.4}
    # Gentle ramp, 0.12 rad, as wide as the platform, onto its -x end:
    # length 0.4 / tan(0.12) = 3.317 m, so it starts on the ground at x = -4.817.
    - {type: ramp, from: [-4.817, 1.5], to: [-1.5, 1.5], width: 1.0, base: 0.0, rise: 0.4}
    # Steep ramp, 0.59 rad, onto the +x end: length 0.4 / tan(0.59) = 0.597 m, ground at x = 2.097.
    - {type: ramp, from: [2.097, 1.5], to: [1.5, 1.5], width: 1.0, base: 0.0, rise: 0.4}
    # Ledge 3 x 20 cm, 1.5 cm high, across the platform's centre line near its -x end.
    - {type: plateau, min: [-0.60, 1.40], max: [-0.56, 1.60], height: 0.015}
    # Pit 30 x 30 cm, 2.5 cm deep, on the centre line nearer the +x end.
    - {type: pit, min: [0.30, 1.34], max: [0.60, 1.64], depth: 0.025}
    # Bricks on the ground, 40 x 20 cm, one across each looping segment of the route, heights
    # from 8 to 27 cm (all taller than the 2 cm clearance: impassable, as in the paper).
    - {type: box, min: [1.06, -2.00], max: [1.26, -1.60], top: 0.08}
    - {type: box, min: [-0.96, -1.16], max: [-0.56, -0.96], top: 0.12}
    - {type: box, min: [-2.20, -1.56], max: [-1.80, -1.36], top: 0.17}
    - {type: box, min: [-3.60, -2.26], max: [-3.40, -1.86], top: 0.22}
    - {type: box, min: [-4.96, -0.86], max: [-4.56, -0.66], top: 0.27}
tasks:
  # The route as consecutive tasks: task i drives from waypoint i to waypoint i + 1 (10 tasks),
  # each pose facing along its segment; the scenario's `route` keeps the waypoints.
  route:
    waypoints:
      - [-5.6, 1.5]    # start on the ground in front of the gentle ramp
      - [-1.2, 1.5]    # 1: up the gentle ramp onto the platform
      - [1.3, 1.5]     # 2: along the platform across the ledge and the pit
      - [2.3, 0.3]     # 3: down to the ground across the steep ramp's corner (x 1.5 .. 1.72)
      - [2.3, -1.8]    # 4: loops on the ground ...
      - [0.0, -1.8]    # 5: ... across the 8 cm brick
      - [-1.5, -0.3]   # 6: ... the 12 cm brick
      - [-2.5, -2.6]   # 7: ... the 17 cm brick
      - [-4.5, -1.5]   # 8: ... the 22 cm brick
      - [-5.0, 0.0]    # 9: ... the 27 cm brick
      - [-5.6, 1.5]    # 10: back to the start
robot: sim_robot
