# A 20 x 20 m workspace whose box [11, 19] x [8, 12] is sealed off by four walls, and one robot
# whose goal lies inside it: no planner can reach it, so planning runs until its deadline or a
# cancel. Shared by the core, DDS and CLI tests (tests/core/test_helpers.hpp,
# tests/dds/dds_test_helpers.hpp, tests/cli/test_cli.sh).
environment:
  min: [0, 0]
  max: [20, 20]
  obstacles:
    - {type: box, center: [15, 12.5], size: [10, 1]}
    - {type: box, center: [15, 7.5], size: [10, 1]}
    - {type: box, center: [10.5, 10], size: [1, 6]}
    - {type: box, center: [19.5, 10], size: [1, 6]}
robots:
  - {type: unicycle_first_order_0_sphere, start: [2, 2, 0], goal: [15, 10, 0]}
