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
    start: [48.769881813102224, 28.20549934995375, -2.1899605925777834]
    goal: [56.01270601223301, 62.77816393420806, -0.9749288801654639]
  - type: fast_disk
    start: [29.301597798396926, 10.897526748945378, -2.175350345461047]
    goal: [59.08563105648645, 10.056404655557113, 1.0578594324842179]
