environment:
  min: [0, 0]
  max: [10, 10]
  obstacles:
    - type: box
      center: [8.8, 1.2]
      size: [0.49, 0.49]
    - type: box
      center: [6.9, 1.2]
      size: [0.49, 0.49]
    - type: box
      center: [5, 1.2]
      size: [0.49, 0.49]
    - type: box
      center: [3.1, 1.2]
      size: [0.49, 0.49]
    - type: box
      center: [1.2, 1.2]
      size: [0.49, 0.49]
    - type: box
      center: [8.8, 3.1]
      size: [0.49, 0.49]
    - type: box
      center: [6.9, 3.1]
      size: [0.49, 0.49]
    - type: box
      center: [5, 3.1]
      size: [0.49, 0.49]
    - type: box
      center: [3.1, 3.1]
      size: [0.49, 0.49]
    - type: box
      center: [1.2, 3.1]
      size: [0.49, 0.49]
    - type: box
      center: [8.8, 5]
      size: [0.49, 0.49]
    - type: box
      center: [6.9, 5]
      size: [0.49, 0.49]
    - type: box
      center: [5, 5]
      size: [0.49, 0.49]
    - type: box
      center: [3.1, 5]
      size: [0.49, 0.49]
    - type: box
      center: [1.2, 5]
      size: [0.49, 0.49]
    - type: box
      center: [8.8, 6.9]
      size: [0.49, 0.49]
    - type: box
      center: [6.9, 6.9]
      size: [0.49, 0.49]
    - type: box
      center: [5, 6.9]
      size: [0.49, 0.49]
    - type: box
      center: [3.1, 6.9]
      size: [0.49, 0.49]
    - type: box
      center: [1.2, 6.9]
      size: [0.49, 0.49]
    - type: box
      center: [8.8, 8.8]
      size: [0.49, 0.49]
    - type: box
      center: [6.9, 8.8]
      size: [0.49, 0.49]
    - type: box
      center: [5, 8.8]
      size: [0.49, 0.49]
    - type: box
      center: [3.1, 8.8]
      size: [0.49, 0.49]
    - type: box
      center: [1.2, 8.8]
      size: [0.49, 0.49]
robots:
  - type: unicycle_first_order_0_sphere
    start: [4.05, 7.85, -2.64]
    goal: [5.95, 2.15, 1.67]
  - type: unicycle_first_order_0_sphere
    start: [5.95, 2.15, 2.22]
    goal: [4.05, 7.85, 0.65]
  - type: unicycle_first_order_0_sphere
    start: [2.15, 4.05, 1.7]
    goal: [7.85, 5.95, -1.81]
  - type: unicycle_first_order_0_sphere
    start: [7.85, 4.05, 1.55]
    goal: [2.15, 4.05, 0.49]
  - type: unicycle_first_order_0_sphere
    start: [4.05, 2.15, 2.98]
    goal: [5.95, 7.85, -1.22]
  - type: unicycle_first_order_0_sphere
    start: [2.15, 5.95, 2.58]
    goal: [7.85, 4.05, 0.7]
