# DDS service tests: each test on its own domain id (110+), so ctest -j runs them in parallel.
# Codecs (test_codec_dds), configuration (test_config_dds), the service end to end
# (test_service_dds), hardening, custom robot types, planning threads and replanning (test_replan_dds).
add_executable(cipher_dds_tests test_codec_dds.cpp test_config_dds.cpp test_service_dds.cpp test_hardening.cpp
                                test_robot_types_dds.cpp test_threads_dds.cpp test_replan_dds.cpp)
target_link_libraries(cipher_dds_tests PRIVATE cipher_server cipher_client cipher_dds_support GTest::gtest
                                               GTest::gtest_main)
target_compile_definitions(cipher_dds_tests PRIVATE CIPHER_INSTANCES_DIR="${CIPHER_INSTANCES_DIR}"
                           CIPHER_TEST_DATA_DIR="${CIPHER_TEST_DATA_DIR}"
                           CIPHER_PROFILES_FILE="${PROJECT_SOURCE_DIR}/config/dds/profiles.xml"
                           CIPHER_SERVER_YAML="${PROJECT_SOURCE_DIR}/config/server.yaml"
                           CIPHER_SERVER_EXE="$<TARGET_FILE:cipher-server>")
add_dependencies(cipher_dds_tests cipher-server)
cipher_warnings(cipher_dds_tests)
# Debian's libfastrtps 2.9 itself trips ASan's new-delete-type-mismatch check when a reader is
# deleted (StatisticsReaderImpl, inside the library); that one check is off for these tests.
set(CIPHER_DDS_TEST_ENV "")
if(CIPHER_SANITIZE)
  set(CIPHER_DDS_TEST_ENV "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:halt_on_error=1:new_delete_type_mismatch=0")
endif()
gtest_discover_tests(cipher_dds_tests TEST_PREFIX "dds." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 120 LABELS dds ENVIRONMENT "${CIPHER_DDS_TEST_ENV}")

# DDS-Security: identities made by scripts/security/make-identities.sh in a temp folder per test
# process; domains 200-219.
add_executable(cipher_security_tests test_security.cpp)
target_link_libraries(cipher_security_tests PRIVATE cipher_server cipher_client cipher_dds_support GTest::gtest
                                                    GTest::gtest_main)
target_compile_definitions(cipher_security_tests PRIVATE
                           CIPHER_INSTANCES_DIR="${CIPHER_INSTANCES_DIR}"
                           CIPHER_TEST_DATA_DIR="${CIPHER_TEST_DATA_DIR}"
                           CIPHER_PROFILES_FILE="${PROJECT_SOURCE_DIR}/config/dds/profiles.xml"
                           CIPHER_MAKE_IDENTITIES="${PROJECT_SOURCE_DIR}/scripts/security/make-identities.sh")
cipher_warnings(cipher_security_tests)
gtest_discover_tests(cipher_security_tests TEST_PREFIX "dds." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 120 LABELS dds ENVIRONMENT "${CIPHER_DDS_TEST_ENV}")
