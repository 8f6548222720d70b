environment:
  min: [0, 0]
  max: [8.72, 3.85]
  obstacles:
    - type: box
      center: [4.36, 3.215]
      size: [0.3, 1.27]
    - type: box
      center: [4.36, 0.66]
      size: [0.3, 1.32]
robots:
  - type: unicycle_first_order_0_sphere
    start: [2.74, 2.86, -1.19]
    goal: [7.57, 2.94, 1.92]
  - type: unicycle_first_order_0_sphere
    start: [6.05, 1.61, 1.92]
    goal: [1.13, 1.63, 0.19]
  - type: unicycle_first_order_0_sphere
    start: [6.98, 2.58, -0.48]
    goal: [3.17, 2.68, -1.36]
  - type: unicycle_first_order_0_sphere
    start: [3.51, 0.7, 2.5]
    goal: [5.73, 1.64, -1.4]
