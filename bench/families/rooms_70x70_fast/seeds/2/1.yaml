robot_types:
  - name: fast_disk
    like: unicycle_first_order_0_sphere
    radius: 0.4
    v_max: 1.5
    w_max: 1.5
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
  - type: fast_disk
    start: [54.33472361571807, 23.382957247585875, -2.5400315537680838]
    goal: [32.3443702438169, 52.99910065786832, 0.7590683359675818]
  - type: fast_disk
    start: [24.990204954229235, 53.899337933301375, -0.022877752874786328]
    goal: [34.18207230799003, 39.846684311894634, 1.6168185745845358]
