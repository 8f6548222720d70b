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
    start: [15.681923766244969, 6.1624658323159025, -2.012897185320469]
    goal: [35.99900832119303, 30.006628542757788, 2.421985377453958]
  - type: fast_disk
    start: [51.86846839898826, 41.39181357061203, 1.9101975611541144]
    goal: [43.335065232753365, 54.6098021125574, -0.517693674547052]
