robot_types:
  - name: small_disk
    like: unicycle_first_order_0_sphere
    radius: 0.1
environment:
  min: [0, 0]
  max: [70, 70]
  obstacles: []
robots:
  - type: small_disk
    start: [8.614958734514847, 32.833274418672765, 0.550032190238217]
    goal: [43.70129832695462, 16.868292492385024, -2.24762540645262]
  - type: small_disk
    start: [17.434117589160913, 32.025625997005854, 1.6672460038180654]
    goal: [37.80306679424895, 20.390308389909045, -1.0497524776529397]
