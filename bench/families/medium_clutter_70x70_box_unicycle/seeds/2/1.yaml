environment:
  min: [0, 0]
  max: [70, 70]
  obstacles:
    - type: box
      center: [42.6, 57.6]
      size: [11.2, 11.2]
    - type: box
      center: [29.3, 26.5]
      size: [11.2, 11.2]
    - type: box
      center: [62.2, 48.5]
      size: [11.2, 11.2]
    - type: box
      center: [55.8, 29.7]
      size: [11.2, 11.2]
    - type: box
      center: [40.1, 12]
      size: [11.2, 11.2]
robots:
  - type: unicycle_first_order_0
    start: [2.4396383124985017, 3.8238852162161456, 0.2925838229909856]
    goal: [19.01567709374169, 15.487906195834833, 0.2644858739996456]
  - type: unicycle_first_order_0
    start: [34.43346323093477, 36.181391773298955, 0.23287792484248282]
    goal: [63.177463005345444, 58.38889807595391, 2.075903619854736]
