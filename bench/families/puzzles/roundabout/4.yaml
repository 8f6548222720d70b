environment:
  min: [0, 0]
  max: [7.29, 7.29]
  obstacles:
    - type: box
      center: [3.645, 3.645]
      size: [1.85, 1.85]
robots:
  - type: unicycle_first_order_0_sphere
    start: [3.23, 6.31, -1.29]
    goal: [4.06, 0.98, -0.54]
  - type: unicycle_first_order_0_sphere
    start: [6.16, 2.67, -1.28]
    goal: [1.13, 4.62, -2.41]
  - type: unicycle_first_order_0_sphere
    start: [1.13, 4.62, 3.09]
    goal: [6.16, 2.67, -1.02]
  - type: unicycle_first_order_0_sphere
    start: [1.54, 1.95, 2.61]
    goal: [5.75, 5.34, -2.99]
  - type: unicycle_first_order_0_sphere
    start: [5.75, 5.34, 1.39]
    goal: [1.54, 1.95, 3.01]
  - type: unicycle_first_order_0_sphere
    start: [4.06, 0.98, 1.16]
    goal: [3.23, 6.31, -0.44]
