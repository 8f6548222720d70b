robot_types:
  - name: fast_disk
    like: unicycle_first_order_0_sphere
    radius: 0.4
    v_max: 1.5
    w_max: 1.5
environment:
  min: [0, 0]
  max: [70, 70]
  obstacles: []
robots:
  - type: fast_disk
    start: [10.751140530939288, 46.836951254590964, -1.7872687240977656]
    goal: [41.37572099104073, 27.35242897613008, 0.6710444052532334]
  - type: fast_disk
    start: [10.767573504384464, 42.752174589266296, 0.6564455072829696]
    goal: [28.705840300927594, 45.393679287159884, 0.2745678620419616]
