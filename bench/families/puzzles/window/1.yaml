environment:
  min: [0, 0]
  max: [7.81, 5.96]
  obstacles:
    - type: box
      center: [3.905, 1.125]
      size: [0.35, 2.25]
    - type: box
      center: [3.905, 4.705]
      size: [0.35, 2.51]
robots:
  - type: unicycle_first_order_0_sphere
    start: [4.8, 2.64, -0.32]
    goal: [1.53, 1.7, -2.12]
  - type: unicycle_first_order_0_sphere
    start: [0.93, 2.43, 1.47]
    goal: [6.45, 3.9, 2.46]
  - type: unicycle_first_order_0_sphere
    start: [6.95, 0.85, -2.71]
    goal: [2.69, 3.67, 0.38]
  - type: unicycle_first_order_0_sphere
    start: [0.8, 3.56, 0.39]
    goal: [5.77, 1.24, -2.58]
