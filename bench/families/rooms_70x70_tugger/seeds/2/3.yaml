robot_types:
  - name: tugger
    like: unicycle_first_order_0
    size: [1.2, 0.7]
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
  - type: tugger
    start: [68.06176164178011, 15.081876430061856, 2.3574091764694938]
    goal: [42.2451373228176, 47.7715149374262, -1.0626753152923145]
  - type: tugger
    start: [68.79942063446364, 60.19094625201885, 2.2609693432039357]
    goal: [43.80891311107185, 41.45925981541152, 0.3246613111405958]
