environment:
  min: [0, 0]
  max: [8.96, 3.92]
  obstacles:
    - type: box
      center: [4.48, 3.67]
      size: [8.96, 0.5]
    - type: box
      center: [7.06, 1.115]
      size: [3.8, 2.23]
    - type: box
      center: [1.95, 1.115]
      size: [3.9, 2.23]
    - type: box
      center: [4.53, 0.25]
      size: [1.26, 0.5]
robots:
  - type: unicycle_first_order_0_sphere
    start: [8.36, 2.825, 1.65]
    goal: [0.6, 2.825, -1.35]
  - type: unicycle_first_order_0_sphere
    start: [6.05, 2.825, 0.5]
    goal: [6.05, 2.825, 0.5]
