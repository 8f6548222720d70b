robot_types:
  - name: large_disk
    like: unicycle_first_order_0_sphere
    radius: 1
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
  - type: large_disk
    start: [4.398993067206728, 21.81089462348768, -2.74897485101935]
    goal: [6.423258146829732, 58.84628042289898, 1.3370135786519013]
  - type: large_disk
    start: [53.21070431951458, 56.97706472291097, 1.3467868850990286]
    goal: [27.731723235810882, 1.9888867458012975, -1.7427271450166615]
