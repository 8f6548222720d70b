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
    start: [39.297889320008494, 11.956256996493087, 2.9357922526893994]
    goal: [10.078703048818156, 20.90172408922159, 0.3785224108795444]
  - type: unicycle_first_order_0
    start: [44.87999309108776, 34.70705641232961, 2.1496510059996776]
    goal: [29.561589747142357, 64.90815925845942, 3.024108207829645]
