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
      center: [56.1, 23.9]
      size: [11.2, 11.2]
    - type: box
      center: [40.3, 27.9]
      size: [11.2, 11.2]
    - type: box
      center: [14.7, 61.5]
      size: [11.2, 11.2]
    - type: box
      center: [41.9, 48.6]
      size: [11.2, 11.2]
    - type: box
      center: [20.7, 15.4]
      size: [11.2, 11.2]
robots:
  - type: fast_disk
    start: [41.73281956313063, 55.2161384109394, -2.5819530189876314]
    goal: [64.43427402296396, 53.47899394368069, 2.1232201802777597]
  - type: fast_disk
    start: [9.399019210157658, 12.399482271292083, -0.22273985307267186]
    goal: [54.81619665348748, 10.762143553987855, 1.0265628303488272]
