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
    start: [42.09692680452411, 22.25646826721174, 1.3516704950171423]
    goal: [30.74996069257746, 28.764467934574654, 0.293146949773158]
  - type: unicycle_second_order_0
    start: [31.042560173300952, 5.771504916296006, 0.18183289086747667, 0, 0]
    goal: [46.768805201393626, 11.598065399092972, -1.436033162745868, 0, 0]
