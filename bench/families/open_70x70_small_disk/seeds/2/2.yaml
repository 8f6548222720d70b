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
    start: [20.60893397385511, 28.770643139425108, -1.1746164439607418]
    goal: [45.64781277059728, 41.91723891554464, -0.1613270517134482]
  - type: small_disk
    start: [54.87588137316381, 27.31068954147248, -0.032691672975840635]
    goal: [38.424996208360014, 52.65684358937109, -0.9629761884368739]
