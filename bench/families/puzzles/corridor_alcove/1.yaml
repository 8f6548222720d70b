environment:
  min: [0, 0]
  max: [8.12, 3.65]
  obstacles:
    - type: box
      center: [4.06, 3.4]
      size: [8.12, 0.5]
    - type: box
      center: [6.07, 0.98]
      size: [4.1, 1.96]
    - type: box
      center: [1.38, 0.98]
      size: [2.76, 1.96]
    - type: box
      center: [3.39, 0.25]
      size: [1.26, 0.5]
robots:
  - type: unicycle_first_order_0_sphere
    start: [0.6, 2.555, 2.81]
    goal: [7.52, 2.555, -0.61]
  - type: unicycle_first_order_0_sphere
    start: [7.52, 2.555, -1.66]
    goal: [0.6, 2.555, 0.65]
