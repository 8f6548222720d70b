robot_types:
  - name: small_disk
    like: unicycle_first_order_0_sphere
    radius: 0.1
environment:
  min: [0, 0]
  max: [70, 70]
  obstacles:
    - type: box
      center: [59.4, 31]
      size: [11.2, 11.2]
    - type: box
      center: [15.8, 47.1]
      size: [11.2, 11.2]
    - type: box
      center: [33.4, 12.4]
      size: [11.2, 11.2]
    - type: box
      center: [58.2, 52.1]
      size: [11.2, 11.2]
    - type: box
      center: [11, 33.3]
      size: [11.2, 11.2]
robots:
  - type: small_disk
    start: [36.56475844982091, 65.28224076021786, 1.3058438493258446]
    goal: [39.93340689750671, 62.93732770607042, -0.24305042762528606]
  - type: small_disk
    start: [23.123596886221343, 46.18410086931374, -1.887125658871334]
    goal: [35.885987117547785, 41.62095406748642, -1.632820492238574]
