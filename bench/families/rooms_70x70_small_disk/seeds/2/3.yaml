robot_types:
  - name: small_disk
    like: unicycle_first_order_0_sphere
    radius: 0.1
environment:
  min: [0, 0]
  max: [70, 70]
  obstacles:
    - type: box
      center: [35, 9.8]
      size: [2.8, 19.6]
    - type: box
      center: [35, 60.2]
      size: [2.8, 19.6]
    - type: box
      center: [9.8, 35]
      size: [19.6, 2.8]
    - type: box
      center: [60.2, 35]
      size: [19.6, 2.8]
robots:
  - type: small_disk
    start: [11.311339829261446, 43.43424069794257, -1.2714881790706]
    goal: [1.2221086691356076, 49.888090247124666, 2.0613172648028355]
  - type: small_disk
    start: [25.783021441474474, 14.865824718770455, -1.878585180023477]
    goal: [39.12057432529548, 32.03286991061309, 1.7471145240203834]
