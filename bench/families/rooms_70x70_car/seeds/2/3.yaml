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
  - type: car_first_order_0
    start: [63.77212385402423, 52.72274438136673, -0.4559382910064307]
    goal: [21.069912200587833, 16.048898859821012, 2.3134782549223205]
  - type: car_first_order_0
    start: [34.89349786701815, 22.6999000127563, -2.885608357000697]
    goal: [35.321620718041665, 38.383295580510634, -2.9170832965658033]
