# cipher_server: the planning service as a library (tests start servers in-process);
# cipher-server: its executable. server.cpp: lifetime and API; server_requests.cpp: goals, cancels
# and result requests; server_replies.cpp: replies and results sent; server_workers.cpp:
# planning; server_status.cpp: ServerStatus; config.cpp: server.yaml.
add_library(cipher_server STATIC src/server.cpp src/server_requests.cpp src/server_plans.cpp src/server_replies.cpp
                                 src/server_workers.cpp src/server_status.cpp src/config.cpp)
target_include_directories(cipher_server PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(cipher_server PUBLIC cipher_protocol PRIVATE yaml-cpp)
cipher_warnings(cipher_server)

add_executable(cipher-server src/main.cpp)
target_link_libraries(cipher-server PRIVATE cipher_server CLI11::CLI11)
cipher_warnings(cipher-server)

install(TARGETS cipher_server EXPORT cipherTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS cipher-server RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
