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
      center: [12.7, 63.9]
      size: [11.2, 11.2]
    - type: box
      center: [42.2, 59.1]
      size: [11.2, 11.2]
    - type: box
      center: [39, 7.5]
      size: [11.2, 11.2]
    - type: box
      center: [40.1, 41.6]
      size: [11.2, 11.2]
    - type: box
      center: [6.5, 25.1]
      size: [11.2, 11.2]
robots:
  - type: fast_disk
    start: [58.55940685523501, 37.00755524091883, 0.5834634318079686]
    goal: [39.7429283055166, 31.435890947583882, 2.977568218663654]
  - type: fast_disk
    start: [14.890554639808421, 4.798064347925392, 1.171790520130056]
    goal: [67.3829789479029, 19.747415509624766, -1.2187382510460527]
