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
  - type: unicycle_first_order_0
    start: [40.79113869078114, 33.448935516325804, 0.4023770512431719]
    goal: [63.73781130952809, 14.96083024036169, -1.0658135386205903]
  - type: unicycle_first_order_0_sphere
    start: [68.1874842793777, 55.27470657993083, -0.49599480794952777]
    goal: [67.99835829728033, 13.961320145602844, 0.5422403405156118]
