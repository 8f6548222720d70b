environment:
  min: [0, 0]
  max: [10, 10]
  obstacles:
    - type: box
      center: [8.7, 8.7]
      size: [0.46, 0.46]
    - type: box
      center: [6.85, 8.7]
      size: [0.46, 0.46]
    - type: box
      center: [5, 8.7]
      size: [0.46, 0.46]
    - type: box
      center: [3.15, 8.7]
      size: [0.46, 0.46]
    - type: box
      center: [1.3, 8.7]
      size: [0.46, 0.46]
    - type: box
      center: [8.7, 6.85]
      size: [0.46, 0.46]
    - type: box
      center: [6.85, 6.85]
      size: [0.46, 0.46]
    - type: box
      center: [5, 6.85]
      size: [0.46, 0.46]
    - type: box
      center: [3.15, 6.85]
      size: [0.46, 0.46]
    - type: box
      center: [1.3, 6.85]
      size: [0.46, 0.46]
    - type: box
      center: [8.7, 5]
      size: [0.46, 0.46]
    - type: box
      center: [6.85, 5]
      size: [0.46, 0.46]
    - type: box
      center: [5, 5]
      size: [0.46, 0.46]
    - type: box
      center: [3.15, 5]
      size: [0.46, 0.46]
    - type: box
      center: [1.3, 5]
      size: [0.46, 0.46]
    - type: box
      center: [8.7, 3.15]
      size: [0.46, 0.46]
    - type: box
      center: [6.85, 3.15]
      size: [0.46, 0.46]
    - type: box
      center: [5, 3.15]
      size: [0.46, 0.46]
    - type: box
      center: [3.15, 3.15]
      size: [0.46, 0.46]
    - type: box
      center: [1.3, 3.15]
      size: [0.46, 0.46]
    - type: box
      center: [8.7, 1.3]
      size: [0.46, 0.46]
    - type: box
      center: [6.85, 1.3]
      size: [0.46, 0.46]
    - type: box
      center: [5, 1.3]
      size: [0.46, 0.46]
    - type: box
      center: [3.15, 1.3]
      size: [0.46, 0.46]
    - type: box
      center: [1.3, 1.3]
      size: [0.46, 0.46]
robots:
  - type: unicycle_first_order_0_sphere
    start: [4.075, 2.225, 2.08]
    goal: [5.925, 7.775, 2.31]
  - type: unicycle_first_order_0_sphere
    start: [5.925, 2.225, 0.97]
    goal: [4.075, 7.775, -0.98]
  - type: unicycle_first_order_0_sphere
    start: [2.225, 5.925, -1]
    goal: [7.775, 4.075, -0.48]
  - type: unicycle_first_order_0_sphere
    start: [5.925, 7.775, 1.56]
    goal: [4.075, 2.225, -1.24]
  - type: unicycle_first_order_0_sphere
    start: [4.075, 7.775, -1.42]
    goal: [5.925, 2.225, -0.66]
  - type: unicycle_first_order_0_sphere
    start: [7.775, 4.075, -0.12]
    goal: [2.225, 4.075, -1.14]
  - type: unicycle_first_order_0_sphere
    start: [7.775, 5.925, 1.17]
    goal: [2.225, 5.925, -2.45]
