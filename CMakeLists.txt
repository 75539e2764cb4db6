cmake_minimum_required(VERSION 3.25)
project(llum VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LLUM_BUILD_TESTS "Build the test suite" ON)
option(LLUM_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(assimp 5.2 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)
find_package(CLI11 REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

add_subdirectory(src)
add_subdirectory(apps/llum)

if(LLUM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LLUM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

install(EXPORT llumTargets NAMESPACE llum:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/llum)
include(CMakePackageConfigHelpers)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/llumConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
configure_file(cmake/llumConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/llumConfig.cmake @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/llumConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/llumConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/llum)
