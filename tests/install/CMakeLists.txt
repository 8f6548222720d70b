# find_package(cipher) from outside: `cmake --install` this build into a prefix inside the build
# tree, then configure, build and run a tiny consumer project (consumer/) against that prefix.
set(CIPHER_CONSUMER_FLAGS "")
if(CIPHER_SANITIZE)
  # The installed static libraries are instrumented; the consumer must link the runtimes.
  set(CIPHER_CONSUMER_FLAGS "-fsanitize=address,undefined")
endif()
add_test(NAME install.find_package_consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_CURRENT_BINARY_DIR}/work
                 ${CIPHER_INSTANCES_DIR}/examples/simple_4_robots.yaml "${CIPHER_CONSUMER_FLAGS}"
                 ${CMAKE_CXX_COMPILER})
set(CIPHER_INSTALL_TEST_ENV "")
if(CIPHER_SANITIZE)
  # The consumer creates a Fast DDS participant: Fast DDS's own new-delete mismatch (see
  # tests/dds/CMakeLists.txt).
  set(CIPHER_INSTALL_TEST_ENV "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:halt_on_error=1:new_delete_type_mismatch=0")
endif()
set_tests_properties(install.find_package_consumer PROPERTIES TIMEOUT 300 LABELS install
                     ENVIRONMENT "${CIPHER_INSTALL_TEST_ENV}")
