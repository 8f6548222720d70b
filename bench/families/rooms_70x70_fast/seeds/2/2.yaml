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
    start: [63.596047497637834, 62.27934752042694, -0.5289576290398954]
    goal: [51.42082040882215, 29.407434281860777, -0.4741375693406962]
  - type: fast_disk
    start: [4.2767042498829, 42.605809338469314, 2.014681626910833]
    goal: [9.751697047971689, 10.005484064288918, -1.2809195234890778]
