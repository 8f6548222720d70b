environment:
  min: [0, 0]
  max: [8.66, 3.87]
  obstacles:
    - type: box
      center: [4.33, 3.62]
      size: [8.66, 0.5]
    - type: box
      center: [6.98, 1.07]
      size: [3.36, 2.14]
    - type: box
      center: [1.95, 1.07]
      size: [3.9, 2.14]
    - type: box
      center: [4.6, 0.25]
      size: [1.4, 0.5]
robots:
  - type: unicycle_first_order_0_sphere
    start: [0.6, 2.755, 3.13]
    goal: [8.06, 2.755, 3.12]
  - type: unicycle_first_order_0_sphere
    start: [8.06, 2.755, -2.89]
    goal: [0.6, 2.755, 2.33]
