# A project outside the Cipher tree, using the installed package.
cmake_minimum_required(VERSION 3.22)
project(cipher_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(cipher 0.1 REQUIRED)
add_executable(cipher_consumer main.cpp)
target_link_libraries(cipher_consumer PRIVATE cipher::cipher_client cipher::cipher_core)
