name: t
terrain:
  size: [4, 4]
  resolution: 0.1
tasks:
  list:
    - {start: [-1, -1], goal: [1, 1]}
robot: robot_low_com
