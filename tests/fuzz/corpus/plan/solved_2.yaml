status: solved
planner: cipher
planning_time_s: 0.0123
dt: 0.1
result:
  -
    states: [[2, 2, 0], [2.05, 2, 0], [2.1, 2.05, 0.25]]
  -
    states: [[28, 2, 3.14159], [27.95, 2, 3.14159]]
