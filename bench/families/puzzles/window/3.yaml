environment:
  min: [0, 0]
  max: [7.39, 5.76]
  obstacles:
    - type: box
      center: [3.7, 1.375]
      size: [0.58, 2.75]
    - type: box
      center: [3.7, 4.815]
      size: [0.58, 1.89]
robots:
  - type: unicycle_first_order_0_sphere
    start: [0.96, 4.35, -2.5]
    goal: [6.32, 1.49, -1.46]
  - type: unicycle_first_order_0_sphere
    start: [0.87, 2.43, 0.59]
    goal: [6.37, 4.14, 1.8]
  - type: unicycle_first_order_0_sphere
    start: [4.94, 4.99, 1.14]
    goal: [1.27, 1.44, -2.8]
  - type: unicycle_first_order_0_sphere
    start: [6.64, 2.02, 0.35]
    goal: [1.71, 4.81, -1.28]
