name: t
terrain:
  size: [4, 4]
  resolution: 0.1
tasks:
  file: tasks_zero_q.xml
