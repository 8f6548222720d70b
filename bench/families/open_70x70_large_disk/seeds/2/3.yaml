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
    start: [63.64758405828962, 21.501667235517353, -1.474099928876987]
    goal: [6.549902072930315, 24.872749921220855, -0.140140772758925]
  - type: large_disk
    start: [49.90230105718202, 14.18132502212058, -0.5875110229240068]
    goal: [63.317469741302304, 6.932280019699222, -0.9707931027230745]
