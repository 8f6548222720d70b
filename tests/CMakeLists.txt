find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE CIPHER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(cipher_tests ${CIPHER_TEST_SOURCES})
target_link_libraries(cipher_tests PRIVATE cipher_core GTest::gtest GTest::gtest_main)
target_include_directories(cipher_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set(CIPHER_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
target_compile_definitions(cipher_tests PRIVATE CIPHER_INSTANCES_DIR="${CIPHER_INSTANCES_DIR}"
                                                CIPHER_TEST_DATA_DIR="${CIPHER_TEST_DATA_DIR}")
cipher_warnings(cipher_tests)
gtest_discover_tests(cipher_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

if(NOT CIPHER_WITH_DDS)
  return()  # the cipher CLI and the service are not built
endif()

# End-to-end checks of the `cipher` executable: exit codes, files written, messages.
add_test(NAME cli.end_to_end
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh $<TARGET_FILE:cipher> ${CIPHER_INSTANCES_DIR}
                 ${CIPHER_TEST_DATA_DIR})
set_tests_properties(cli.end_to_end PROPERTIES TIMEOUT 600)

# The client library's public header keeps Fast DDS out of its users' code (pimpl).
add_test(NAME client.header_without_dds
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/client/check_header.sh ${CMAKE_CXX_COMPILER}
                 ${PROJECT_SOURCE_DIR}/client/lib/include ${PROJECT_SOURCE_DIR}/idl/include
                 ${PROJECT_SOURCE_DIR}/core/include ${EIGEN3_INCLUDE_DIR} ${OMPL_INCLUDE_DIRS})

# The DDS planning service (server, client library), end to end.
add_subdirectory(dds)
