environment:
  min: [0, 0]
  max: [10, 10]
  obstacles:
    - type: box
      center: [8.48, 1.52]
      size: [0.34, 0.34]
    - type: box
      center: [6.74, 1.52]
      size: [0.34, 0.34]
    - type: box
      center: [5, 1.52]
      size: [0.34, 0.34]
    - type: box
      center: [3.26, 1.52]
      size: [0.34, 0.34]
    - type: box
      center: [1.52, 1.52]
      size: [0.34, 0.34]
    - type: box
      center: [8.48, 3.26]
      size: [0.34, 0.34]
    - type: box
      center: [6.74, 3.26]
      size: [0.34, 0.34]
    - type: box
      center: [5, 3.26]
      size: [0.34, 0.34]
    - type: box
      center: [3.26, 3.26]
      size: [0.34, 0.34]
    - type: box
      center: [1.52, 3.26]
      size: [0.34, 0.34]
    - type: box
      center: [8.48, 5]
      size: [0.34, 0.34]
    - type: box
      center: [6.74, 5]
      size: [0.34, 0.34]
    - type: box
      center: [5, 5]
      size: [0.34, 0.34]
    - type: box
      center: [3.26, 5]
      size: [0.34, 0.34]
    - type: box
      center: [1.52, 5]
      size: [0.34, 0.34]
    - type: box
      center: [8.48, 6.74]
      size: [0.34, 0.34]
    - type: box
      center: [6.74, 6.74]
      size: [0.34, 0.34]
    - type: box
      center: [5, 6.74]
      size: [0.34, 0.34]
    - type: box
      center: [3.26, 6.74]
      size: [0.34, 0.34]
    - type: box
      center: [1.52, 6.74]
      size: [0.34, 0.34]
    - type: box
      center: [8.48, 8.48]
      size: [0.34, 0.34]
    - type: box
      center: [6.74, 8.48]
      size: [0.34, 0.34]
    - type: box
      center: [5, 8.48]
      size: [0.34, 0.34]
    - type: box
      center: [3.26, 8.48]
      size: [0.34, 0.34]
    - type: box
      center: [1.52, 8.48]
      size: [0.34, 0.34]
robots:
  - type: unicycle_first_order_0_sphere
    start: [5.87, 7.61, 1.19]
    goal: [5.87, 2.39, -0.58]
  - type: unicycle_first_order_0_sphere
    start: [4.13, 7.61, 0.23]
    goal: [4.13, 2.39, -3.1]
  - type: unicycle_first_order_0_sphere
    start: [5.87, 2.39, -1.56]
    goal: [5.87, 7.61, 1.77]
  - type: unicycle_first_order_0_sphere
    start: [2.39, 4.13, -2.02]
    goal: [7.61, 5.87, 2.32]
  - type: unicycle_first_order_0_sphere
    start: [2.39, 5.87, 1.9]
    goal: [7.61, 4.13, -1.84]
  - type: unicycle_first_order_0_sphere
    start: [7.61, 5.87, -3.09]
    goal: [2.39, 4.13, 2.48]
  - type: unicycle_first_order_0_sphere
    start: [4.13, 2.39, -3.03]
    goal: [4.13, 7.61, 1.75]
