environment:
  min: [0, 0]
  max: [8.72, 3.89]
  obstacles:
    - type: box
      center: [4.36, 0.49]
      size: [0.26, 0.98]
    - type: box
      center: [4.36, 2.995]
      size: [0.26, 1.79]
robots:
  - type: unicycle_first_order_0_sphere
    start: [6.24, 3.04, -0.24]
    goal: [2.46, 2.64, 0.48]
  - type: unicycle_first_order_0_sphere
    start: [8.04, 1.46, 1.8]
    goal: [0.69, 1.41, -1.36]
  - type: unicycle_first_order_0_sphere
    start: [5.83, 1.3, 1.76]
    goal: [1.66, 0.77, -2.69]
  - type: unicycle_first_order_0_sphere
    start: [0.75, 2.96, 2.89]
    goal: [5.81, 0.85, -0.81]
  - type: unicycle_first_order_0_sphere
    start: [1.75, 2.81, 0.44]
    goal: [5.33, 2.83, -2.29]
  - type: unicycle_first_order_0_sphere
    start: [2.76, 3.29, -2.6]
    goal: [7.39, 2.96, -1.2]
