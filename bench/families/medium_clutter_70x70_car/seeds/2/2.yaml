environment:
  min: [0, 0]
  max: [70, 70]
  obstacles:
    - type: box
      center: [25.8, 46]
      size: [11.2, 11.2]
    - type: box
      center: [43.6, 41.9]
      size: [11.2, 11.2]
    - type: box
      center: [63.9, 36.6]
      size: [11.2, 11.2]
    - type: box
      center: [33.8, 20.5]
      size: [11.2, 11.2]
    - type: box
      center: [20, 17.3]
      size: [11.2, 11.2]
robots:
  - type: car_first_order_0
    start: [4.239689185956756, 35.87171647546982, 1.152050296486899]
    goal: [8.999375025242596, 30.961042700488534, -1.0406497884381825]
  - type: car_first_order_0
    start: [47.34282066827866, 18.833946858510025, 2.6858874345122565]
    goal: [25.51361568808479, 66.2192997960223, 1.8463734432289343]
