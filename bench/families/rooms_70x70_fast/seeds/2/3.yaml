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
  - type: fast_disk
    start: [8.030597709958904, 17.676804301815675, -0.7224244637021124]
    goal: [62.65650393159521, 59.684394965643655, -1.0641026519309826]
  - type: fast_disk
    start: [41.91787100225346, 1.9641161493116481, -2.5242778193386712]
    goal: [26.18860401734719, 33.10585919126921, -0.0963952281314171]
