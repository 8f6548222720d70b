environment:
  min: [0, 0]
  max: [70, 70]
  obstacles:
    - type: box
      center: [40.7, 52.8]
      size: [11.2, 11.2]
    - type: box
      center: [23.6, 55.5]
      size: [11.2, 11.2]
    - type: box
      center: [15.7, 35]
      size: [11.2, 11.2]
    - type: box
      center: [62.9, 37.3]
      size: [11.2, 11.2]
    - type: box
      center: [38.9, 21.7]
      size: [11.2, 11.2]
robots:
  - type: unicycle_first_order_0
    start: [36.871852518696144, 13.981320631391641, -2.9164700412667073]
    goal: [5.264402635569294, 42.114535808708965, 3.091907667060066]
  - type: unicycle_first_order_0
    start: [64.42190665220765, 24.05571244033555, -2.062486969221584]
    goal: [19.493338190299127, 2.1931137581095386, -0.2446575171112002]
