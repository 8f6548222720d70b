environment:
  min: [0, 0]
  max: [6.92, 6.92]
  obstacles:
    - type: box
      center: [3.46, 3.46]
      size: [1.82, 1.82]
robots:
  - type: unicycle_first_order_0_sphere
    start: [4.08, 6.01, 2.06]
    goal: [2.84, 0.91, 1.23]
  - type: unicycle_first_order_0_sphere
    start: [2.84, 0.91, -0.73]
    goal: [4.08, 6.01, 0.78]
  - type: unicycle_first_order_0_sphere
    start: [6.01, 2.84, 2.56]
    goal: [0.91, 4.08, 0.95]
  - type: unicycle_first_order_0_sphere
    start: [0.91, 4.08, 1.89]
    goal: [6.01, 2.84, 2.12]
