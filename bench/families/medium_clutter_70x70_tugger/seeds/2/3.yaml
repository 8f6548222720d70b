robot_types:
  - name: tugger
    like: unicycle_first_order_0
    size: [1.2, 0.7]
environment:
  min: [0, 0]
  max: [70, 70]
  obstacles:
    - type: box
      center: [51.5, 48.9]
      size: [11.2, 11.2]
    - type: box
      center: [33.8, 57.6]
      size: [11.2, 11.2]
    - type: box
      center: [26.4, 44]
      size: [11.2, 11.2]
    - type: box
      center: [9.9, 32.4]
      size: [11.2, 11.2]
    - type: box
      center: [53.3, 6.1]
      size: [11.2, 11.2]
robots:
  - type: tugger
    start: [55.20520594554752, 68.79960659691949, -0.1325783606518134]
    goal: [65.29955394324965, 59.85507206052749, 2.7316326141373475]
  - type: tugger
    start: [3.356365390271869, 31.306284606732586, -0.39891901268340657]
    goal: [30.643162236932834, 4.642900561920654, 0.01756388202524528]
