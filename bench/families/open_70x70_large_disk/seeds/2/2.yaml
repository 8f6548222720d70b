robot_types:
  - name: large_disk
    like: unicycle_first_order_0_sphere
    radius: 1
environment:
  min: [0, 0]
  max: [70, 70]
  obstacles: []
robots:
  - type: large_disk
    start: [11.648124129789275, 33.95107974383633, -0.6024416572025602]
    goal: [54.144784202886136, 43.256611496426345, 0.18429765749849958]
  - type: large_disk
    start: [26.180829857087563, 32.65921415191498, 0.8008501071595973]
    goal: [19.23395925438094, 11.555854476229918, 1.675307268708841]
