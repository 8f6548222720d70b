environment:
  min: [0, 0]
  max: [9.56, 3.94]
  obstacles:
    - type: box
      center: [4.78, 0.25]
      size: [9.56, 0.5]
    - type: box
      center: [7.5, 2.835]
      size: [4.12, 2.21]
    - type: box
      center: [2.09, 2.835]
      size: [4.18, 2.21]
    - type: box
      center: [4.81, 3.69]
      size: [1.26, 0.5]
robots:
  - type: unicycle_first_order_0_sphere
    start: [8.96, 1.115, -0.38]
    goal: [0.6, 1.115, -2.62]
  - type: unicycle_first_order_0_sphere
    start: [6.27, 1.115, 2.39]
    goal: [6.27, 1.115, 2.39]
