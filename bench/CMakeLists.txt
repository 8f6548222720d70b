# cipher-bench: runs planners over instance sets in isolated child processes, validates every
# plan, writes results.csv, summary.md and SVG plots; also generates seeded instance sets.
# The instance generator is a library of its own so that its tests can link it: fleets and the
# instance kinds (generator.cpp), crowded families (generator_crowded.cpp), puzzles
# (generator_puzzles.cpp).
add_library(cipher_bench_generator STATIC src/generator.cpp src/generator_crowded.cpp
                                          src/generator_puzzles.cpp)
target_link_libraries(cipher_bench_generator PUBLIC cipher_core)
target_include_directories(cipher_bench_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
cipher_warnings(cipher_bench_generator)

add_executable(cipher-bench
  src/main.cpp
  src/instances.cpp
  src/lifelong.cpp
  src/lifelong_report.cpp
  src/plot.cpp
  src/report.cpp
  src/replan_bench.cpp
  src/runner.cpp
  src/simulate.cpp
  src/temp_dir.cpp)
target_link_libraries(cipher-bench PRIVATE cipher_bench_generator cipher_core CLI11::CLI11)
target_include_directories(cipher-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_BINARY_DIR}/generated)
# The commit the sources are at (results.csv's commit column): looked up at every build
# (cmake/commit.cmake), the header rewritten only when it changes.
add_custom_target(cipher_bench_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/cipher_commit.hpp
          -P ${PROJECT_SOURCE_DIR}/cmake/commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/cipher_commit.hpp
  COMMENT "cipher-bench: commit of the sources")
add_dependencies(cipher-bench cipher_bench_commit)
cipher_warnings(cipher-bench)

# End-to-end smoke test: a small benchmark run, its outputs, and the instance generator.
if(CIPHER_BUILD_TESTS)
  add_test(NAME bench.smoke
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/bench/smoke_test.sh $<TARGET_FILE:cipher-bench>
                   ${CIPHER_INSTANCES_DIR})
  set_tests_properties(bench.smoke PROPERTIES TIMEOUT 300)
  # Lifelong replanning: a small run of `cipher-bench lifelong`, safe, tasks done, files written.
  add_test(NAME bench.lifelong
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/bench/lifelong_test.sh $<TARGET_FILE:cipher-bench>)
  set_tests_properties(bench.lifelong PROPERTIES TIMEOUT 300)

  # The generator's fleets, crowded families and puzzles: unit tests (gtest), and the command line
  # (generate, generate-set; generate-crowded[-set], generate-puzzle[-set]).
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(cipher_bench_tests ${PROJECT_SOURCE_DIR}/tests/bench/test_generator_fleets.cpp
                                  ${PROJECT_SOURCE_DIR}/tests/bench/test_generator_crowded.cpp)
  target_link_libraries(cipher_bench_tests PRIVATE cipher_bench_generator GTest::gtest GTest::gtest_main)
  target_compile_definitions(cipher_bench_tests
                             PRIVATE CIPHER_BENCH_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/bench/data")
  cipher_warnings(cipher_bench_tests)
  gtest_discover_tests(cipher_bench_tests TEST_PREFIX "bench." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
  add_test(NAME bench.fleets_cli
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/bench/fleets_test.sh $<TARGET_FILE:cipher-bench>)
  set_tests_properties(bench.fleets_cli PROPERTIES TIMEOUT 120)
  add_test(NAME bench.generators_cli
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/bench/generators_cli_test.sh $<TARGET_FILE:cipher-bench>)
  set_tests_properties(bench.generators_cli PROPERTIES TIMEOUT 120)
endif()
