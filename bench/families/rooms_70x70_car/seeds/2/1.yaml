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
  - type: car_first_order_0
    start: [54.552776298937516, 49.70724985562069, -0.36143379581893376]
    goal: [60.53200802097129, 9.271803483084843, 1.1625912531592366]
  - type: car_first_order_0
    start: [39.051336850684216, 36.75900395159709, -1.8044781990876684]
    goal: [3.41266652580927, 27.969869730944502, 2.8305640931063207]
