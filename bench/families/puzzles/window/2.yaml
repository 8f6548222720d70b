environment:
  min: [0, 0]
  max: [8.51, 5.61]
  obstacles:
    - type: box
      center: [4.26, 4.65]
      size: [0.4, 1.92]
    - type: box
      center: [4.26, 1.255]
      size: [0.4, 2.51]
robots:
  - type: unicycle_first_order_0_sphere
    start: [7.37, 4.34, 1.37]
    goal: [3.22, 3.57, 0.13]
  - type: unicycle_first_order_0_sphere
    start: [3.31, 2.39, 1.07]
    goal: [7.24, 2.96, -0.23]
  - type: unicycle_first_order_0_sphere
    start: [5.66, 1.36, 0.47]
    goal: [1.54, 1.28, -3]
  - type: unicycle_first_order_0_sphere
    start: [0.71, 1.93, 2.35]
    goal: [6.71, 4.35, -1.72]
