# DDS service tests: each test on its own domain id (110+), so ctest -j runs them in parallel.
add_executable(cipher_dds_tests test_dds.cpp)
target_link_libraries(cipher_dds_tests PRIVATE cipher_server cipher_client GTest::gtest GTest::gtest_main)
target_compile_definitions(cipher_dds_tests PRIVATE CIPHER_INSTANCES_DIR="${CIPHER_INSTANCES_DIR}"
                           CIPHER_PROFILES_FILE="${PROJECT_SOURCE_DIR}/config/dds/profiles.xml"
                           CIPHER_SERVER_YAML="${PROJECT_SOURCE_DIR}/config/server.yaml"
                           CIPHER_SERVER_EXE="$<TARGET_FILE:cipher-server>")
add_dependencies(cipher_dds_tests cipher-server)
cipher_warnings(cipher_dds_tests)
gtest_discover_tests(cipher_dds_tests TEST_PREFIX "dds." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS dds)
