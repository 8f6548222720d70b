robot_types:
  - name: tugger
    like: unicycle_first_order_0
    size: [1.2, 0.7]
environment:
  min: [0, 0]
  max: [70, 70]
  obstacles:
    - type: box
      center: [39.7, 51.9]
      size: [11.2, 11.2]
    - type: box
      center: [7.2, 28.9]
      size: [11.2, 11.2]
    - type: box
      center: [62.2, 31.2]
      size: [11.2, 11.2]
    - type: box
      center: [23.9, 23.4]
      size: [11.2, 11.2]
    - type: box
      center: [63.6, 47.3]
      size: [11.2, 11.2]
robots:
  - type: tugger
    start: [3.6185930309067484, 50.73491370832622, -3.0448409631248103]
    goal: [51.72141669871479, 9.394720889254195, -3.1175515776513545]
  - type: tugger
    start: [6.062636984109872, 2.9903683689713363, 2.9603060280846796]
    goal: [54.171635022146376, 4.134035963648441, -0.45138499603892557]
