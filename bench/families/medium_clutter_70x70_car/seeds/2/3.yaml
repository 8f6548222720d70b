environment:
  min: [0, 0]
  max: [70, 70]
  obstacles:
    - type: box
      center: [7.7, 29.5]
      size: [11.2, 11.2]
    - type: box
      center: [6.7, 48]
      size: [11.2, 11.2]
    - type: box
      center: [39, 20.2]
      size: [11.2, 11.2]
    - type: box
      center: [34.6, 47.5]
      size: [11.2, 11.2]
    - type: box
      center: [56.1, 36.3]
      size: [11.2, 11.2]
robots:
  - type: car_first_order_0
    start: [23.71666717167658, 13.994286862646012, 0.25573884524661894]
    goal: [61.2832823570554, 66.862025019242, -2.2519984047750246]
  - type: car_first_order_0
    start: [54.5013345957778, 63.33009409898016, 1.016808405867434]
    goal: [66.38357015561175, 5.218506923663223, -0.356127505136985]
