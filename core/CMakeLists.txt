# cipher_core: the planning library. No transport: it never includes a DDS header.
file(GLOB_RECURSE CIPHER_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)

add_library(cipher_core STATIC ${CIPHER_CORE_SOURCES})
target_include_directories(cipher_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(cipher_core SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(cipher_core PUBLIC Eigen3::Eigen fmt::fmt spdlog::spdlog ${OMPL_LIBRARIES}
                                  PRIVATE yaml-cpp)
set_target_properties(cipher_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
cipher_warnings(cipher_core)

# Installed and exported as cipher::cipher_core (find_package(cipher), see the root CMakeLists.txt).
install(TARGETS cipher_core EXPORT cipherTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
