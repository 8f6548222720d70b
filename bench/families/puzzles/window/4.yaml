environment:
  min: [0, 0]
  max: [7.63, 6.17]
  obstacles:
    - type: box
      center: [3.815, 4.765]
      size: [0.33, 2.81]
    - type: box
      center: [3.815, 1.14]
      size: [0.33, 2.28]
robots:
  - type: unicycle_first_order_0_sphere
    start: [1.13, 1.34, 2.74]
    goal: [4.65, 2.83, -3.02]
  - type: unicycle_first_order_0_sphere
    start: [2.93, 4.52, 1.86]
    goal: [6.56, 2.65, 1.21]
  - type: unicycle_first_order_0_sphere
    start: [5.26, 4.18, -1.4]
    goal: [1.65, 1.26, 2.31]
  - type: unicycle_first_order_0_sphere
    start: [5.99, 1.42, -0.7]
    goal: [2.14, 2.22, 0.02]
