# cipher-dds-bench: loopback benchmark of the DDS service (not a test; see server/README.md).
add_executable(cipher-dds-bench loopback_bench.cpp)
# cipher_dds_support (tests/support: lanes(), ChildServer) is shared with the DDS tests.
target_link_libraries(cipher-dds-bench PRIVATE cipher_client cipher_dds_support CLI11::CLI11)
target_compile_definitions(cipher-dds-bench PRIVATE CIPHER_SERVER_EXE="$<TARGET_FILE:cipher-server>"
                           CIPHER_PROFILES_FILE="${PROJECT_SOURCE_DIR}/config/dds/profiles.xml")
add_dependencies(cipher-dds-bench cipher-server)
cipher_warnings(cipher-dds-bench)

# cipher-dds-soak: server memory over many goals (not a test; numbers in server/README.md).
add_executable(cipher-dds-soak soak_bench.cpp)
target_link_libraries(cipher-dds-soak PRIVATE cipher_client cipher_dds_support CLI11::CLI11)
target_compile_definitions(cipher-dds-soak PRIVATE CIPHER_SERVER_EXE="$<TARGET_FILE:cipher-server>"
                           CIPHER_PROFILES_FILE="${PROJECT_SOURCE_DIR}/config/dds/profiles.xml")
add_dependencies(cipher-dds-soak cipher-server)
cipher_warnings(cipher-dds-soak)
