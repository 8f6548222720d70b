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
  - type: unicycle_first_order_0
    start: [33.26643893790617, 28.57987883105784, 0.4750613351533852]
    goal: [18.710118008905226, 15.894285083440042, -1.28765975896083]
  - type: unicycle_first_order_0
    start: [7.56129834439218, 69.2400171985407, 0.9427093388418877]
    goal: [29.013992311301525, 68.7020301998106, 0.6391016090506261]
