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
    start: [60.13420017949607, 14.834764666762357, 2.657153958840772]
    goal: [57.05572512040997, 12.23345940026428, 2.8767290056092865]
  - type: large_disk
    start: [49.21323439298811, 1.612997175237683, -0.6523465371082597]
    goal: [3.258239289575898, 66.05063102789444, -0.7297368256098058]
