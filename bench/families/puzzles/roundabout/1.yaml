environment:
  min: [0, 0]
  max: [6.85, 6.85]
  obstacles:
    - type: box
      center: [3.425, 3.425]
      size: [2.03, 2.03]
robots:
  - type: unicycle_first_order_0_sphere
    start: [5.65, 4.8, 1.34]
    goal: [1.2, 2.05, 2.81]
  - type: unicycle_first_order_0_sphere
    start: [0.81, 3.62, -1.09]
    goal: [6.04, 3.23, -1.06]
  - type: unicycle_first_order_0_sphere
    start: [2.43, 1, -2.86]
    goal: [4.42, 5.85, 1.1]
  - type: unicycle_first_order_0_sphere
    start: [5.42, 1.73, -0.05]
    goal: [1.43, 5.12, -2.04]
  - type: unicycle_first_order_0_sphere
    start: [2.8, 5.97, 2.25]
    goal: [4.05, 0.88, -2.41]
