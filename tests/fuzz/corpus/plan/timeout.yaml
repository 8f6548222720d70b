status: timeout
planner: "decoupled-rrt"
planning_time_s: 60
dt: 0.1
reason: "deadline reached: robot 3 not placed"
result: []
