# A 20 x 20 m workspace whose box [11, 19] x [8, 12] is walled off but for a 0.76 m door in its
# west wall (y in [9.62, 10.38]), and one robot (a disk of 0.8 m) whose goal lies inside: no
# planner can reach it, so planning runs until its deadline or a cancel. The door (wider than 0.9
# of the robot's diameter) keeps the room from being proved unreachable (cipher/planning/reachability.hpp would prove a room with
# no door unreachable at once, and planning would not even start). Shared by the core, DDS and
# CLI tests (tests/core/test_helpers.hpp, tests/dds/dds_test_helpers.hpp, tests/cli/test_cli.sh).
environment:
  min: [0, 0]
  max: [20, 20]
  obstacles:
    - {type: box, center: [15, 12.5], size: [10, 1]}
    - {type: box, center: [15, 7.5], size: [10, 1]}
    - {type: box, center: [10.5, 11.69], size: [1, 2.62]}
    - {type: box, center: [10.5, 8.31], size: [1, 2.62]}
    - {type: box, center: [19.5, 10], size: [1, 6]}
robots:
  - {type: unicycle_first_order_0_sphere, start: [2, 2, 0], goal: [15, 10, 0]}
