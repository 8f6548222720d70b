robot_types:
  - name: large_disk
    like: unicycle_first_order_0_sphere
    radius: 1
environment:
  min: [0, 0]
  max: [70, 70]
  obstacles: []
robots:
  - type: large_disk
    start: [56.42635169858773, 61.74363507683801, 1.5459819270130106]
    goal: [41.95964719841869, 34.76386786781337, -2.2941614392694283]
  - type: large_disk
    start: [40.621027796000696, 47.548576201492864, 2.804943988960523]
    goal: [2.3399595723541657, 37.475856625265244, -1.7319026331185732]
