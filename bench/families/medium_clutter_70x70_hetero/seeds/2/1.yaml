environment:
  min: [0, 0]
  max: [70, 70]
  obstacles:
    - type: box
      center: [54, 29.5]
      size: [11.2, 11.2]
    - type: box
      center: [30.3, 18.8]
      size: [11.2, 11.2]
    - type: box
      center: [12.8, 23.6]
      size: [11.2, 11.2]
    - type: box
      center: [34.9, 59.6]
      size: [11.2, 11.2]
    - type: box
      center: [50.7, 60.9]
      size: [11.2, 11.2]
robots:
  - type: double_integrator_0
    start: [46.6555412599162, 5.905479463453422, 0, 0]
    goal: [55.4865203130441, 40.645881847822025, 0, 0]
  - type: single_integrator_0
    start: [10.408059652308964, 41.30136869431838]
    goal: [18.331144029222973, 49.26466446157352]
