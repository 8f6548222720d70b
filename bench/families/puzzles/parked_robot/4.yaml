environment:
  min: [0, 0]
  max: [9.53, 3.91]
  obstacles:
    - type: box
      center: [4.765, 0.25]
      size: [9.53, 0.5]
    - type: box
      center: [1.9, 2.79]
      size: [3.8, 2.24]
    - type: box
      center: [7.305, 2.79]
      size: [4.45, 2.24]
    - type: box
      center: [4.44, 3.66]
      size: [1.28, 0.5]
robots:
  - type: unicycle_first_order_0_sphere
    start: [2.64, 1.085, -2.12]
    goal: [2.64, 1.085, -2.12]
  - type: unicycle_first_order_0_sphere
    start: [0.6, 1.085, -0.83]
    goal: [8.93, 1.085, 0.46]
