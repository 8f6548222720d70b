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
    start: [19.561592160437666, 40.19544602332527, 3.0620690856826354]
    goal: [41.19030543004776, 46.87285339364153, -1.4889498385936524]
  - type: unicycle_first_order_0
    start: [48.28388438280952, 7.732152938570997, -1.7052459711196797]
    goal: [66.45682720961362, 24.852621505257783, -0.023195125015694096]
