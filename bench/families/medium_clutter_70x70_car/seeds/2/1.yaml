environment:
  min: [0, 0]
  max: [70, 70]
  obstacles:
    - type: box
      center: [27.5, 28.3]
      size: [11.2, 11.2]
    - type: box
      center: [62.6, 19.6]
      size: [11.2, 11.2]
    - type: box
      center: [53.3, 43.3]
      size: [11.2, 11.2]
    - type: box
      center: [28.2, 10.2]
      size: [11.2, 11.2]
    - type: box
      center: [43.1, 16.6]
      size: [11.2, 11.2]
robots:
  - type: car_first_order_0
    start: [18.606599166805893, 36.948863768674045, -1.1520051259872193]
    goal: [29.378333588808086, 1.4085175136447023, 0.3359429671224996]
  - type: car_first_order_0
    start: [40.50867701399669, 62.39643114672776, -3.14066933405928]
    goal: [4.015356665013296, 49.41419563011055, 0.6648189529076478]
