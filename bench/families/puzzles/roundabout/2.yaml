environment:
  min: [0, 0]
  max: [7.56, 7.56]
  obstacles:
    - type: box
      center: [3.78, 3.78]
      size: [1.96, 1.96]
robots:
  - type: unicycle_first_order_0_sphere
    start: [1.33, 1.92, -1.04]
    goal: [6.23, 5.64, -2.68]
  - type: unicycle_first_order_0_sphere
    start: [1.92, 6.23, -2.18]
    goal: [5.64, 1.33, -1.4]
  - type: unicycle_first_order_0_sphere
    start: [5.64, 1.33, 0.98]
    goal: [1.92, 6.23, -2.36]
  - type: unicycle_first_order_0_sphere
    start: [6.23, 5.64, -2.98]
    goal: [1.33, 1.92, 0.34]
