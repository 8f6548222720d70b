environment:
  min: [0, 0]
  max: [8.11, 3.75]
  obstacles:
    - type: box
      center: [4.055, 0.25]
      size: [8.11, 0.5]
    - type: box
      center: [1.64, 2.71]
      size: [3.28, 2.08]
    - type: box
      center: [6.345, 2.71]
      size: [3.53, 2.08]
    - type: box
      center: [3.93, 3.5]
      size: [1.3, 0.5]
robots:
  - type: unicycle_first_order_0_sphere
    start: [7.51, 1.085, -0.44]
    goal: [0.6, 1.085, -0.02]
  - type: unicycle_first_order_0_sphere
    start: [0.6, 1.085, 2.68]
    goal: [7.51, 1.085, -1.52]
