environment:
  min: [0, 0]
  max: [10, 10]
  obstacles:
    - type: box
      center: [1.44, 1.44]
      size: [0.3, 0.3]
    - type: box
      center: [3.22, 1.44]
      size: [0.3, 0.3]
    - type: box
      center: [5, 1.44]
      size: [0.3, 0.3]
    - type: box
      center: [6.78, 1.44]
      size: [0.3, 0.3]
    - type: box
      center: [8.56, 1.44]
      size: [0.3, 0.3]
    - type: box
      center: [1.44, 3.22]
      size: [0.3, 0.3]
    - type: box
      center: [3.22, 3.22]
      size: [0.3, 0.3]
    - type: box
      center: [5, 3.22]
      size: [0.3, 0.3]
    - type: box
      center: [6.78, 3.22]
      size: [0.3, 0.3]
    - type: box
      center: [8.56, 3.22]
      size: [0.3, 0.3]
    - type: box
      center: [1.44, 5]
      size: [0.3, 0.3]
    - type: box
      center: [3.22, 5]
      size: [0.3, 0.3]
    - type: box
      center: [5, 5]
      size: [0.3, 0.3]
    - type: box
      center: [6.78, 5]
      size: [0.3, 0.3]
    - type: box
      center: [8.56, 5]
      size: [0.3, 0.3]
    - type: box
      center: [1.44, 6.78]
      size: [0.3, 0.3]
    - type: box
      center: [3.22, 6.78]
      size: [0.3, 0.3]
    - type: box
      center: [5, 6.78]
      size: [0.3, 0.3]
    - type: box
      center: [6.78, 6.78]
      size: [0.3, 0.3]
    - type: box
      center: [8.56, 6.78]
      size: [0.3, 0.3]
    - type: box
      center: [1.44, 8.56]
      size: [0.3, 0.3]
    - type: box
      center: [3.22, 8.56]
      size: [0.3, 0.3]
    - type: box
      center: [5, 8.56]
      size: [0.3, 0.3]
    - type: box
      center: [6.78, 8.56]
      size: [0.3, 0.3]
    - type: box
      center: [8.56, 8.56]
      size: [0.3, 0.3]
robots:
  - type: unicycle_first_order_0_sphere
    start: [7.67, 5.89, 1.34]
    goal: [2.33, 4.11, -2.68]
  - type: unicycle_first_order_0_sphere
    start: [2.33, 5.89, 0.96]
    goal: [7.67, 4.11, -2.99]
  - type: unicycle_first_order_0_sphere
    start: [5.89, 7.67, -1.03]
    goal: [5.89, 2.33, 2.3]
  - type: unicycle_first_order_0_sphere
    start: [4.11, 7.67, -2.33]
    goal: [4.11, 2.33, 1.42]
  - type: unicycle_first_order_0_sphere
    start: [5.89, 2.33, -1.55]
    goal: [4.11, 7.67, -2.69]
  - type: unicycle_first_order_0_sphere
    start: [4.11, 2.33, -0.94]
    goal: [5.89, 7.67, 0.62]
