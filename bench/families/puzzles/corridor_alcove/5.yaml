environment:
  min: [0, 0]
  max: [8.55, 3.65]
  obstacles:
    - type: box
      center: [4.275, 0.25]
      size: [8.55, 0.5]
    - type: box
      center: [1.59, 2.64]
      size: [3.18, 2.02]
    - type: box
      center: [6.49, 2.64]
      size: [4.12, 2.02]
    - type: box
      center: [3.805, 3.4]
      size: [1.25, 0.5]
robots:
  - type: unicycle_first_order_0_sphere
    start: [0.6, 1.065, -1.68]
    goal: [7.95, 1.065, 0.81]
  - type: unicycle_first_order_0_sphere
    start: [7.95, 1.065, -0.16]
    goal: [0.6, 1.065, -1.93]
