status: solved
planner: kino-cipher
planning_time_s: 1.5
dt: 0.1
result:
  -
    states: [[1, 1, 0, 0], [1, 1, 0, 0.05], [1.005, 1, 0, 0.1]]
    actions: [[0.5, 0], [0.5, 0]]
