robot_types:
  - name: fast_disk
    like: unicycle_first_order_0_sphere
    radius: 0.4
    v_max: 1.5
    w_max: 1.5
environment:
  min: [0, 0]
  max: [70, 70]
  obstacles:
    - type: box
      center: [32.2, 31.9]
      size: [11.2, 11.2]
    - type: box
      center: [57.9, 40.4]
      size: [11.2, 11.2]
    - type: box
      center: [44, 50.5]
      size: [11.2, 11.2]
    - type: box
      center: [9.1, 44.1]
      size: [11.2, 11.2]
    - type: box
      center: [8.1, 19.4]
      size: [11.2, 11.2]
robots:
  - type: fast_disk
    start: [11.146476389757506, 30.056972870926348, 1.1226714044379396]
    goal: [36.17571217498503, 45.74949154126566, -1.3589349828287394]
  - type: fast_disk
    start: [68.6344042222318, 20.604801354164607, -1.6195107938361635]
    goal: [14.099444558575348, 54.26478676716571, 0.5569174084658806]
