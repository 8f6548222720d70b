robot_types:
  - name: large_disk
    like: unicycle_first_order_0_sphere
    radius: 1
environment:
  min: [0, 0]
  max: [70, 70]
  obstacles:
    - type: box
      center: [57.3, 29.9]
      size: [11.2, 11.2]
    - type: box
      center: [12.5, 57.6]
      size: [11.2, 11.2]
    - type: box
      center: [10.5, 23.7]
      size: [11.2, 11.2]
    - type: box
      center: [55.4, 59]
      size: [11.2, 11.2]
    - type: box
      center: [10.6, 38.6]
      size: [11.2, 11.2]
robots:
  - type: large_disk
    start: [27.87420599167269, 30.65223073178915, 0.3128669988826154]
    goal: [35.56129604204035, 12.090715052144903, 1.196346756971571]
  - type: large_disk
    start: [49.93303715588633, 47.01432388192025, -0.8283256850249483]
    goal: [35.6108557095089, 19.033123224810943, -1.549019695544999]
