environment:
  min: [0, 0]
  max: [8.25, 3.91]
  obstacles:
    - type: box
      center: [4.125, 0.805]
      size: [0.35, 1.61]
    - type: box
      center: [4.125, 3.35]
      size: [0.35, 1.12]
robots:
  - type: unicycle_first_order_0_sphere
    start: [2.18, 2.48, 1.69]
    goal: [7.48, 1.14, -2.8]
  - type: unicycle_first_order_0_sphere
    start: [5.24, 0.61, -2.83]
    goal: [2.8, 2.58, 1.49]
  - type: unicycle_first_order_0_sphere
    start: [0.92, 1.38, -1.47]
    goal: [5.88, 2.7, -0.87]
  - type: unicycle_first_order_0_sphere
    start: [7.11, 1.96, -2.79]
    goal: [3.01, 1, -0.34]
