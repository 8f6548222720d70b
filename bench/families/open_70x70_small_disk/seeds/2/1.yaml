robot_types:
  - name: small_disk
    like: unicycle_first_order_0_sphere
    radius: 0.1
environment:
  min: [0, 0]
  max: [70, 70]
  obstacles: []
robots:
  - type: small_disk
    start: [7.163250265513841, 40.44722332591774, -2.37806293912948]
    goal: [18.040773012542697, 18.029240972133028, -2.1137111433422797]
  - type: small_disk
    start: [46.59324415912956, 24.490232508614532, 2.8920357331930484]
    goal: [46.1915197187529, 67.24305167588717, -1.0192637728130256]
