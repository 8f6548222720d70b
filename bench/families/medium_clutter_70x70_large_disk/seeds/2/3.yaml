robot_types:
  - name: large_disk
    like: unicycle_first_order_0_sphere
    radius: 1
environment:
  min: [0, 0]
  max: [70, 70]
  obstacles:
    - type: box
      center: [14.1, 50.6]
      size: [11.2, 11.2]
    - type: box
      center: [45.4, 12.7]
      size: [11.2, 11.2]
    - type: box
      center: [58.6, 52.3]
      size: [11.2, 11.2]
    - type: box
      center: [18, 19.7]
      size: [11.2, 11.2]
    - type: box
      center: [36.4, 54.9]
      size: [11.2, 11.2]
robots:
  - type: large_disk
    start: [53.037746485068624, 62.79345382593176, -1.0003359031298467]
    goal: [15.296357933409597, 37.27703483411719, 1.9969999766070181]
  - type: large_disk
    start: [27.56136407822399, 12.569592634836939, 1.935560319026746]
    goal: [7.663538135077267, 12.44704912708008, -2.0116339771004252]
