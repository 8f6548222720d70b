environment:
  min: [0, 0]
  max: [7.93, 4.01]
  obstacles:
    - type: box
      center: [3.965, 0.515]
      size: [0.25, 1.03]
    - type: box
      center: [3.965, 3.17]
      size: [0.25, 1.68]
robots:
  - type: unicycle_first_order_0_sphere
    start: [6.28, 2.05, 1.7]
    goal: [1.08, 2.86, 1.45]
  - type: unicycle_first_order_0_sphere
    start: [1.95, 2.05, 3.01]
    goal: [5.49, 1.36, -1.45]
  - type: unicycle_first_order_0_sphere
    start: [1.06, 1.02, 1.95]
    goal: [6.58, 1.54, -2.31]
  - type: unicycle_first_order_0_sphere
    start: [5.65, 3.2, -0.28]
    goal: [2.66, 2.87, 0.3]
  - type: unicycle_first_order_0_sphere
    start: [2.32, 0.97, 0.56]
    goal: [6.41, 2.66, 1.09]
  - type: unicycle_first_order_0_sphere
    start: [5.19, 1.13, 0.17]
    goal: [2.19, 0.65, 2.2]
