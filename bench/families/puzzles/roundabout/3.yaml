environment:
  min: [0, 0]
  max: [6.48, 6.48]
  obstacles:
    - type: box
      center: [3.24, 3.24]
      size: [2.15, 2.15]
robots:
  - type: unicycle_first_order_0_sphere
    start: [3.62, 5.68, -2.84]
    goal: [2.86, 0.8, 2.69]
  - type: unicycle_first_order_0_sphere
    start: [0.94, 2.35, -2.06]
    goal: [5.54, 4.13, -2.59]
  - type: unicycle_first_order_0_sphere
    start: [5.16, 1.69, 3.11]
    goal: [1.32, 4.79, -2.28]
  - type: unicycle_first_order_0_sphere
    start: [5.54, 4.13, -0.44]
    goal: [0.94, 2.35, -2.82]
  - type: unicycle_first_order_0_sphere
    start: [2.86, 0.8, -0.21]
    goal: [3.62, 5.68, -1.59]
  - type: unicycle_first_order_0_sphere
    start: [1.32, 4.79, 0.45]
    goal: [5.16, 1.69, 0.26]
