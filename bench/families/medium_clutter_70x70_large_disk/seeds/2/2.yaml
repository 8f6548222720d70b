robot_types:
  - name: large_disk
    like: unicycle_first_order_0_sphere
    radius: 1
environment:
  min: [0, 0]
  max: [70, 70]
  obstacles:
    - type: box
      center: [45.4, 23.5]
      size: [11.2, 11.2]
    - type: box
      center: [35.2, 63.8]
      size: [11.2, 11.2]
    - type: box
      center: [58.6, 18.9]
      size: [11.2, 11.2]
    - type: box
      center: [7.2, 37]
      size: [11.2, 11.2]
    - type: box
      center: [53.7, 52.8]
      size: [11.2, 11.2]
robots:
  - type: large_disk
    start: [35.56250307145933, 2.790661092537288, 2.5372134135672244]
    goal: [7.04246059523882, 15.728442074950339, -2.1080140221638044]
  - type: large_disk
    start: [61.628851510284605, 38.79181204680423, -1.758053903777062]
    goal: [62.36775377952932, 61.70013432325047, -2.5302122759766217]
