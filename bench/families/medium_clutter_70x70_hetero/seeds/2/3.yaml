environment:
  min: [0, 0]
  max: [70, 70]
  obstacles:
    - type: box
      center: [52.9, 48.4]
      size: [11.2, 11.2]
    - type: box
      center: [7.7, 45.9]
      size: [11.2, 11.2]
    - type: box
      center: [57.1, 15.6]
      size: [11.2, 11.2]
    - type: box
      center: [51.7, 32.1]
      size: [11.2, 11.2]
    - type: box
      center: [12.2, 18]
      size: [11.2, 11.2]
robots:
  - type: single_integrator_0
    start: [65.78592872664207, 42.6413006590471]
    goal: [9.04236453605013, 36.87392865819199]
  - type: double_integrator_0
    start: [7.383211367240512, 61.74438951745608, 0, 0]
    goal: [33.87987560814289, 62.16248887207128, 0, 0]
