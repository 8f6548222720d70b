# cipher-bench: runs planners over instance sets in isolated child processes, validates every
# plan, writes results.csv, summary.md and SVG plots; also generates seeded instance sets.
add_executable(cipher-bench
  src/main.cpp
  src/generator.cpp
  src/instances.cpp
  src/plot.cpp
  src/report.cpp
  src/runner.cpp
  src/temp_dir.cpp)
target_link_libraries(cipher-bench PRIVATE cipher_core CLI11::CLI11)
target_include_directories(cipher-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
cipher_warnings(cipher-bench)

# End-to-end smoke test: a small benchmark run, its outputs, and the instance generator.
if(CIPHER_BUILD_TESTS)
  add_test(NAME bench.smoke
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/bench/smoke_test.sh $<TARGET_FILE:cipher-bench>
                   ${CIPHER_INSTANCES_DIR})
  set_tests_properties(bench.smoke PROPERTIES TIMEOUT 300)
endif()
