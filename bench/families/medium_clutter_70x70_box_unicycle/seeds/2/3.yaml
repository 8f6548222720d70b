environment:
  min: [0, 0]
  max: [70, 70]
  obstacles:
    - type: box
      center: [26, 27.7]
      size: [11.2, 11.2]
    - type: box
      center: [44.4, 37.7]
      size: [11.2, 11.2]
    - type: box
      center: [62.8, 47.2]
      size: [11.2, 11.2]
    - type: box
      center: [43.8, 10.7]
      size: [11.2, 11.2]
    - type: box
      center: [8.4, 58.7]
      size: [11.2, 11.2]
robots:
  - type: unicycle_first_order_0
    start: [45.95337975509862, 2.1447197867512817, 0.7250068895687969]
    goal: [60.01961156010807, 56.41516486169287, -0.12456442276594304]
  - type: unicycle_first_order_0
    start: [47.69268898521388, 53.74847325739527, 2.302272348985043]
    goal: [49.51548088066286, 67.1892391867191, -2.9780512756185806]
