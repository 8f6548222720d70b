robot_types:
  - name: small_disk
    like: unicycle_first_order_0_sphere
    radius: 0.1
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
  - type: small_disk
    start: [47.79909849115418, 21.822372583472635, -2.7570611130688123]
    goal: [26.579241939744744, 65.58767713301586, -2.0911767614633763]
  - type: small_disk
    start: [7.905453680289804, 59.36612828283087, 2.5722499568295714]
    goal: [66.8750431434739, 10.428968456734005, -0.4269007104823448]
