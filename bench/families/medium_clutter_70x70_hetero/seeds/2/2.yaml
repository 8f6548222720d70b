environment:
  min: [0, 0]
  max: [70, 70]
  obstacles:
    - type: box
      center: [6.8, 58.7]
      size: [11.2, 11.2]
    - type: box
      center: [23.8, 60.9]
      size: [11.2, 11.2]
    - type: box
      center: [53, 9.4]
      size: [11.2, 11.2]
    - type: box
      center: [6.7, 9.9]
      size: [11.2, 11.2]
    - type: box
      center: [7, 24.7]
      size: [11.2, 11.2]
robots:
  - type: unicycle_second_order_0
    start: [59.946786296636574, 5.113600044272203, -0.9774657009368264, 0, 0]
    goal: [14.006871199411371, 60.1973269505044, -0.9875975753950028, 0, 0]
  - type: car_first_order_0
    start: [15.794143611082252, 21.972346371554746, -0.32097328268250136]
    goal: [60.32799285212649, 62.941819377080265, 2.7649781581402273]
