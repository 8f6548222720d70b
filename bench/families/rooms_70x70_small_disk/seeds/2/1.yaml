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
    start: [29.618208083596414, 49.45665548757996, -1.1409457068901339]
    goal: [16.05804560474643, 16.809269340534083, 0.4813530489188671]
  - type: small_disk
    start: [56.634773776150894, 26.25987309958335, -0.3637826122917933]
    goal: [67.00208120147195, 8.685003617693415, 2.3246191074792186]
