robot_types:
  - name: tugger
    like: unicycle_first_order_0
    size: [1.2, 0.7]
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
  - type: tugger
    start: [57.82564280820513, 49.24210166156013, 1.4596228161766769]
    goal: [58.92019925514541, 21.368648968533673, 1.570068144829209]
  - type: tugger
    start: [22.787028629290408, 3.219583778722534, -1.751642534585617]
    goal: [28.939065114769203, 51.40565920845657, -0.7352967633160921]
