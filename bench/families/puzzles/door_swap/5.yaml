environment:
  min: [0, 0]
  max: [8.97, 4.11]
  obstacles:
    - type: box
      center: [4.485, 0.515]
      size: [0.29, 1.03]
    - type: box
      center: [4.485, 3.155]
      size: [0.29, 1.91]
robots:
  - type: unicycle_first_order_0_sphere
    start: [3.28, 0.93, 2.15]
    goal: [7.38, 0.87, 0.69]
  - type: unicycle_first_order_0_sphere
    start: [0.87, 1.89, -1.38]
    goal: [6.78, 1.93, -1.8]
  - type: unicycle_first_order_0_sphere
    start: [5.95, 2.08, 0.69]
    goal: [2.36, 2.05, 0.72]
  - type: unicycle_first_order_0_sphere
    start: [2.83, 2.33, 2.35]
    goal: [6.18, 2.81, -1.06]
  - type: unicycle_first_order_0_sphere
    start: [1, 3.17, 1.87]
    goal: [8.24, 2.36, -0.28]
  - type: unicycle_first_order_0_sphere
    start: [8.01, 2.17, 0.43]
    goal: [0.62, 2.8, -0.61]
  - type: unicycle_first_order_0_sphere
    start: [7.08, 3.03, 0.87]
    goal: [1.64, 2.9, -0.37]
  - type: unicycle_first_order_0_sphere
    start: [5.87, 3.33, -0.35]
    goal: [0.62, 1.43, -1.76]
