# The paper's "Experiments in Simulation" world, rebuilt as an elevation map: a 3 x 1 m platform
# 0.4 m high reached by a 0.12 rad and a 0.59 rad ramp, a 30 x 30 cm pit 2.5 cm deep and a
# 3 x 20 cm ledge 1.5 cm high on the platform, and bricks 8 to 27 cm high, about 40 cm wide, on
# the ground. The paper gives no layout; the one below is chosen so that the ten-segment route
# it describes exists for its robot, which climbs the gentle ramp and tips over on the steep one:
# the only drivable way back to the ground is the gentle ramp, so it runs along the platform's
# long side, and the route goes up its west part and down its east part, beside the steep ramp
# at the platform's east end. (The paper's route "went down to the ground crossing a small part
# of the steep ramp"; a line that crossed it here would leave the robot only the fall.)
#
# Cells are 2 cm. Cell centres lie at odd hundredths of a metre (the origin is -4.5, -5.5), so
# every box edge below sits on an even hundredth and no centre falls on an edge. Box sizes are
# exact multiples of 2 cm except the 3 cm ledge, which becomes two cells (4 cm) along x.
name: sim_world
description: Paper's simulation world - platform with two ramps, pit and ledge, bricks, ten-segment route
seed: 104
terrain:
  size: [8.0, 8.0]        # x in [-4.5, 3.5], y in [-5.5, 2.5]
  origin: [-4.5, -5.5]
  resolution: 0.02
  base_height: 0.0
  primitives:
    # Platform 3 x 1 m, top 0.4 m: x in [-1.5, 1.5], y in [1, 2].
    - {type: box, min: [-1.5, 1.0], max: [1.5, 2.0], top: 0.4}
    # Gentle ramp, 0.12 rad, as long as the platform, onto its -y side: length
    # 0.4 / tan(0.12) = 3.317 m, so it starts on the ground at y = -2.317.
    - {type: ramp, from: [0.0, -2.317], to: [0.0, 1.0], width: 3.0, base: 0.0, rise: 0.4}
    # Steep ramp, 0.59 rad, onto the +x end: length 0.4 / tan(0.59) = 0.597 m, ground at x = 2.097.
    - {type: ramp, from: [2.097, 1.5], to: [1.5, 1.5], width: 1.0, base: 0.0, rise: 0.4}
    # Ledge 3 x 20 cm, 1.5 cm high, and pit 30 x 30 cm, 2.5 cm deep, on the platform's centre
    # line, where the robot runs once it has turned east after waypoint 1.
    - {type: plateau, min: [-0.22, 1.40], max: [-0.18, 1.60], height: 0.015}
    - {type: pit, min: [0.30, 1.34], max: [0.60, 1.64], depth: 0.025}
    # Bricks on the ground, 40 x 20 cm, one across the middle of each looping segment of the
    # route, heights from 8 to 27 cm (all taller than the 2 cm clearance: impassable, as in the
    # paper).
    - {type: box, min: [1.70, -3.60], max: [2.10, -3.40], top: 0.08}
    - {type: box, min: [0.84, -4.44], max: [1.04, -4.04], top: 0.12}
    - {type: box, min: [-1.10, -4.44], max: [-0.90, -4.04], top: 0.17}
    - {type: box, min: [-2.80, -4.10], max: [-2.60, -3.70], top: 0.22}
    - {type: box, min: [-3.44, -2.80], max: [-3.04, -2.60], top: 0.27}
tasks:
  # The route as consecutive tasks: task i drives from waypoint i to waypoint i + 1 (10 tasks),
  # each pose facing along its segment; the scenario's `route` keeps the waypoints.
  route:
    waypoints:
      - [-1.0, -2.8]   # start on the ground in front of the gentle ramp
      - [-1.0, 1.1]    # 1: up the gentle ramp onto the platform
      - [1.0, 1.5]     # 2: along the platform across the ledge and the pit, to its +x end
      - [0.6, -2.75]   # 3: down the gentle ramp to the ground, beside the steep ramp
      - [1.9, -2.6]    # 4: loops on the ground ...
      - [1.9, -4.4]    # 5: ... across the 8 cm brick
      - [0.0, -4.1]    # 6: ... the 12 cm brick
      - [-2.0, -4.4]   # 7: ... the 17 cm brick
      - [-3.4, -3.4]   # 8: ... the 22 cm brick
      - [-3.1, -2.0]   # 9: ... the 27 cm brick
      - [-1.0, -2.8]   # 10: back to the start
robot: sim_robot
