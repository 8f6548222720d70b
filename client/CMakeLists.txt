# cipher_client: the DDS client library (wait for a server, send a goal with progress, future of
# the result, cancel). client.cpp: the public API; client_discovery.cpp: the servers;
# client_goals.cpp: replies, results, timeouts and resubmission; client_codec.cpp: wire results.
add_library(cipher_client STATIC lib/src/client.cpp lib/src/client_codec.cpp lib/src/client_discovery.cpp
                                 lib/src/client_goals.cpp)
target_include_directories(cipher_client PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/lib/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(cipher_client PUBLIC cipher_protocol)
set_target_properties(cipher_client PROPERTIES POSITION_INDEPENDENT_CODE ON)
cipher_warnings(cipher_client)

# The `cipher` command-line tool (plan, validate, render, status, cancel).
add_executable(cipher cli/main.cpp cli/cli_common.cpp cli/export_command.cpp cli/replan_command.cpp)
target_link_libraries(cipher PRIVATE cipher_core cipher_client CLI11::CLI11)
cipher_warnings(cipher)

install(TARGETS cipher_client EXPORT cipherTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS cipher RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY lib/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
