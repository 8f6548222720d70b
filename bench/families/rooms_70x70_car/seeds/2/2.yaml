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
    start: [12.248516938261654, 5.257848819248411, 3.1095929495120167]
    goal: [38.970770349511206, 61.108604405903044, 1.35088441510376]
  - type: car_first_order_0
    start: [38.80633128286681, 64.9054984845401, 1.4407186405394743]
    goal: [55.69401700501663, 64.6268547555219, 1.086363548286922]
