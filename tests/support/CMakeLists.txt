# cipher_dds_support: what the DDS tests (tests/dds) and the DDS benchmarks (bench/dds) share:
# problems any planner solves at once (lanes), cipher-server arguments and child processes.
add_library(cipher_dds_support STATIC dds_support.cpp)
target_include_directories(cipher_dds_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cipher_dds_support PUBLIC cipher_core)
cipher_warnings(cipher_dds_support)
