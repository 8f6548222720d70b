environment:
  min: [0, 0]
  max: [9.21, 3.74]
  obstacles:
    - type: box
      center: [4.605, 0.25]
      size: [9.21, 0.5]
    - type: box
      center: [7.0175, 2.675]
      size: [4.385, 2.13]
    - type: box
      center: [1.7875, 2.675]
      size: [3.575, 2.13]
    - type: box
      center: [4.2, 3.49]
      size: [1.25, 0.5]
robots:
  - type: unicycle_first_order_0_sphere
    start: [5.46, 1.055, -2.28]
    goal: [5.46, 1.055, -2.28]
  - type: unicycle_first_order_0_sphere
    start: [8.61, 1.055, -2.33]
    goal: [0.6, 1.055, -0.46]
