environment:
  min: [0, 0]
  max: [8.1, 5.64]
  obstacles:
    - type: box
      center: [4.045, 4.39]
      size: [0.49, 2.5]
    - type: box
      center: [4.045, 1.01]
      size: [0.49, 2.02]
robots:
  - type: unicycle_first_order_0_sphere
    start: [1.27, 0.73, -0.58]
    goal: [6.26, 4.11, 2.44]
  - type: unicycle_first_order_0_sphere
    start: [5.28, 4.03, 2.01]
    goal: [2.57, 2.76, 2.82]
  - type: unicycle_first_order_0_sphere
    start: [5.41, 0.63, 1.02]
    goal: [2.51, 0.65, -2.01]
  - type: unicycle_first_order_0_sphere
    start: [2.32, 1.15, 2.86]
    goal: [6.28, 0.83, -2.76]
