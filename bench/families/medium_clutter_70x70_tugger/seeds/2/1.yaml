robot_types:
  - name: tugger
    like: unicycle_first_order_0
    size: [1.2, 0.7]
environment:
  min: [0, 0]
  max: [70, 70]
  obstacles:
    - type: box
      center: [34.5, 34]
      size: [11.2, 11.2]
    - type: box
      center: [35, 11.5]
      size: [11.2, 11.2]
    - type: box
      center: [15.2, 26.8]
      size: [11.2, 11.2]
    - type: box
      center: [61.1, 12.7]
      size: [11.2, 11.2]
    - type: box
      center: [30.2, 55.7]
      size: [11.2, 11.2]
robots:
  - type: tugger
    start: [67.85426324029139, 16.57141587794141, -0.31267901596913106]
    goal: [55.57025982235592, 22.706403011733663, 1.0901735799211751]
  - type: tugger
    start: [41.234220451202745, 17.99459501587885, 1.9008082037158918]
    goal: [64.86004710512445, 24.02925362475125, -0.9184169238645756]
