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
    start: [31.55592288856682, 55.90911016544721, 0.2878880851090515]
    goal: [15.10747346220953, 66.26515452195673, -2.3660256349581]
  - type: tugger
    start: [8.609229985674391, 57.97018948705946, 0.06161891955331944]
    goal: [53.34688220505186, 38.45790898972811, -2.944547580737519]
