environment:
  min: [0, 0]
  max: [9.83, 3.77]
  obstacles:
    - type: box
      center: [4.915, 3.52]
      size: [9.83, 0.5]
    - type: box
      center: [7.525, 1.05]
      size: [4.61, 2.1]
    - type: box
      center: [1.96, 1.05]
      size: [3.92, 2.1]
    - type: box
      center: [4.57, 0.25]
      size: [1.3, 0.5]
robots:
  - type: unicycle_first_order_0_sphere
    start: [3.07, 2.685, -3.11]
    goal: [3.07, 2.685, -3.11]
  - type: unicycle_first_order_0_sphere
    start: [9.23, 2.685, -1.21]
    goal: [0.6, 2.685, 0.83]
