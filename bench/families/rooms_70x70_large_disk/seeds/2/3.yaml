robot_types:
  - name: large_disk
    like: unicycle_first_order_0_sphere
    radius: 1
environment:
  min: [0, 0]
  max: [70, 70]
  obstacles:
    - type: box
      center: [35, 9.8]
      size: [2.8, 19.6]
    - type: box
      center: [35, 60.2]
      size: [2.8, 19.6]
    - type: box
      center: [9.8, 35]
      size: [19.6, 2.8]
    - type: box
      center: [60.2, 35]
      size: [19.6, 2.8]
robots:
  - type: large_disk
    start: [46.49992941052566, 27.010253625310572, 0.9686419849468537]
    goal: [38.904100100240534, 28.53307823296917, 1.9316307857849884]
  - type: large_disk
    start: [68.30257681543216, 17.008545205591787, -0.22369145424376535]
    goal: [7.70529539293831, 17.70079370037059, 2.594391879011777]
