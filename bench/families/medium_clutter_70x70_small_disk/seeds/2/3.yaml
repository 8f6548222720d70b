robot_types:
  - name: small_disk
    like: unicycle_first_order_0_sphere
    radius: 0.1
environment:
  min: [0, 0]
  max: [70, 70]
  obstacles:
    - type: box
      center: [50.6, 12.8]
      size: [11.2, 11.2]
    - type: box
      center: [22.4, 26.9]
      size: [11.2, 11.2]
    - type: box
      center: [6.6, 38.8]
      size: [11.2, 11.2]
    - type: box
      center: [17.2, 57.5]
      size: [11.2, 11.2]
    - type: box
      center: [40, 27.4]
      size: [11.2, 11.2]
robots:
  - type: small_disk
    start: [39.75075761952368, 45.473348252361966, 1.7152425289602489]
    goal: [62.55067647077215, 37.21589132016888, 0.8960416901756503]
  - type: small_disk
    start: [35.084247118629804, 19.03470566496323, 1.840930717398078]
    goal: [37.839718027236174, 10.39878497098974, -2.8527703554574413]
