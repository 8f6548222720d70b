environment:
  min: [0, 0]
  max: [10, 10]
  obstacles:
    - type: box
      center: [8.4, 8.4]
      size: [0.42, 0.42]
    - type: box
      center: [6.7, 8.4]
      size: [0.42, 0.42]
    - type: box
      center: [5, 8.4]
      size: [0.42, 0.42]
    - type: box
      center: [3.3, 8.4]
      size: [0.42, 0.42]
    - type: box
      center: [1.6, 8.4]
      size: [0.42, 0.42]
    - type: box
      center: [8.4, 6.7]
      size: [0.42, 0.42]
    - type: box
      center: [6.7, 6.7]
      size: [0.42, 0.42]
    - type: box
      center: [5, 6.7]
      size: [0.42, 0.42]
    - type: box
      center: [3.3, 6.7]
      size: [0.42, 0.42]
    - type: box
      center: [1.6, 6.7]
      size: [0.42, 0.42]
    - type: box
      center: [8.4, 5]
      size: [0.42, 0.42]
    - type: box
      center: [6.7, 5]
      size: [0.42, 0.42]
    - type: box
      center: [5, 5]
      size: [0.42, 0.42]
    - type: box
      center: [3.3, 5]
      size: [0.42, 0.42]
    - type: box
      center: [1.6, 5]
      size: [0.42, 0.42]
    - type: box
      center: [8.4, 3.3]
      size: [0.42, 0.42]
    - type: box
      center: [6.7, 3.3]
      size: [0.42, 0.42]
    - type: box
      center: [5, 3.3]
      size: [0.42, 0.42]
    - type: box
      center: [3.3, 3.3]
      size: [0.42, 0.42]
    - type: box
      center: [1.6, 3.3]
      size: [0.42, 0.42]
    - type: box
      center: [8.4, 1.6]
      size: [0.42, 0.42]
    - type: box
      center: [6.7, 1.6]
      size: [0.42, 0.42]
    - type: box
      center: [5, 1.6]
      size: [0.42, 0.42]
    - type: box
      center: [3.3, 1.6]
      size: [0.42, 0.42]
    - type: box
      center: [1.6, 1.6]
      size: [0.42, 0.42]
robots:
  - type: unicycle_first_order_0_sphere
    start: [2.45, 5.85, 2.47]
    goal: [7.55, 5.85, 3.09]
  - type: unicycle_first_order_0_sphere
    start: [4.15, 7.55, -1.47]
    goal: [4.15, 2.45, 2.75]
  - type: unicycle_first_order_0_sphere
    start: [7.55, 5.85, -1.02]
    goal: [2.45, 4.15, -0.84]
  - type: unicycle_first_order_0_sphere
    start: [5.85, 2.45, 0.99]
    goal: [4.15, 7.55, -1.49]
  - type: unicycle_first_order_0_sphere
    start: [7.55, 4.15, 2.59]
    goal: [2.45, 5.85, 2.85]
  - type: unicycle_first_order_0_sphere
    start: [2.45, 4.15, 1.45]
    goal: [7.55, 4.15, -3.02]
