# Four robots swapping corners around a central box (FORMATS.md instance file).
environment:
  min: [0.0, 0.0]
  max: [20.0, 20.0]
  obstacles:
    - type: box
      center: [10.0, 10.0]
      size: [4.0, 4.0]
robots:
  - type: unicycle_first_order_0_sphere
    start: [2.0, 2.0, 0.0]
    goal: [18.0, 18.0, 0.0]
  - type: unicycle_first_order_0_sphere
    start: [18.0, 18.0, 3.14]
    goal: [2.0, 2.0, 3.14]
  - type: unicycle_first_order_0_sphere
    start: [2.0, 18.0, 0.0]
    goal: [18.0, 2.0, 0.0]
  - type: unicycle_first_order_0_sphere
    start: [18.0, 2.0, 3.14]
    goal: [2.0, 18.0, 3.14]
