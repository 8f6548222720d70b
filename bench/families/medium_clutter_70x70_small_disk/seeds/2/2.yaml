robot_types:
  - name: small_disk
    like: unicycle_first_order_0_sphere
    radius: 0.1
environment:
  min: [0, 0]
  max: [70, 70]
  obstacles:
    - type: box
      center: [34.2, 27.2]
      size: [11.2, 11.2]
    - type: box
      center: [8.9, 14.9]
      size: [11.2, 11.2]
    - type: box
      center: [28.5, 49.7]
      size: [11.2, 11.2]
    - type: box
      center: [46.2, 51.7]
      size: [11.2, 11.2]
    - type: box
      center: [6, 55]
      size: [11.2, 11.2]
robots:
  - type: small_disk
    start: [53.86560231821258, 14.576575736035593, -2.9495322044167684]
    goal: [37.84144636824025, 36.3013401953636, 0.7002124119086051]
  - type: small_disk
    start: [62.67056365793149, 23.04409961902885, 1.2815185746792528]
    goal: [44.65904910448034, 26.95779175170362, -1.8092064897529054]
