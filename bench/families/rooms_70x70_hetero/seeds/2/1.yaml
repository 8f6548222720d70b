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
  - type: unicycle_second_order_0
    start: [43.22825668359421, 31.37763926988273, 1.3058092557027585, 0, 0]
    goal: [8.289122790205655, 13.15619084230387, 0.9936139326208941, 0, 0]
  - type: unicycle_first_order_0_sphere
    start: [60.04509488473576, 68.88514577889525, -0.22674623238888048]
    goal: [38.383329392174446, 50.8595228242825, -3.0674034259349248]
