cmake_minimum_required(VERSION 3.22)
project(cipher VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(CIPHER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CIPHER_BUILD_TESTS "Build the unit tests" ON)
option(CIPHER_BUILD_BENCH "Build the benchmarks (bench/, bench/dds/) and their smoke test" ON)
option(CIPHER_WITH_DDS
       "Build the DDS service (idl/, server/, client/ with the cipher CLI) and its tests; OFF: the planning core, its tests and cipher-bench only, without Fast DDS"
       ON)
option(CIPHER_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang only; see tests/fuzz/README.md)" OFF)
set(CIPHER_INSTANCES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/instances"
    CACHE PATH "Benchmark instances used by tests")

include(cmake/CipherWarnings.cmake)
include(GNUInstallDirs)

if(CIPHER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(CIPHER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CIPHER_FUZZ needs clang (libFuzzer), but the C++ compiler is "
                        "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER}: configure a fresh build directory "
                        "with CC=clang CXX=clang++ (scripts/fuzz.sh does)")
  endif()
  # Every project library gets libFuzzer's coverage instrumentation and the sanitizers; only the
  # harnesses link libFuzzer itself (tests/fuzz/CMakeLists.txt). With CIPHER_SANITIZE too (what
  # CI does, scripts/test.sh) one build serves both the sanitizer test run and the harnesses: the
  # tests link the coverage hooks' defaults from the sanitizer runtime.
  add_compile_options(-fsanitize=fuzzer-no-link)
  if(NOT CIPHER_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
  endif()
endif()

find_package(ompl REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
if(CIPHER_WITH_DDS)
  find_package(fastcdr REQUIRED)
  find_package(fastrtps REQUIRED)
endif()

add_subdirectory(core)
if(CIPHER_WITH_DDS)
  # The DDS service: wire types, server, client library and CLI.
  add_subdirectory(idl)
  add_subdirectory(server)
  add_subdirectory(client)
  # What the DDS tests and the DDS benchmarks share (library cipher_dds_support).
  if(CIPHER_BUILD_TESTS OR CIPHER_BUILD_BENCH)
    add_subdirectory(tests/support)
  endif()
endif()

if(CIPHER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(CIPHER_BUILD_BENCH)
  add_subdirectory(bench)
  if(CIPHER_WITH_DDS)
    add_subdirectory(bench/dds)
  endif()
endif()

if(CIPHER_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# ---- install / export: find_package(cipher) gives cipher::cipher_core, cipher::cipher_client
# (and cipher::cipher_protocol, cipher::cipher_idl, cipher::cipher_server). Static libraries, so
# cipherConfig.cmake finds their dependencies again (cmake/cipherConfig.cmake.in).
include(CMakePackageConfigHelpers)
set(CIPHER_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/cipher)
install(EXPORT cipherTargets NAMESPACE cipher:: DESTINATION ${CIPHER_CMAKE_DIR})
configure_package_config_file(cmake/cipherConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/cipherConfig.cmake
                              INSTALL_DESTINATION ${CIPHER_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/cipherConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/cipherConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/cipherConfigVersion.cmake
        DESTINATION ${CIPHER_CMAKE_DIR})
if(CIPHER_WITH_DDS)
  install(FILES config/server.yaml DESTINATION ${CMAKE_INSTALL_DATADIR}/cipher/config)
  install(FILES config/dds/profiles.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/cipher/config/dds)
endif()
if(CIPHER_BUILD_TESTS AND CIPHER_WITH_DDS)
  # Installs into a prefix in the build tree and builds a consumer project against it.
  add_subdirectory(tests/install)
endif()
