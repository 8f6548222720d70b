# The `cipher` command-line tool (plan, validate, render).
add_executable(cipher cli/main.cpp)
target_link_libraries(cipher PRIVATE cipher_core CLI11::CLI11)
cipher_warnings(cipher)
