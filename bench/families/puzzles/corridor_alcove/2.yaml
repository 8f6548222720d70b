environment:
  min: [0, 0]
  max: [8.17, 3.56]
  obstacles:
    - type: box
      center: [4.085, 0.25]
      size: [8.17, 0.5]
    - type: box
      center: [6.525, 2.58]
      size: [3.29, 1.96]
    - type: box
      center: [1.765, 2.58]
      size: [3.53, 1.96]
    - type: box
      center: [4.205, 3.31]
      size: [1.35, 0.5]
robots:
  - type: unicycle_first_order_0_sphere
    start: [0.6, 1.05, -1.42]
    goal: [7.57, 1.05, 2.19]
  - type: unicycle_first_order_0_sphere
    start: [7.57, 1.05, -1.08]
    goal: [0.6, 1.05, 1.28]
